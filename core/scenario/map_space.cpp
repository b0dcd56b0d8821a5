// The map navigation builder (Lee & Popovic 2010, Section 5.2): clip x heading slot x cell,
// one absorbing goal state; features in docs/scenarios.md.

#include <algorithm>
#include <cmath>

#include "core/motion/base/motion_math.h"
#include "core/scenario/scenario_space.h"

namespace styleirl {

namespace {

constexpr uint8_t kJumpOver = 1;
constexpr int kRasterPerCell = 4;  // distance-field points per cell side
constexpr double kNearSoftnessM = 0.1;
constexpr double kFaceRadiusM = 1.5;

double box_distance(const Eigen::Vector2d& p, const Obstacle& o, Eigen::Vector2d* closest) {
  const Eigen::Vector2d q(std::clamp(p.x(), o.min_x, o.max_x), std::clamp(p.y(), o.min_z, o.max_z));
  if (closest) *closest = q;
  return (p - q).norm();
}

double sigmoid(double x) { return 1 / (1 + std::exp(-x)); }

struct MapLanding {
  int clip = 0;  // scenario index
  int dix = 0, diz = 0, dh = 0;
  std::vector<Eigen::Vector2d> samples;  // world, from the start cell's centre, warped
  std::vector<Eigen::Vector2i> raster;   // the samples in distance-field points, rounded
};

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

class MapSpace final : public ScenarioSpace {
 public:
  MapSpace(const Environment& env, const ClipLibrary& lib, const std::vector<int>& clips)
      : env_(env), lib_(lib), clips_(clips) {
    nx_ = std::max(1, static_cast<int>(std::floor(env.size_x / env.grid.cell_m + 1e-9)));
    nz_ = std::max(1, static_cast<int>(std::floor(env.size_z / env.grid.cell_m + 1e-9)));
    slots_ = env.grid.heading_slots;
    goal_key_ = grid_key(static_cast<int>(clips.size()), 0, 0, 0, slots_, nz_, nx_);
    make_features();
    make_field();
    make_successors();
  }

  int nx() const { return nx_; }
  int nz() const { return nz_; }
  int slots() const { return slots_; }
  uint64_t goal_key() const { return goal_key_; }
  Eigen::Vector2d centre(int ix, int iz) const {
    return {(ix + 0.5) * env_.grid.cell_m, (iz + 0.5) * env_.grid.cell_m};
  }

  int64_t make_landings(const WarpBounds& bounds);

  uint64_t bound() const override { return goal_key_ + 1; }
  void expand(uint64_t key, std::vector<SpaceEdge>& out, DropCounts& dropped) const override;
  void features(uint64_t key, const SpaceEdge& edge, std::span<float> phi) const override;
  const std::vector<FeatureInfo>& feature_info() const override { return info_; }
  const std::vector<ActionLanding>& landings() const override { return action_landings_; }

 private:
  void make_features();
  void make_field();
  void make_successors();
  bool edge_clear(int ix, int iz, const MapLanding& l, uint8_t& flags, DropCounts& d) const;

  const Environment& env_;
  const ClipLibrary& lib_;
  std::vector<int> clips_;
  int nx_ = 1, nz_ = 1, slots_ = 16;
  uint64_t goal_key_ = 0;
  std::vector<std::vector<int>> successors_;  // scenario indices
  std::vector<int32_t> landing_of_;           // [clip * slots + heading] -> landings_, or -1
  std::vector<MapLanding> landings_;
  std::vector<ActionLanding> action_landings_;
  DistanceField field_;
  std::vector<float> near_a_, near_b_, face_heading_;  // per cell; face_heading NaN: none near
  std::vector<FeatureInfo> info_;
};

void MapSpace::make_successors() {
  std::vector<int> scenario_index(lib_.num_clips(), -1);
  for (size_t k = 0; k < clips_.size(); ++k) scenario_index[clips_[k]] = static_cast<int>(k);
  successors_.resize(clips_.size());
  for (size_t k = 0; k < clips_.size(); ++k) {
    for (int s : lib_.clip(clips_[k]).successors) {
      if (scenario_index[s] >= 0) successors_[k].push_back(scenario_index[s]);
    }
  }
}

void MapSpace::make_field() {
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

void MapSpace::make_features() {
  const size_t cells = static_cast<size_t>(nx_) * nz_;
  near_a_.assign(cells, 0);
  near_b_.assign(cells, 0);
  face_heading_.assign(cells, std::nanf(""));
  for (int iz = 0; iz < nz_; ++iz) {
    for (int ix = 0; ix < nx_; ++ix) {
      const size_t c = static_cast<size_t>(iz) * nx_ + ix;
      const Eigen::Vector2d p = centre(ix, iz);
      double best = kFaceRadiusM;
      for (const Obstacle& o : env_.obstacles) {
        Eigen::Vector2d q;
        const double d = box_distance(p, o, &q);
        near_a_[c] += static_cast<float>(sigmoid((0.5 - d) / kNearSoftnessM));
        near_b_[c] += static_cast<float>(sigmoid((1.0 - d) / kNearSoftnessM));
        if (d <= best && d > 1e-9) {
          best = d;
          face_heading_[c] = static_cast<float>(std::atan2(q.x() - p.x(), q.y() - p.y()));
        }
      }
    }
  }
  double max_seconds = 0;
  for (int c : clips_) max_seconds = std::max(max_seconds, lib_.clip(c).tags.seconds);
  const double k = static_cast<double>(env_.obstacles.size());
  info_ = {
      {"moving_s", 0, max_seconds, "the clip's duration in seconds, 0 for a clip tagged stand"},
      {"in_goal", 0, 1, "1 on the goal state's stay action"},
      {"jump_over", 0, 1, "1 when a jump clip's path passes over a low obstacle"},
      {"sidestep", 0, 1, "1 when the clip is tagged sidestep"},
      {"jump", 0, 1, "1 when the clip is tagged jump"},
      {"near_0.5m", 0, k, "sum over obstacles of sigmoid((0.5 - d_o) / 0.1) at the landing"},
      {"near_1m", 0, k, "sum over obstacles of sigmoid((1.0 - d_o) / 0.1) at the landing"},
      {"face_obstacle", -1, 1,
       "cos(head heading - direction to the closest obstacle) when one is within 1.5 m, else 0"},
  };
}

int64_t MapSpace::make_landings(const WarpBounds& bounds) {
  const double cell = env_.grid.cell_m, slot = 2 * M_PI / slots_;
  landing_of_.assign(clips_.size() * slots_, -1);
  int64_t dropped = 0;
  for (size_t k = 0; k < clips_.size(); ++k) {
    const LibraryClipInfo& clip = lib_.clip(clips_[k]);
    for (int h = 0; h < slots_; ++h) {
      const double theta = h * slot;
      const Eigen::Vector2d end = rotate_ground({clip.own.dx, clip.own.dz}, theta) / cell;
      double best_cost = 1e300;
      MapLanding best;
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
            best = MapLanding{static_cast<int>(k), cx, cz, static_cast<int>(dh), {}, {}};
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

bool MapSpace::edge_clear(int ix, int iz, const MapLanding& l, uint8_t& flags,
                          DropCounts& d) const {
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

void MapSpace::expand(uint64_t key, std::vector<SpaceEdge>& out, DropCounts& dropped) const {
  if (key == goal_key_) {
    out.push_back({goal_key_, kNoLanding, 0});
    return;
  }
  const int ix = static_cast<int>(key % nx_);
  const int iz = static_cast<int>(key / nx_ % nz_);
  const int h = static_cast<int>(key / nx_ / nz_ % slots_);
  const int c = static_cast<int>(key / nx_ / nz_ / slots_);
  for (int next : successors_[c]) {
    const int32_t li = landing_of_[static_cast<size_t>(next) * slots_ + h];
    if (li < 0) {
      ++dropped.warp;
      continue;
    }
    const MapLanding& l = landings_[li];
    const int jx = ix + l.dix, jz = iz + l.diz;
    if (jx < 0 || jz < 0 || jx >= nx_ || jz >= nz_) {
      ++dropped.off_map;
      continue;
    }
    uint8_t flags = 0;
    if (!edge_clear(ix, iz, l, flags, dropped)) continue;
    const int jh = ((h + l.dh) % slots_ + slots_) % slots_;
    const Eigen::Vector2d end = centre(jx, jz);
    const uint64_t to = env_.goal->contains(end.x(), end.y())
                            ? goal_key_
                            : grid_key(next, jh, jz, jx, slots_, nz_, nx_);
    out.push_back({to, static_cast<uint32_t>(li), flags});
  }
}

void MapSpace::features(uint64_t key, const SpaceEdge& edge, std::span<float> phi) const {
  std::fill(phi.begin(), phi.end(), 0.0f);
  if (edge.landing == kNoLanding) {
    phi[1] = 1;
    return;
  }
  const MapLanding& l = landings_[edge.landing];
  const LibraryClipInfo& clip = lib_.clip(clips_[l.clip]);
  const int ix = static_cast<int>(key % nx_) + l.dix;
  const int iz = static_cast<int>(key / nx_ % nz_) + l.diz;
  const int h = static_cast<int>(key / nx_ / nz_ % slots_) + l.dh;
  const size_t cell = static_cast<size_t>(iz) * nx_ + ix;
  phi[0] = clip.tags.stand ? 0.0f : static_cast<float>(clip.tags.seconds);
  phi[2] = (edge.flags & kJumpOver) ? 1.0f : 0.0f;
  phi[3] = clip.tags.sidestep ? 1.0f : 0.0f;
  phi[4] = clip.tags.jump ? 1.0f : 0.0f;
  phi[5] = near_a_[cell];
  phi[6] = near_b_[cell];
  if (!std::isnan(face_heading_[cell])) {
    const double head = h * 2 * M_PI / slots_ + clip.head_yaw_rad;
    phi[7] = static_cast<float>(std::cos(head - face_heading_[cell]));
  }
}

}  // namespace

Result<SpaceSetup> make_map_space(const Environment& env, const ClipLibrary& library,
                                  const std::vector<int>& clips,
                                  const std::vector<int>& start_clips, const WarpBounds& bounds) {
  auto space = std::make_unique<MapSpace>(env, library, clips);
  SpaceSetup setup;
  setup.landings_dropped = space->make_landings(bounds);
  const double cell = env.grid.cell_m, slot = 2 * M_PI / env.grid.heading_slots;
  for (size_t i = 0; i < env.starts.size(); ++i) {
    const StartPose& s = env.starts[i];
    const int ix = std::clamp(static_cast<int>(std::floor(s.x / cell)), 0, space->nx() - 1);
    const int iz = std::clamp(static_cast<int>(std::floor(s.z / cell)), 0, space->nz() - 1);
    const int h = static_cast<int>(
        ((std::lround(s.heading_deg * M_PI / 180 / slot)) % space->slots() + space->slots()) %
        space->slots());
    setup.starts.push_back(
        grid_key(start_clips[i], h, iz, ix, space->slots(), space->nz(), space->nx()));
  }
  setup.nx = space->nx();
  setup.nz = space->nz();
  setup.slots = space->slots();
  setup.space = std::move(space);
  return setup;
}

}  // namespace styleirl
