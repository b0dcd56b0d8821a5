#pragma once
// Internal to core/scenario: the motion part shared by the builders whose state holds a grid
// pose (map, bombardment, floor): for each clip and heading slot the cell and slot its end is
// warped onto (build_scenario.h, step 2), and whether a clip played from a cell stays inside the
// map and clear of obstacles (step 3). Obstacles no higher than jump_clearance_m only block a
// jump clip outside its airborne middle.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/scenario/scenario_space.h"

namespace styleirl {

inline constexpr uint8_t kJumpOver = 1;  // SpaceEdge::flags: a jump clip passed over a low obstacle

// Distance from p to an axis-aligned box (0 inside); closest gets the box's nearest point.
double box_distance(const Eigen::Vector2d& p, const Obstacle& o, Eigen::Vector2d* closest);

struct GridLanding {
  int clip = 0;  // scenario index
  int dix = 0, diz = 0, dh = 0;
  std::vector<Eigen::Vector2d> samples;  // world, from the start cell's centre, warped
  std::vector<Eigen::Vector2i> raster;   // the samples in distance-field points, rounded
};

class GridMoves {
 public:
  GridMoves(const Environment& env, const ClipLibrary& lib, const std::vector<int>& clips);

  int nx() const { return nx_; }
  int nz() const { return nz_; }
  int slots() const { return slots_; }
  Eigen::Vector2d centre(int ix, int iz) const {
    return {(ix + 0.5) * env_.grid.cell_m, (iz + 0.5) * env_.grid.cell_m};
  }
  const std::vector<int>& clips() const { return clips_; }
  const LibraryClipInfo& clip(int k) const { return lib_.clip(clips_[k]); }
  const std::vector<int>& successors(int k) const { return successors_[k]; }

  // Makes the landings; returns how many (clip, heading) pairs have none within bounds.
  int64_t make_landings(const WarpBounds& bounds);
  // The landing of clip next played at heading slot h (its index for landing()), or -1.
  int32_t landing_index(int next, int h) const {
    return landing_of_[static_cast<size_t>(next) * slots_ + h];
  }
  const GridLanding& landing(int32_t i) const { return landings_[i]; }
  const std::vector<ActionLanding>& action_landings() const { return action_landings_; }
  // Whether landing l played from cell (ix, iz) stays on the map and clear; counts the cause
  // when not, and sets kJumpOver in flags when a jump passes over a low obstacle.
  bool clear(int ix, int iz, const GridLanding& l, uint8_t& flags, DropCounts& d) const;
  // Every move from clip c at cell (ix, iz), heading slot h: for each clip that may follow,
  // its landing, dropped (counted in d) when it has none or is not clear(), else
  // f(next, landing index, jx, jz, jh, flags) with the cell and slot it lands on and the flags
  // clear() set.
  template <class F>
  void for_each_move(int c, int ix, int iz, int h, DropCounts& d, F&& f) const {
    for (int next : successors(c)) {
      const int32_t li = landing_index(next, h);
      if (li < 0) {
        ++d.warp;
        continue;
      }
      const GridLanding& l = landing(li);
      uint8_t flags = 0;
      if (!clear(ix, iz, l, flags, d)) continue;
      const int jh = ((h + l.dh) % slots_ + slots_) % slots_;
      f(next, li, ix + l.dix, iz + l.diz, jh, flags);
    }
  }
  // The start's cell and heading slot (clamped into the grid).
  void locate(const StartPose& s, int& ix, int& iz, int& h) const;

 private:
  // Distance from each point of a raster (spacing cell / kRasterPerCell, point (0, 0) at the
  // map's corner, so cell centres are points) to the nearest tall and the nearest low obstacle.
  struct DistanceField {
    int w = 0, h = 0;  // points; the map is [0, w - 1] x [0, h - 1]
    double spacing = 0.05;
    std::vector<float> tall, low;
    size_t at(const Eigen::Vector2i& p) const { return static_cast<size_t>(p.y()) * w + p.x(); }
    bool inside(const Eigen::Vector2i& p) const {
      return p.x() >= 0 && p.y() >= 0 && p.x() < w && p.y() < h;
    }
  };
  void make_field();

  const Environment& env_;
  const ClipLibrary& lib_;
  std::vector<int> clips_;
  int nx_ = 1, nz_ = 1, slots_ = 16;
  std::vector<std::vector<int>> successors_;  // scenario indices
  std::vector<int32_t> landing_of_;           // [clip * slots + heading] -> landings_, or -1
  std::vector<GridLanding> landings_;
  std::vector<ActionLanding> action_landings_;
  DistanceField field_;
};

}  // namespace styleirl
