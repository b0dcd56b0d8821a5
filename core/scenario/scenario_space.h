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
