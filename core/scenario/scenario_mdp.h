#pragma once
// ScenarioMdp: an environment and a clip library made into the paper's MDP (Lee & Popovic
// 2010, Sections 4.1 and 5), immutable once built (build_scenario.h). It holds
// - the compact Mdp the solvers and learners read (core/mdp/mdp.h), features computed once at
//   build time ("massive caching": re-solving for new weights touches no geometry);
// - how to decode every state id to (clip, cell, heading, scenario state) and a world pose;
// - what every action plays: a clip and the warp that lands it on the grid;
// - the features' names, formulas and ranges, and the build's report (counts, time).
//
// State spaces (docs/scenarios.md has the sizes):
//   navigation: clip x desired-direction slot (direction relative to the character's facing);
//   map:        clip x heading slot x cell (z, x), plus one absorbing goal state;
//   bombardment: clip x heading slot x cell x phase x the two bomb slots' positions;
//   floor:      clip x heading slot x cell x time step.
// State ids are in increasing order of that key, so encode() is a binary search.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/mdp/mdp.h"
#include "core/mdp/trajectory.h"
#include "core/motion/playback/clip_path.h"
#include "core/scenario/clip_library.h"
#include "core/scenario/environment.h"
#include "core/util/large_allocator.h"

#include <utility>

namespace styleirl {

inline constexpr uint32_t kNoLanding = 0xffffffffu;

// What a state is. clip indexes ScenarioMdp::clip() (the clip just played); -1 for the goal.
// scenario: map 0 on the way, 1 in the goal; navigation the desired-direction slot.
struct ScenarioState {
  int clip = 0;
  int cell_x = 0, cell_z = 0;  // grid scenarios: cell indices; the centre is ((i + 0.5) * cell_m)
  int heading = 0;             // grid scenarios: heading slot (slot * 2 pi / heading_slots)
  int scenario = 0;
  // Bombardment: steps since the last drop (0 to period - 1); floor: the time step (0 to the
  // last tile's fall step, where it stays).
  int phase = 0;
  // Bombardment: the live bombs' positions along the corridor in bomb cells (ScenarioMdp::
  // bomb_position), [0] the older (exploding sooner), [1] the newer; -1 for an empty slot.
  std::array<int, 2> bombs{-1, -1};
  friend bool operator==(const ScenarioState&, const ScenarioState&) = default;
};

struct WorldPose {
  double x = 0, z = 0;  // metres
  double heading = 0;   // radians, root_motion.h's convention
};

// A feature: its name in the Mdp, the range every value lies in, and its formula (as in
// docs/scenarios.md).
struct FeatureInfo {
  std::string name;
  double min = 0, max = 0;
  std::string formula;
};

// What an action plays: a clip (index for ScenarioMdp::clip()) and the displacement, in the
// clip's start frame, that the warp lands it on (clip_warp.h's target).
struct ActionLanding {
  int clip = 0;
  Displacement target;
};

struct BuildReport {
  int clips_selected = 0;        // by the environment's clip selection
  int clips_used = 0;            // the largest strongly connected component of those
  int64_t states_bound = 0;      // the state-space formula's count (docs/scenarios.md)
  int64_t states_reached = 0;    // reachable from a start before pruning
  int64_t states_pruned = 0;     // removed as having no way on (iteratively) or then unreachable
  int64_t states = 0;            // in the Mdp
  int64_t actions = 0;           // edges in the Mdp
  int64_t landings_dropped = 0;  // (clip, heading) pairs no in-bounds warp can land
  int64_t actions_dropped_warp = 0;     // actions not offered: warp beyond WarpBounds
  int64_t actions_dropped_blocked = 0;  // collide with an obstacle
  int64_t actions_dropped_off_map = 0;  // leave the map
  double seconds = 0;
};

class ScenarioMdp {
 public:
  const Mdp& mdp() const { return mdp_; }
  const Environment& environment() const { return env_; }
  ScenarioKind kind() const { return env_.kind; }
  const std::vector<FeatureInfo>& features() const { return features_; }
  const BuildReport& report() const { return report_; }
  const ClipLibrary& library() const { return *library_; }

  // The clips the MDP uses (the largest strongly connected component of the selection).
  int num_clips() const { return static_cast<int>(clips_.size()); }
  const LibraryClipInfo& clip(int c) const { return library_->clip(clips_[c]); }
  int library_clip(int c) const { return clips_[c]; }
  std::optional<int> find_clip(const std::string& name) const;

  ScenarioState decode(StateId s) const;
  // The state with that description, if it is in the MDP (not pruned).
  std::optional<StateId> encode(const ScenarioState& state) const;
  WorldPose world_pose(StateId s) const;  // navigation: at the origin, desired direction +Z
  bool is_goal(StateId s) const;
  // The clip (index for clip()) that action a of state s plays; -1 for the goal's stay.
  int action_clip(StateId s, int a) const;
  // What edge e plays; nullopt for the goal's stay action.
  std::optional<ActionLanding> landing(EdgeId e) const;
  // The action of s that plays clip c, or -1 when s does not offer it.
  int find_action(StateId s, int c) const;
  // The state a start pose (and, bombardment and floor, the scenario state) lands on (the
  // nearest cell and slot), or why there is none.
  Result<StateId> locate(const StartPose& start, const HazardStart& hazard = {}) const;

  // What a renderer draws of the scenario's own state (bombardment and floor).
  struct Bomb {
    double x = 0, z = 0;  // metres, on the corridor's centre line
    int countdown = 0;    // steps until it explodes (1 = at the end of the next step)
  };
  // The live bombs of state s, soonest first; empty for other scenarios.
  std::vector<Bomb> bombs(StateId s) const;
  // The world position of bomb cell b (the corridor's centre line, the cell's middle), and the
  // bomb cell holding position z along the corridor (clamped into it).
  WorldPose bomb_position(int b) const;
  int bomb_cell_at(double z) const;
  // Floor: per environment tile, the steps until it falls at state s (<= 0: fallen); empty for
  // other scenarios.
  std::vector<int> tile_countdowns(StateId s) const;

  // The world pose before each step of a trajectory and after its last (steps + 1 poses);
  // stops early at the goal. The trajectory must be valid for mdp() (asserted).
  std::vector<WorldPose> poses(const Trajectory& t) const;
  // The clips a trajectory plays, warped as the MDP landed them, as takes and a path for
  // ClipPath: the first clip is copied and placed at the start state's world pose, the rest
  // play from the library's takes. Empty when the trajectory plays no clip.
  struct Playback {
    std::vector<Motion> takes;
    std::vector<PathClip> clips;
  };
  Playback playback(const Trajectory& t) const;
  // playback() baked into one take (ClipPath::build's errors pass through).
  Result<ClipPath> play(const Trajectory& t, const ClipPathParams& params = {}) const;

 private:
  friend struct ScenarioMdpAccess;
  explicit ScenarioMdp(Mdp mdp) : mdp_(std::move(mdp)) {}
  uint64_t key_of(const ScenarioState& s) const;
  Status locate_hazards(const StartPose& start, const HazardStart& h, ScenarioState& s) const;
  ScenarioState state_of_key(uint64_t key) const;

  Mdp mdp_;
  Environment env_;
  std::shared_ptr<const ClipLibrary> library_;
  std::vector<int> clips_;
  std::vector<FeatureInfo> features_;
  BuildReport report_;
  int nx_ = 1, nz_ = 1, slots_ = 1;  // cells per side; heading (map) or direction slots
  int phases_ = 1, bomb_base_ = 1;   // key layout (scenario_space.h: hazard_key)
  LargeVector<uint64_t> keys_;       // per state, increasing
  LargeVector<uint32_t> landing_;    // per edge, into landings_; kNoLanding for the goal's stay
  std::vector<ActionLanding> landings_;
};

}  // namespace styleirl
