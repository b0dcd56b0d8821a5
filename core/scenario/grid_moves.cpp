#include "core/scenario/grid_moves.h"

#include <algorithm>
#include <cmath>

#include "core/motion/base/motion_math.h"

namespace styleirl {

namespace {
constexpr int kRasterPerCell = 4;  // distance-field points per cell side
}  // namespace

double box_distance(const Eigen::Vector2d& p, const Obstacle& o, Eigen::Vector2d* closest) {
  const Eigen::Vector2d q(std::clamp(p.x(), o.min_x, o.max_x), std::clamp(p.y(), o.min_z, o.max_z));
  if (closest) *closest = q;
  return (p - q).norm();
}

GridMoves::GridMoves(const Environment& env, const ClipLibrary& lib, const std::vector<int>& clips)
    : env_(env), lib_(lib), clips_(clips) {
  nx_ = std::max(1, static_cast<int>(std::floor(env.size_x / env.grid.cell_m + 1e-9)));
  nz_ = std::max(1, static_cast<int>(std::floor(env.size_z / env.grid.cell_m + 1e-9)));
  slots_ = env.grid.heading_slots;
  std::vector<int> scenario_index(lib_.num_clips(), -1);
  for (size_t k = 0; k < clips_.size(); ++k) scenario_index[clips_[k]] = static_cast<int>(k);
  successors_.resize(clips_.size());
  for (size_t k = 0; k < clips_.size(); ++k) {
    for (int s : lib_.clip(clips_[k]).successors) {
      if (scenario_index[s] >= 0) successors_[k].push_back(scenario_index[s]);
    }
  }
  make_field();
}

void GridMoves::make_field() {
  field_.spacing = env_.grid.cell_m / kRasterPerCell;
  field_.w = static_cast<int>(std::floor(env_.size_x / field_.spacing + 1e-9)) + 1;
  field_.h = static_cast<int>(std::floor(env_.size_z / field_.spacing + 1e-9)) + 1;
  const size_t n = static_cast<size_t>(field_.w) * field_.h;
  field_.tall.assign(n, 1e9f);
  field_.low.assign(n, 1e9f);
  for (int j = 0; j < field_.h; ++j) {
    for (int i = 0; i < field_.w; ++i) {
      const Eigen::Vector2d p(i * field_.spacing, j * field_.spacing);
      for (const Obstacle& o : env_.obstacles) {
        const float d = static_cast<float>(box_distance(p, o, nullptr));
        std::vector<float>& f = o.height_m <= env_.jump_clearance_m ? field_.low : field_.tall;
        float& v = f[static_cast<size_t>(j) * field_.w + i];
        v = std::min(v, d);
      }
    }
  }
}

int64_t GridMoves::make_landings(const WarpBounds& bounds) {
  const double cell = env_.grid.cell_m, slot = 2 * M_PI / slots_;
  landing_of_.assign(clips_.size() * slots_, -1);
  int64_t dropped = 0;
  for (size_t k = 0; k < clips_.size(); ++k) {
    const LibraryClipInfo& clip = lib_.clip(clips_[k]);
    for (int h = 0; h < slots_; ++h) {
      const double theta = h * slot;
      const Eigen::Vector2d end = rotate_ground({clip.own.dx, clip.own.dz}, theta) / cell;
      double best_cost = 1e300;
      GridLanding best;
      Displacement best_target;
      ClipWarp best_warp;
      for (int cx : {static_cast<int>(std::floor(end.x())), static_cast<int>(std::ceil(end.x()))}) {
        for (int cz :
             {static_cast<int>(std::floor(end.y())), static_cast<int>(std::ceil(end.y()))}) {
          for (double dh :
               {std::floor(clip.own.dtheta / slot), std::ceil(clip.own.dtheta / slot)}) {
            const Eigen::Vector2d local = to_facing_frame(Eigen::Vector2d(cx, cz) * cell, theta);
            const Displacement target{local.x(), local.y(), dh * slot};
            Result<ClipWarp> w = make_warp(clip.own, target, theta, bounds);
            if (!w) continue;
            const double cost = w->delta.norm() + std::abs(w->dtheta);
            if (cost >= best_cost) continue;
            best_cost = cost;
            best = GridLanding{static_cast<int>(k), cx, cz, static_cast<int>(dh), {}, {}};
            best_target = target;
            best_warp = *w;
          }
        }
      }
      if (best_cost == 1e300) {
        ++dropped;
        continue;
      }
      const int n = static_cast<int>(clip.path.size());
      for (int i = 0; i < n; ++i) {
        const double s = smoothstep(n > 1 ? static_cast<double>(i) / (n - 1) : 1.0);
        const Eigen::Vector2d p = rotate_ground(clip.path[i], theta);
        best.samples.push_back(rotate_ground(p, s * best_warp.dtheta) + s * best_warp.delta);
        const Eigen::Vector2d r = best.samples.back() / field_.spacing;
        best.raster.emplace_back(static_cast<int>(std::lround(r.x())),
                                 static_cast<int>(std::lround(r.y())));
      }
      landing_of_[k * slots_ + h] = static_cast<int32_t>(landings_.size());
      landings_.push_back(std::move(best));
      action_landings_.push_back({static_cast<int>(k), best_target});
    }
  }
  return dropped;
}

bool GridMoves::clear(int ix, int iz, const GridLanding& l, uint8_t& flags, DropCounts& d) const {
  const int jx = ix + l.dix, jz = iz + l.diz;
  if (jx < 0 || jz < 0 || jx >= nx_ || jz >= nz_) {
    ++d.off_map;
    return false;
  }
  const Eigen::Vector2i c(ix * kRasterPerCell + kRasterPerCell / 2,
                          iz * kRasterPerCell + kRasterPerCell / 2);
  const float r = static_cast<float>(env_.character_radius_m);
  const bool jump = lib_.clip(clips_[l.clip]).tags.jump;
  const int n = static_cast<int>(l.raster.size());
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2i q = c + l.raster[i];
    if (!field_.inside(q)) {
      ++d.off_map;
      return false;
    }
    const size_t at = field_.at(q);
    if (field_.tall[at] < r) {
      ++d.blocked;
      return false;
    }
    const float low = field_.low[at];
    if (low < r) {
      const bool airborne = i > n * 0.1 && i < n * 0.9;
      if (!jump || !airborne) {
        ++d.blocked;
        return false;
      }
      if (low <= field_.spacing) flags |= kJumpOver;  // over the obstacle, not only near it
    }
  }
  return true;
}

void GridMoves::locate(const StartPose& s, int& ix, int& iz, int& h) const {
  const double cell = env_.grid.cell_m, slot = 2 * M_PI / slots_;
  ix = std::clamp(static_cast<int>(std::floor(s.x / cell)), 0, nx_ - 1);
  iz = std::clamp(static_cast<int>(std::floor(s.z / cell)), 0, nz_ - 1);
  h = static_cast<int>(((std::lround(s.heading_deg * M_PI / 180 / slot)) % slots_ + slots_) %
                       slots_);
}

}  // namespace styleirl
