// The map navigation builder (Lee & Popovic 2010, Section 5.2): clip x heading slot x cell,
// one absorbing goal state; features in docs/scenarios.md.

#include <algorithm>
#include <cmath>

#include "core/motion/base/motion_math.h"
#include "core/scenario/grid_moves.h"

namespace styleirl {

namespace {

constexpr double kNearSoftnessM = 0.1;
constexpr double kFaceRadiusM = 1.5;

double sigmoid(double x) { return 1 / (1 + std::exp(-x)); }

class MapSpace final : public ScenarioSpace {
 public:
  MapSpace(const Environment& env, const ClipLibrary& lib, const std::vector<int>& clips)
      : env_(env), moves_(env, lib, clips) {
    nx_ = moves_.nx();
    nz_ = moves_.nz();
    slots_ = moves_.slots();
    goal_key_ = grid_key(static_cast<int>(clips.size()), 0, 0, 0, slots_, nz_, nx_);
    make_features();
  }

  GridMoves& moves() { return moves_; }
  uint64_t goal_key() const { return goal_key_; }

  uint64_t bound() const override { return goal_key_ + 1; }
  void expand(uint64_t key, std::vector<SpaceEdge>& out, DropCounts& dropped) const override;
  void features(uint64_t key, const SpaceEdge& edge, std::span<float> phi) const override;
  const std::vector<FeatureInfo>& feature_info() const override { return info_; }
  const std::vector<ActionLanding>& landings() const override { return moves_.action_landings(); }

 private:
  void make_features();

  const Environment& env_;
  GridMoves moves_;
  int nx_ = 1, nz_ = 1, slots_ = 16;
  uint64_t goal_key_ = 0;
  std::vector<float> near_a_, near_b_, face_heading_;  // per cell; face_heading NaN: none near
  std::vector<FeatureInfo> info_;
};

void MapSpace::make_features() {
  const size_t cells = static_cast<size_t>(nx_) * nz_;
  near_a_.assign(cells, 0);
  near_b_.assign(cells, 0);
  face_heading_.assign(cells, std::nanf(""));
  for (int iz = 0; iz < nz_; ++iz) {
    for (int ix = 0; ix < nx_; ++ix) {
      const size_t c = static_cast<size_t>(iz) * nx_ + ix;
      const Eigen::Vector2d p = moves_.centre(ix, iz);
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
  for (size_t c = 0; c < moves_.clips().size(); ++c) {
    max_seconds = std::max(max_seconds, moves_.clip(static_cast<int>(c)).tags.seconds);
  }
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

void MapSpace::expand(uint64_t key, std::vector<SpaceEdge>& out, DropCounts& dropped) const {
  if (key == goal_key_) {
    out.push_back({goal_key_, kNoLanding, 0});
    return;
  }
  const int ix = static_cast<int>(key % nx_);
  const int iz = static_cast<int>(key / nx_ % nz_);
  const int h = static_cast<int>(key / nx_ / nz_ % slots_);
  const int c = static_cast<int>(key / nx_ / nz_ / slots_);
  moves_.for_each_move(c, ix, iz, h, dropped,
                       [&](int next, int32_t li, int jx, int jz, int jh, uint8_t flags) {
                         const Eigen::Vector2d end = moves_.centre(jx, jz);
                         const uint64_t to = env_.goal->contains(end.x(), end.y())
                                                 ? goal_key_
                                                 : grid_key(next, jh, jz, jx, slots_, nz_, nx_);
                         out.push_back({to, static_cast<uint32_t>(li), flags});
                       });
}

void MapSpace::features(uint64_t key, const SpaceEdge& edge, std::span<float> phi) const {
  std::fill(phi.begin(), phi.end(), 0.0f);
  if (edge.landing == kNoLanding) {
    phi[1] = 1;
    return;
  }
  const GridLanding& l = moves_.landing(static_cast<int32_t>(edge.landing));
  const LibraryClipInfo& clip = moves_.clip(l.clip);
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
  setup.landings_dropped = space->moves().make_landings(bounds);
  const GridMoves& moves = space->moves();
  for (size_t i = 0; i < env.starts.size(); ++i) {
    int ix = 0, iz = 0, h = 0;
    moves.locate(env.starts[i], ix, iz, h);
    setup.starts.push_back(
        grid_key(start_clips[i], h, iz, ix, moves.slots(), moves.nz(), moves.nx()));
  }
  setup.nx = moves.nx();
  setup.nz = moves.nz();
  setup.slots = moves.slots();
  setup.space = std::move(space);
  return setup;
}

}  // namespace styleirl
