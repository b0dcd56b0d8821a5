// The bombardment builder (Lee & Popovic 2010, Section 5.3): a corridor along z, clip x heading
// slot x cell x phase x two bomb slots (hazard_key). Every period steps a bomb is dropped; it
// explodes fuse steps later; a step is one clip. Features in docs/scenarios.md, shared with the
// falling floor (floor_space.cpp) so a corridor style runs there unchanged.

#include <algorithm>
#include <cmath>

#include "core/scenario/grid_moves.h"
#include "core/scenario/hazard_features.h"

namespace styleirl {

int bomb_cells(const Environment& env) {
  return std::max(1, static_cast<int>(std::floor(env.size_z / env.bombs.cell_m + 1e-9)));
}

int bomb_cell_of(const Environment& env, double z) {
  return std::clamp(static_cast<int>(std::floor(z / env.bombs.cell_m)), 0, bomb_cells(env) - 1);
}

int bomb_drop_cell(const Environment& env, double z, double heading) {
  if (env.bombs.drop == BombSchedule::Drop::kAhead) {
    const double along = std::cos(heading);  // heading 0 faces +z
    if (std::abs(along) > 0.3) z += env.bombs.ahead_m * (along > 0 ? 1 : -1);
  }
  return bomb_cell_of(env, z);
}

namespace {

class BombardmentSpace final : public ScenarioSpace {
 public:
  BombardmentSpace(const Environment& env, const ClipLibrary& lib, const std::vector<int>& clips)
      : env_(env), moves_(env, lib, clips) {
    phases_ = env.bombs.period_steps;
    base_ = bomb_cells(env) + 1;
    info_ = hazard_feature_info("bomb");
  }

  GridMoves& moves() { return moves_; }
  int phases() const { return phases_; }
  int base() const { return base_; }

  uint64_t bound() const override {
    return static_cast<uint64_t>(moves_.clips().size()) * moves_.slots() * moves_.nz() *
           moves_.nx() * phases_ * base_ * base_;
  }
  void expand(uint64_t key, std::vector<SpaceEdge>& out, DropCounts& dropped) const override;
  void features(uint64_t key, const SpaceEdge& edge, std::span<float> phi) const override;
  const std::vector<FeatureInfo>& feature_info() const override { return info_; }
  const std::vector<ActionLanding>& landings() const override { return moves_.action_landings(); }

 private:
  struct Decoded {
    int clip, h, iz, ix, phase;
    int bombs[2];
  };
  Decoded decode(uint64_t key) const {
    const uint64_t b = static_cast<uint64_t>(base_);
    Decoded d{};
    d.bombs[1] = static_cast<int>(key % b) - 1;
    d.bombs[0] = static_cast<int>(key / b % b) - 1;
    d.phase = static_cast<int>(key / b / b % phases_);
    uint64_t g = key / b / b / phases_;
    d.ix = static_cast<int>(g % moves_.nx());
    d.iz = static_cast<int>(g / moves_.nx() % moves_.nz());
    d.h = static_cast<int>(g / moves_.nx() / moves_.nz() % moves_.slots());
    d.clip = static_cast<int>(g / moves_.nx() / moves_.nz() / moves_.slots());
    return d;
  }
  double bomb_distance(const Eigen::Vector2d& p, int b) const {
    return (p - Eigen::Vector2d(env_.size_x / 2, (b + 0.5) * env_.bombs.cell_m)).norm();
  }

  const Environment& env_;
  GridMoves moves_;
  int phases_ = 3, base_ = 1;
  std::vector<FeatureInfo> info_;
};

void BombardmentSpace::expand(uint64_t key, std::vector<SpaceEdge>& out,
                              DropCounts& dropped) const {
  const Decoded d = decode(key);
  const int slots = moves_.slots();
  const int fuse = env_.bombs.fuse_steps, period = env_.bombs.period_steps;
  moves_.for_each_move(d.clip, d.ix, d.iz, d.h, dropped,
                       [&](int next, int32_t li, int jx, int jz, int jh, uint8_t flags) {
                         const Eigen::Vector2d at = moves_.centre(jx, jz);
                         int older = d.bombs[0], newer = d.bombs[1];
                         // The older bomb's countdown is fuse - period - phase; it explodes when
                         // that reaches 0.
                         if (older >= 0 && fuse - period - d.phase - 1 <= 0) {
                           if (bomb_distance(at, older) < env_.bombs.blast_radius_m)
                             flags |= kHazardDamage;
                           older = -1;
                         }
                         const int phase = (d.phase + 1) % phases_;
                         if (phase == 0) {
                           older = newer;
                           newer = bomb_drop_cell(env_, at.y(), jh * 2 * M_PI / slots);
                         }
                         const uint64_t grid =
                             grid_key(next, jh, jz, jx, slots, moves_.nz(), moves_.nx());
                         out.push_back({hazard_key(grid, phase, older, newer, phases_, base_),
                                        static_cast<uint32_t>(li), flags});
                       });
}

void BombardmentSpace::features(uint64_t key, const SpaceEdge& edge, std::span<float> phi) const {
  const Decoded d = decode(key);
  const GridLanding& l = moves_.landing(static_cast<int32_t>(edge.landing));
  const Eigen::Vector2d at = moves_.centre(d.ix + l.dix, d.iz + l.diz);
  // Live bombs ordered by countdown: the older explodes first.
  HazardSlots slots;
  for (int b : d.bombs) {
    if (b >= 0) slots.add(bomb_distance(at, b));
  }
  hazard_features(moves_.clip(l.clip), l.dh, moves_.slots(), (edge.flags & kHazardDamage) != 0,
                  slots, phi);
}

}  // namespace

Result<SpaceSetup> make_bombardment_space(const Environment& env, const ClipLibrary& library,
                                          const std::vector<int>& clips,
                                          const std::vector<int>& start_clips,
                                          const WarpBounds& bounds) {
  auto space = std::make_unique<BombardmentSpace>(env, library, clips);
  SpaceSetup setup;
  setup.landings_dropped = space->moves().make_landings(bounds);
  const GridMoves& moves = space->moves();
  for (size_t i = 0; i < env.starts.size(); ++i) {
    const StartPose& s = env.starts[i];
    int ix = 0, iz = 0, h = 0;
    moves.locate(s, ix, iz, h);
    const int phase = 0, older = -1;  // one bomb just dropped (HazardStart)
    const int newer = bomb_drop_cell(env, s.z, s.heading_deg * M_PI / 180);
    const uint64_t grid =
        grid_key(start_clips[i], h, iz, ix, moves.slots(), moves.nz(), moves.nx());
    setup.starts.push_back(hazard_key(grid, phase, older, newer, space->phases(), space->base()));
  }
  setup.nx = moves.nx();
  setup.nz = moves.nz();
  setup.slots = moves.slots();
  setup.phases = space->phases();
  setup.bomb_base = space->base();
  setup.space = std::move(space);
  return setup;
}

}  // namespace styleirl
