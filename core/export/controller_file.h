#pragma once
// A controller a game runs without the learner or the solver: a style's optimal policy in one
// environment (Lee & Popovic 2010, Section 4.1: the policy picks the next clip at every clip
// boundary), with what makes it usable on its own, in one `styleirl-controller/1` file
// (docs/formats.md): the environment, the clips by name, the state encoding, and per state the
// clip to play next, the warp that lands it on the grid, and the state it leads to.
//
// A game finds its character's state by the encoding (the clip just played, the grid cell and
// heading slot, or the desired-direction slot), looks up the row, plays the row's clip warped
// by its landing, and continues from the row's next state. run_controller does exactly that, so
// a test can hold it against the solver's own rollout.

#include <cstdint>
#include <string>
#include <vector>

#include "core/scenario/environment.h"
#include "core/scenario/scenario_mdp.h"
#include "core/solve/policy.h"
#include "core/util/result.h"

namespace styleirl {

inline constexpr const char* kControllerFormat = "styleirl-controller/1";
// The largest controller file load_controller reads (a 1 M-state map is about 40 MB).
inline constexpr size_t kMaxControllerBytes = size_t{1} << 30;

// What a clip plays from a state: the clip (index into Controller::clips) and its warp target
// in the clip's start frame (root_motion.h's Displacement: dx left, dz forward, dtheta left).
struct ControllerLanding {
  int clip = 0;
  double dx = 0, dz = 0, dtheta = 0;
  friend bool operator==(const ControllerLanding&, const ControllerLanding&) = default;
};

// One state: its description (ScenarioState's fields) and the policy's choice there.
// landing -1: the goal's stay (the episode is over); next is then the state itself.
struct ControllerState {
  int clip = 0;  // the clip just played; -1 for the goal
  int cell_x = 0, cell_z = 0, heading = 0;
  int scenario = 0;  // map: 0 on the way, 1 the goal; navigation: the desired-direction slot
  int landing = -1;
  uint32_t next = 0;
  friend bool operator==(const ControllerState&, const ControllerState&) = default;
};

struct Controller {
  std::string style;
  std::vector<std::string> features;
  std::vector<double> weights;
  Environment environment;
  int cells_x = 1, cells_z = 1;  // map: cells per side (floor(size / cell_m))
  int slot_count = 1;            // map: heading slots; navigation: direction slots
  std::vector<std::string> clips;
  std::vector<ControllerLanding> landings;
  std::vector<uint32_t> starts;         // one per environment start, into states
  std::vector<ControllerState> states;  // in increasing order of key()

  // The state's key (map: ((clip * slots + heading) * cells_z + cell_z) * cells_x + cell_x,
  // the goal clips.size() * slots * cells_z * cells_x; navigation: clip * slots + direction).
  uint64_t key(const ControllerState& s) const;
  // The row of a state described as a game sees it (binary search by key), or -1.
  int64_t find(const ControllerState& description) const;
  // The world pose of a state from its description (cell centre and slot; the goal's centre;
  // navigation: the origin, desired direction +Z), as ScenarioMdp::world_pose gives it.
  WorldPose pose(uint32_t state) const;
};

// The controller for policy (one action per state of mdp) under weights, named style.
Controller make_controller(const ScenarioMdp& mdp, const Policy& policy,
                           const std::vector<double>& weights, const std::string& style);

std::string controller_to_json(const Controller& c);
Status save_controller(const Controller& c, const std::string& path);
// Reads and validates a controller: the format, the environment (parse_environment), every
// index in range (clips, landings, next states, starts), states in increasing key order and
// matching the encoding. Errors are one line beginning with source.
Result<Controller> parse_controller(const std::string& text, const std::string& source);
Result<Controller> load_controller(const std::string& path);

// Following the table from start (an index into starts) for at most steps clips, stopping at
// the goal: the states visited (steps + 1 when it does not stop), the clips played by name, and
// the world poses before the first clip and after each, accumulated from the landings exactly
// as ScenarioMdp::poses accumulates them.
struct ControllerRun {
  std::vector<uint32_t> states;
  std::vector<std::string> clips;
  std::vector<WorldPose> poses;
  bool goal_reached = false;
};
ControllerRun run_controller(const Controller& c, size_t start, int steps);

}  // namespace styleirl
