// The falling-floor builder (the corridor styles' transfer target): clip x heading slot x cell x
// time step (hazard_key with base 1). Tiles fall at their scheduled steps and stay fallen; the
// time step stops at the last fall, after which nothing changes. The features are the
// bombardment's (hazard_features.h): a tile falling within warning_steps fills a bomb slot.

#include <algorithm>
#include <cmath>

#include "core/scenario/grid_moves.h"
#include "core/scenario/hazard_features.h"

namespace styleirl {

namespace {

int last_fall(const Environment& env) {
  int last = 0;
  for (const FallingTile& t : env.floor.tiles) last = std::max(last, t.fall_step);
  return last;
}

double tile_distance(const Eigen::Vector2d& p, const FallingTile& t) {
  const Obstacle box{"", t.min_x, t.min_z, t.max_x, t.max_z, 0};
  return box_distance(p, box, nullptr);
}

class FloorSpace final : public ScenarioSpace {
 public:
  FloorSpace(const Environment& env, const ClipLibrary& lib, const std::vector<int>& clips)
      : env_(env), moves_(env, lib, clips), phases_(last_fall(env) + 1) {
    info_ = hazard_feature_info("tile");
  }

  GridMoves& moves() { return moves_; }
  int phases() const { return phases_; }

  uint64_t bound() const override {
    return static_cast<uint64_t>(moves_.clips().size()) * moves_.slots() * moves_.nz() *
           moves_.nx() * phases_;
  }
  void expand(uint64_t key, std::vector<SpaceEdge>& out, DropCounts& dropped) const override;
  void features(uint64_t key, const SpaceEdge& edge, std::span<float> phi) const override;
  const std::vector<FeatureInfo>& feature_info() const override { return info_; }
  const std::vector<ActionLanding>& landings() const override { return moves_.action_landings(); }

 private:
  // Whether p lies on a tile that has fallen (or falls) by step t.
  bool on_fallen(const Eigen::Vector2d& p, int t) const {
    for (const FallingTile& tile : env_.floor.tiles) {
      if (tile.fall_step <= t && tile_distance(p, tile) == 0) return true;
    }
    return false;
  }

  const Environment& env_;
  GridMoves moves_;
  int phases_ = 1;
  std::vector<FeatureInfo> info_;
};

void FloorSpace::expand(uint64_t key, std::vector<SpaceEdge>& out, DropCounts& dropped) const {
  const int t = static_cast<int>(key % phases_);
  const uint64_t g = key / phases_;
  const int nx = moves_.nx(), nz = moves_.nz(), slots = moves_.slots();
  const int ix = static_cast<int>(g % nx), iz = static_cast<int>(g / nx % nz);
  const int h = static_cast<int>(g / nx / nz % slots), c = static_cast<int>(g / nx / nz / slots);
  const int nt = std::min(t + 1, phases_ - 1);
  moves_.for_each_move(
      c, ix, iz, h, dropped, [&](int next, int32_t li, int jx, int jz, int jh, uint8_t flags) {
        if (on_fallen(moves_.centre(jx, jz), t + 1)) flags |= kHazardDamage;
        const uint64_t grid = grid_key(next, jh, jz, jx, slots, nz, nx);
        out.push_back({hazard_key(grid, nt, -1, -1, phases_, 1), static_cast<uint32_t>(li), flags});
      });
}

void FloorSpace::features(uint64_t key, const SpaceEdge& edge, std::span<float> phi) const {
  const int landing_t = static_cast<int>(key % phases_) + 1;
  const uint64_t g = key / phases_;
  const int nx = moves_.nx(), nz = moves_.nz();
  const GridLanding& l = moves_.landing(static_cast<int32_t>(edge.landing));
  const Eigen::Vector2d at =
      moves_.centre(static_cast<int>(g % nx) + l.dix, static_cast<int>(g / nx % nz) + l.diz);
  // The tiles still to fall within the warning, soonest first (nearest first on a tie).
  std::vector<std::pair<int, double>> soon;
  for (const FallingTile& tile : env_.floor.tiles) {
    const int countdown = tile.fall_step - landing_t;
    if (countdown >= 1 && countdown <= env_.floor.warning_steps) {
      soon.push_back({countdown, tile_distance(at, tile)});
    }
  }
  std::sort(soon.begin(), soon.end());
  HazardSlots slots;
  for (const auto& [countdown, d] : soon) slots.add(d);
  hazard_features(moves_.clip(l.clip), l.dh, moves_.slots(), (edge.flags & kHazardDamage) != 0,
                  slots, phi);
}

}  // namespace

Result<SpaceSetup> make_floor_space(const Environment& env, const ClipLibrary& library,
                                    const std::vector<int>& clips,
                                    const std::vector<int>& start_clips, const WarpBounds& bounds) {
  auto space = std::make_unique<FloorSpace>(env, library, clips);
  SpaceSetup setup;
  setup.landings_dropped = space->moves().make_landings(bounds);
  const GridMoves& moves = space->moves();
  for (size_t i = 0; i < env.starts.size(); ++i) {
    const StartPose& s = env.starts[i];
    int ix = 0, iz = 0, h = 0;
    moves.locate(s, ix, iz, h);
    const uint64_t grid =
        grid_key(start_clips[i], h, iz, ix, moves.slots(), moves.nz(), moves.nx());
    setup.starts.push_back(hazard_key(grid, 0, -1, -1, space->phases(), 1));
  }
  setup.nx = moves.nx();
  setup.nz = moves.nz();
  setup.slots = moves.slots();
  setup.phases = space->phases();
  setup.space = std::move(space);
  return setup;
}

}  // namespace styleirl
