#pragma once
// Internal to core/scenario: what a scenario's builder supplies to the shared exploration,
// pruning and assembly (explore.cpp). A state is a 64-bit key in [0, bound()); the builder
// says which keys the starts are, what actions a key offers, and what they are worth.

#include <atomic>
#include <cmath>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/mdp/mdp.h"
#include "core/motion/playback/clip_warp.h"
#include "core/scenario/clip_library.h"
#include "core/scenario/scenario_mdp.h"

namespace styleirl {

// The key layouts (ScenarioMdp decodes them): map ((clip * H + heading) * nz + z) * nx + x, its
// goal state C * H * nz * nx; navigation clip * D + direction slot.
inline uint64_t grid_key(int clip, int heading, int z, int x, int slots, int nz, int nx) {
  return ((static_cast<uint64_t>(clip) * slots + heading) * nz + z) * nx + x;
}

// The bombardment's and floor's keys: a grid key times phases * base^2 plus (phase * base +
// older + 1) * base + newer + 1, base the bomb cells plus one (1 for the floor: no bombs, and
// its phase is the time step). With phases = base = 1 (map, navigation) the key is the grid key.
inline uint64_t hazard_key(uint64_t grid, int phase, int older, int newer, int phases, int base) {
  const uint64_t b = static_cast<uint64_t>(base);
  return (grid * static_cast<uint64_t>(phases) + static_cast<uint64_t>(phase)) * b * b +
         static_cast<uint64_t>(older + 1) * b + static_cast<uint64_t>(newer + 1);
}

// Bombardment: the bomb cell holding position z along the corridor, and where a bomb is
// dropped for a character at (z, heading) under the environment's drop rule.
int bomb_cell_of(const Environment& env, double z);
int bomb_drop_cell(const Environment& env, double z, double heading);
int bomb_cells(const Environment& env);

// A world ground vector (x, z) turned by angle a about +Y (root_motion.h's heading sense); the
// clip's start frame (left, forward) to world when a is the start heading.
inline Eigen::Vector2d rotate_ground(const Eigen::Vector2d& v, double a) {
  const double s = std::sin(a), c = std::cos(a);
  return {v.x() * c + v.y() * s, -v.x() * s + v.y() * c};
}

// phi(s, a) as the space passes it to features(): next is the successor's key.
struct SpaceEdge {
  uint64_t next = 0;
  uint32_t landing = kNoLanding;  // into ScenarioSpace::landings()
  uint8_t flags = 0;              // builder-specific (the map's jump-over)
};

struct DropCounts {
  int64_t warp = 0, blocked = 0, off_map = 0;
};

class ScenarioSpace {
 public:
  virtual ~ScenarioSpace() = default;
  virtual uint64_t bound() const = 0;  // keys are < bound()
  // The actions of a (valid) key, in a fixed order; actions not offered are counted.
  virtual void expand(uint64_t key, std::vector<SpaceEdge>& out, DropCounts& dropped) const = 0;
  // phi of an edge from key (K = features().size() floats).
  virtual void features(uint64_t key, const SpaceEdge& edge, std::span<float> phi) const = 0;
  virtual const std::vector<FeatureInfo>& feature_info() const = 0;
  virtual const std::vector<ActionLanding>& landings() const = 0;
};

struct SpaceSetup {
  std::unique_ptr<ScenarioSpace> space;
  std::vector<uint64_t> starts;
  int nx = 1, nz = 1, slots = 1;
  int phases = 1, bomb_base = 1;  // hazard_key's
  int64_t landings_dropped = 0;
};

// The builders. clips are the subset's library indices, start_clips the starts' clips as
// indices into clips (one per env.starts).
Result<SpaceSetup> make_map_space(const Environment& env, const ClipLibrary& library,
                                  const std::vector<int>& clips,
                                  const std::vector<int>& start_clips, const WarpBounds& bounds);
Result<SpaceSetup> make_navigation_space(const Environment& env, const ClipLibrary& library,
                                         const std::vector<int>& clips,
                                         const std::vector<int>& start_clips,
                                         const WarpBounds& bounds);
Result<SpaceSetup> make_bombardment_space(const Environment& env, const ClipLibrary& library,
                                          const std::vector<int>& clips,
                                          const std::vector<int>& start_clips,
                                          const WarpBounds& bounds);
Result<SpaceSetup> make_floor_space(const Environment& env, const ClipLibrary& library,
                                    const std::vector<int>& clips,
                                    const std::vector<int>& start_clips, const WarpBounds& bounds);

// Explores from the start keys, prunes, and builds the Mdp. keys gets the kept keys in
// increasing order (state id = position), edge_landing one landing per edge. Fails when a start
// has no way on (naming it) or on cancel.
struct ExploredMdp {
  Mdp mdp;
  LargeVector<uint64_t> keys;
  LargeVector<uint32_t> edge_landing;
};
Result<ExploredMdp> explore_space(const ScenarioSpace& space, std::span<const uint64_t> starts,
                                  double gamma, BuildReport& report,
                                  const std::atomic<bool>* cancel);

}  // namespace styleirl
