#pragma once
// Examples of a style, stored decodably (Lee & Popovic 2010, Section 4.2: the designer's
// demonstrations): each is a start pose and scenario state plus the sequence of clip names
// played, never state ids, so it survives a rebuilt MDP. encode_example() replays one against
// the current ScenarioMdp into (state, action) steps; one that no longer replays (the
// environment or the clips changed) is reported with the step and the reason.
//
// File format `styleirl-scenario-examples/1` (docs/formats.md):
//   {"format": "styleirl-scenario-examples/1", "style": "playful",
//    "examples": [{"name": "...", "environment": "map_small",
//                  "start": {"clip": "walk:0", "x": 1.1, "z": 0.9, "heading_deg": 0},
//                  "clips": ["walk:1", "walk_turn_left_45:0", ...]}]}
// A bombardment or floor example cut from a long run adds its start state to "start":
// "phase" and "bombs_z" ([older, newer], metres along the corridor or null; HazardStart).
// Unknown keys warn, as in environment files.

#include <span>
#include <string>
#include <vector>

#include "core/mdp/trajectory.h"
#include "core/scenario/environment.h"
#include "core/scenario/scenario_mdp.h"
#include "core/util/result.h"

namespace styleirl {

inline constexpr const char* kExamplesFormat = "styleirl-scenario-examples/1";

struct ScenarioExample {
  std::string name;
  std::string environment;  // the Environment::name it was recorded in
  StartPose start;          // start.clip is the clip just played when the example begins
  std::vector<std::string> clips;
  HazardStart start_state;  // bombardment and floor: the scenario state at the start
  friend bool operator==(const ScenarioExample&, const ScenarioExample&) = default;
};

struct ExampleSet {
  std::string style;
  std::vector<ScenarioExample> examples;
};

// The example's steps in mdp, or why it no longer replays: "example 'E', step 3: clip
// \"jump_forward:0\" is not offered here (...)". An example must have at least one clip. One
// that reaches the goal continues with the goal's stay action while gamma^t >= 1e-4 (the goal
// is absorbing), so learning counts the time spent there.
Result<Trajectory> encode_example(const ScenarioMdp& mdp, const ScenarioExample& example);

// A trajectory through mdp (a rollout or a recording) as a storable example. Stops at the goal.
ScenarioExample decode_trajectory(const ScenarioMdp& mdp, const Trajectory& t,
                                  const std::string& name);

// The examples recorded in mdp's environment (by name), encoded; those that do not replay are
// listed in problems, one line each, and left out of demos (the caller decides whether to go on).
struct EncodedExamples {
  Demonstrations demos;
  std::vector<std::string> problems;
  int considered = 0;  // examples of this environment
};
EncodedExamples encode_examples(const ScenarioMdp& mdp, std::span<const ScenarioExample> examples);

// The largest examples file load_examples reads: 64 MiB (about a million steps of clip names).
inline constexpr size_t kMaxExamplesBytes = size_t{64} << 20;

Result<ExampleSet> parse_examples(const std::string& text, const std::string& source,
                                  std::vector<std::string>* warnings = nullptr);
Result<ExampleSet> load_examples(const std::string& path,
                                 std::vector<std::string>* warnings = nullptr);
std::string examples_to_json(const ExampleSet& set);
Status save_examples(const ExampleSet& set, const std::string& path);

}  // namespace styleirl
