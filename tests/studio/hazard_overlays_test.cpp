// The viewport's scenario hazards without a display (app/studio/hazard_overlays.h): a real
// bombardment corridor and a real falling floor (small ones, quick to build), a rollout baked
// into a take, and the scene at moments of the playback clock: bombs with their countdowns,
// dropping and exploding at clip boundaries; tiles warned, falling into their pits; the state
// overlay's timers.

#include <catch2/catch.hpp>

#include <cmath>

#include "app/studio/hazard_overlays.h"
#include "app/studio/studio_paths.h"
#include "core/scenario/build_scenario.h"
#include "core/scenario/environment_json.h"
#include "core/solve/rollout.h"

using namespace styleirl;
using namespace styleirl::studio;

namespace {

std::shared_ptr<const ClipLibrary> library() {
  static const std::shared_ptr<const ClipLibrary> lib = [] {
    Result<ClipLibrary> l = ClipLibrary::load({(assets_dir() + "/motions").toStdString()});
    REQUIRE(l);
    return std::make_shared<const ClipLibrary>(std::move(*l));
  }();
  return lib;
}

const char* kClips = R"("clips": {"takes": ["stand_idle", "walk_start", "walk", "walk_stop",
    "walk_turn_left_45", "walk_turn_right_45", "turn_in_place_left_90",
    "turn_in_place_right_90"]},)";

std::shared_ptr<const ScenarioMdp> build(const std::string& json) {
  Result<Environment> env = parse_environment(json, "test");
  REQUIRE(env);
  Result<std::shared_ptr<const ScenarioMdp>> mdp = build_scenario(*env, library());
  INFO((mdp ? "" : mdp.error()));
  REQUIRE(mdp);
  return *mdp;
}

std::shared_ptr<const ScenarioMdp> corridor() {
  return build(std::string(R"({"format": "styleirl-environment/1", "name": "short corridor",
    "scenario": "bombardment", "size_m": [1.6, 4], "discretization": {"cell_m": 0.4,
    "heading_slots": 8},)") +
               kClips + R"("character_radius_m": 0.2, "bombs": {"period_steps": 3,
    "fuse_steps": 5, "blast_radius_m": 1.0, "cell_m": 0.4, "drop": "above"},
    "starts": [{"clip": "stand_idle:0", "x": 0.8, "z": 2.0, "heading_deg": 0}]})");
}

std::shared_ptr<const ScenarioMdp> floor() {
  return build(std::string(R"({"format": "styleirl-environment/1", "name": "small floor",
    "scenario": "floor", "size_m": [2.4, 2.4], "discretization": {"cell_m": 0.4,
    "heading_slots": 8},)") +
               kClips + R"("character_radius_m": 0.2, "floor": {"warning_steps": 3, "tiles": [
    {"name": "sw", "min": [0, 0], "max": [1.2, 1.2], "fall_step": 2},
    {"name": "se", "min": [1.2, 0], "max": [2.4, 1.2], "fall_step": 3},
    {"name": "ne", "min": [1.2, 1.2], "max": [2.4, 2.4], "fall_step": 5},
    {"name": "nw", "min": [0, 1.2], "max": [1.2, 2.4], "fall_step": 9}]},
    "starts": [{"clip": "stand_idle:0", "x": 0.6, "z": 0.6, "heading_deg": 0}]})");
}

struct Take {
  std::vector<StateId> states;
  std::shared_ptr<const ClipPath> path;
  double start(int k) const { return path->clip_start(k) / path->motion().fps; }
  double end(int k) const { return k + 1 < path->num_clips() ? start(k + 1) : path->seconds(); }
};

// The first action of every state, for n steps from the first start.
Take take(const ScenarioMdp& mdp, int n) {
  const Policy policy(static_cast<size_t>(mdp.mdp().num_states()), 0);
  const Trajectory t = record_policy(mdp.mdp(), policy, mdp.mdp().start_states()[0], n);
  Result<ClipPath> path = mdp.play(t);
  REQUIRE(path);
  Take out;
  for (const Step& s : t.steps) out.states.push_back(s.state);
  out.path = std::make_shared<const ClipPath>(std::move(*path));
  REQUIRE(out.path->num_clips() == static_cast<int>(out.states.size()));
  return out;
}

render::Scene scene_at(const ScenarioMdp& mdp, const Take& t, double seconds) {
  render::SceneBuilder b;
  add_hazards(mdp, t.states, *t.path, seconds, b);
  return b.take();
}

int solid_balls(const render::Scene& s) {
  int n = 0;
  for (const render::Ball& b : s.balls) n += b.alpha >= 1 ? 1 : 0;
  return n;
}
int blasts(const render::Scene& s) { return static_cast<int>(s.balls.size()) - solid_balls(s); }

}  // namespace

TEST_CASE("bombs are drawn with their countdowns, drop at their step and explode at the end",
          "[studio][hazards]") {
  const auto mdp = corridor();
  const Take t = take(*mdp, 14);
  bool dropped = false, exploded = false;
  for (int k = 0; k < static_cast<int>(t.states.size()); ++k) {
    const std::vector<ScenarioMdp::Bomb> bombs = mdp->bombs(t.states[static_cast<size_t>(k)]);
    const double mid = 0.5 * (t.start(k) + t.end(k));
    const render::Scene s = scene_at(*mdp, t, mid);
    // A bomb and its fuse's spark, labelled with its countdown.
    REQUIRE(solid_balls(s) == 2 * static_cast<int>(bombs.size()));
    REQUIRE(s.labels.size() == bombs.size());
    for (size_t i = 0; i < bombs.size(); ++i) {
      CHECK(s.labels[i].text == std::to_string(bombs[i].countdown));
      CHECK(std::abs(s.balls[2 * i].centre.z() - bombs[i].z) < 1e-4);
    }
    if (k == 0) continue;
    const std::vector<ScenarioMdp::Bomb> was = mdp->bombs(t.states[static_cast<size_t>(k - 1)]);
    const bool blast = std::any_of(was.begin(), was.end(),
                                   [](const ScenarioMdp::Bomb& b) { return b.countdown == 1; });
    // At the clip's start the blast shows; once its animation is over it is gone.
    CHECK(blasts(scene_at(*mdp, t, t.start(k) + 0.02)) == (blast ? 1 : 0));
    if (t.end(k) - t.start(k) > kBlastSeconds + 0.05) {
      CHECK(blasts(scene_at(*mdp, t, t.start(k) + kBlastSeconds + 0.02)) == 0);
    }
    exploded |= blast;
    // A bomb dropped as the clip began falls from high up, then lies on the ground.
    if (bombs.size() > was.size() || (was.empty() && !bombs.empty())) {
      const render::Scene early = scene_at(*mdp, t, t.start(k) + 0.01);
      const float top = std::max_element(early.balls.begin(), early.balls.end(),
                                         [](const render::Ball& a, const render::Ball& b) {
                                           return a.centre.y() < b.centre.y();
                                         })
                            ->centre.y();
      CHECK(top > 1.5f);
      if (t.end(k) - t.start(k) > kDropSeconds + 0.05) {
        for (const render::Ball& b : scene_at(*mdp, t, t.start(k) + kDropSeconds + 0.02).balls) {
          CHECK(b.centre.y() < 0.5f);
        }
      }
      dropped = true;
    }
  }
  CHECK(dropped);
  CHECK(exploded);
  // The overlay's line names every live bomb's timer.
  const StateId s = t.states[2];
  const QString line = hazard_state_text(*mdp, s);
  INFO(line.toStdString());
  CHECK(line.startsWith("bombs: "));
  for (const ScenarioMdp::Bomb& b : mdp->bombs(s)) {
    CHECK(line.contains(QStringLiteral("%1 step").arg(b.countdown)));
  }
}

TEST_CASE("floor tiles are warned, fall away at their step into a pit, and stay fallen",
          "[studio][hazards]") {
  const auto mdp = floor();
  const Take t = take(*mdp, 10);
  const int n = static_cast<int>(t.states.size());
  REQUIRE(n >= 6);
  bool fell = false;
  for (int k = 0; k < n; ++k) {
    const std::vector<int> counts = mdp->tile_countdowns(t.states[static_cast<size_t>(k)]);
    REQUIRE(counts.size() == 4u);
    const render::Scene s = scene_at(*mdp, t, 0.5 * (t.start(k) + t.end(k)));
    int pits = 0, warned = 0;
    for (const render::FloorTile& tile : s.tiles) {
      const bool pit = tile.color.r == render::kPitColor.r && tile.color.g == render::kPitColor.g;
      pits += pit ? 1 : 0;
    }
    for (int c : counts) {
      warned += c > 0 && c <= 3 ? 1 : 0;
    }
    CHECK(s.tiles.size() == 4u);
    CHECK(pits == static_cast<int>(
                      std::count_if(counts.begin(), counts.end(), [](int c) { return c <= 0; })));
    CHECK(static_cast<int>(s.labels.size()) == warned);
    if (k == 0) continue;
    const std::vector<int> was = mdp->tile_countdowns(t.states[static_cast<size_t>(k - 1)]);
    int falling = 0;
    for (size_t i = 0; i < 4; ++i) falling += counts[i] <= 0 && was[i] > 0 ? 1 : 0;
    // Its slab sinks through the floor as the clip begins, and is gone when it has fallen.
    CHECK(static_cast<int>(scene_at(*mdp, t, t.start(k) + 0.02).falling.size()) == falling);
    if (t.end(k) - t.start(k) > kFallSeconds + 0.05) {
      CHECK(scene_at(*mdp, t, t.start(k) + kFallSeconds + 0.02).falling.empty());
    }
    fell |= falling > 0;
  }
  CHECK(fell);
  const QString line = hazard_state_text(*mdp, t.states[1]);
  INFO(line.toStdString());
  CHECK(line.contains("tiles: "));
  CHECK(line.contains("of 4 fallen"));
}

TEST_CASE("map environments have no hazards to draw", "[studio][hazards]") {
  const auto mdp = build(std::string(R"({"format": "styleirl-environment/1", "name": "m",
    "scenario": "map", "size_m": [2.4, 2.4], "discretization": {"cell_m": 0.4,
    "heading_slots": 8},)") +
                         kClips + R"("goal": {"min": [1.6, 1.6], "max": [2.4, 2.4]},
    "starts": [{"clip": "stand_idle:0", "x": 0.6, "z": 0.6, "heading_deg": 0}]})");
  const Take t = take(*mdp, 3);
  const render::Scene s = scene_at(*mdp, t, 0.3);
  CHECK(s.balls.empty());
  CHECK(s.tiles.empty());
  CHECK(s.labels.empty());
  CHECK(hazard_state_text(*mdp, t.states[0]).isEmpty());
}
