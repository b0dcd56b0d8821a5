#include "app/studio/hazard_overlays.h"

#include <algorithm>
#include <cmath>

#include <QCoreApplication>

namespace styleirl::studio {

namespace {

QString tr(const char* text, int n = -1) {
  return QCoreApplication::translate("HazardOverlays", text, nullptr, n);
}

// The path clip playing at t and the seconds since it began.
std::pair<int, double> clip_at(const ClipPath& path, double t) {
  const double fps = path.motion().fps;
  const int frame = static_cast<int>(t * fps + 1e-6);
  int k = 0;
  while (k + 1 < path.num_clips() && path.clip_start(k + 1) <= frame) ++k;
  return {k, std::max(0.0, t - path.clip_start(k) / fps)};
}

float progress(double since, double seconds) {
  return static_cast<float>(std::clamp(since / seconds, 0.0, 1.0));
}

bool same_place(const ScenarioMdp::Bomb& a, const ScenarioMdp::Bomb& b) {
  return std::abs(a.x - b.x) < 1e-6 && std::abs(a.z - b.z) < 1e-6;
}

void add_bombs(const ScenarioMdp& mdp, StateId before, StateId now, bool has_before, double since,
               render::SceneBuilder& builder) {
  const BombSchedule& schedule = mdp.environment().bombs;
  const std::vector<ScenarioMdp::Bomb> was =
      has_before ? mdp.bombs(before) : std::vector<ScenarioMdp::Bomb>{};
  for (const ScenarioMdp::Bomb& b : mdp.bombs(now)) {
    const bool carried = std::any_of(was.begin(), was.end(), [&](const ScenarioMdp::Bomb& o) {
      return same_place(o, b) && o.countdown == b.countdown + 1;
    });
    const float drop = has_before && !carried ? progress(since, kDropSeconds) : 1.0f;
    (void)builder.add_bomb({static_cast<float>(b.x), static_cast<float>(b.z)}, b.countdown,
                           schedule.fuse_steps, drop);
  }
  // A bomb with one step left went off as this clip began.
  for (const ScenarioMdp::Bomb& b : was) {
    if (b.countdown != 1) continue;
    (void)builder.add_blast({static_cast<float>(b.x), static_cast<float>(b.z)},
                            static_cast<float>(schedule.blast_radius_m),
                            progress(since, kBlastSeconds));
  }
}

void add_tiles(const ScenarioMdp& mdp, StateId before, StateId now, bool has_before, double since,
               render::SceneBuilder& builder) {
  const FloorSchedule& floor = mdp.environment().floor;
  const std::vector<int> counts = mdp.tile_countdowns(now);
  const std::vector<int> was = has_before ? mdp.tile_countdowns(before) : counts;
  for (size_t i = 0; i < floor.tiles.size() && i < counts.size(); ++i) {
    const FallingTile& tile = floor.tiles[i];
    const bool just_fell = counts[i] <= 0 && was[i] > 0;
    (void)builder.add_floor_tile({static_cast<float>(tile.min_x), static_cast<float>(tile.min_z)},
                                 {static_cast<float>(tile.max_x), static_cast<float>(tile.max_z)},
                                 counts[i], floor.warning_steps,
                                 just_fell ? progress(since, kFallSeconds) : 1.0f);
  }
}

}  // namespace

void add_hazards(const ScenarioMdp& mdp, const std::vector<StateId>& states, const ClipPath& path,
                 double t, render::SceneBuilder& builder) {
  if (states.empty() || path.num_clips() == 0) return;
  if (mdp.kind() != ScenarioKind::kBombardment && mdp.kind() != ScenarioKind::kFloor) return;
  auto [k, since] = clip_at(path, t);
  if (k >= static_cast<int>(states.size())) {
    k = static_cast<int>(states.size()) - 1;
    since = 1e9;  // past what the states tell: no animation
  }
  const StateId now = states[static_cast<size_t>(k)];
  const StateId before = k > 0 ? states[static_cast<size_t>(k - 1)] : now;
  if (mdp.kind() == ScenarioKind::kBombardment) {
    add_bombs(mdp, before, now, k > 0, since, builder);
  } else {
    add_tiles(mdp, before, now, k > 0, since, builder);
  }
}

QString hazard_state_text(const ScenarioMdp& mdp, StateId s) {
  if (mdp.kind() == ScenarioKind::kBombardment) {
    QStringList bombs;
    for (const ScenarioMdp::Bomb& b : mdp.bombs(s)) {
      bombs << tr("%n step(s) to the blast at z %1 m", b.countdown).arg(b.z, 0, 'f', 1);
    }
    return bombs.isEmpty() ? tr("bombs: none live")
                           : tr("bombs: ") + bombs.join(QStringLiteral(", "));
  }
  if (mdp.kind() != ScenarioKind::kFloor) return {};
  const std::vector<int> counts = mdp.tile_countdowns(s);
  const std::vector<FallingTile>& tiles = mdp.environment().floor.tiles;
  int fallen = 0, next = -1;
  for (size_t i = 0; i < counts.size(); ++i) {
    if (counts[i] <= 0) {
      ++fallen;
    } else if (next < 0 || counts[i] < counts[static_cast<size_t>(next)]) {
      next = static_cast<int>(i);
    }
  }
  QString text = tr("time step %1 · tiles: %2 of %3 fallen")
                     .arg(mdp.decode(s).phase)
                     .arg(fallen)
                     .arg(counts.size());
  if (next >= 0 && next < static_cast<int>(tiles.size())) {
    text +=
        tr(", next in %n step(s)", counts[static_cast<size_t>(next)]) +
        QStringLiteral(" (%1)").arg(QString::fromStdString(tiles[static_cast<size_t>(next)].name));
  }
  return text;
}

}  // namespace styleirl::studio
