// The bombardment (Section 5.3) and falling-floor builders: the bombs' and tiles' dynamics as
// the environment defines them, what a renderer reads back (bombs with countdowns, tiles'
// countdowns), the scripted styles' signatures, and the shipped styles' signatures on a
// corridor and a floor none of their examples came from.

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/scenario/controllers.h"
#include "core/scenario/environment_json.h"
#include "core/scenario/examples.h"
#include "core/scenario/statistics.h"
#include "core/solve/optimal_policy.h"
#include "core/solve/rollout.h"
#include "tests/core/scenario/scenario_test_util.h"

namespace styleirl {
namespace {

std::shared_ptr<const ScenarioMdp> build(const Environment& env) {
  Result<std::shared_ptr<const ScenarioMdp>> m = build_scenario(env, testing::starter_clips());
  INFO((m.ok() ? "" : m.error()));
  REQUIRE(m.ok());
  return *m;
}

double distance(const WorldPose& a, const WorldPose& b) { return std::hypot(a.x - b.x, a.z - b.z); }

TEST_CASE("bombardment: a bomb every three steps, exploding six steps after its drop",
          "[scenario]") {
  const auto m = build(testing::small_corridor());
  const Mdp& mdp = m->mdp();
  // The start: phase 0, one bomb just dropped above the character.
  const ScenarioState s0 = m->decode(mdp.start_states()[0]);
  CHECK(s0.phase == 0);
  CHECK(s0.bombs[0] == -1);
  CHECK(s0.bombs[1] == m->bomb_cell_at(2.1));
  const std::vector<ScenarioMdp::Bomb> b0 = m->bombs(mdp.start_states()[0]);
  REQUIRE(b0.size() == 1);
  CHECK(b0[0].countdown == 6);
  CHECK(std::abs(b0[0].x - 0.8) < 1e-9);
  int explosions = 0, damages = 0;
  for (StateId s = 0; s < mdp.num_states(); ++s) {
    const ScenarioState st = m->decode(s);
    for (const ScenarioMdp::Bomb& b : m->bombs(s)) {
      CHECK(b.countdown >= 1);
      CHECK(b.countdown <= 6);
    }
    for (int a = 0; a < mdp.num_actions(s); ++a) {
      const EdgeId e = mdp.first_edge(s) + a;
      const StateId t = mdp.next(e);
      const ScenarioState nt = m->decode(t);
      REQUIRE(nt.phase == (st.phase + 1) % 3);
      const WorldPose at = m->world_pose(t);
      const bool damaged = mdp.phi(e)[0] > 0.5f;
      if (st.phase == 2) {
        // The older bomb explodes as the step ends; the newer becomes the older; a new one
        // falls on the character's landing.
        CHECK(nt.bombs[0] == st.bombs[1]);
        CHECK(nt.bombs[1] == m->bomb_cell_at(at.z));
        const bool hit = st.bombs[0] >= 0 && distance(at, m->bomb_position(st.bombs[0])) < 1.0;
        CHECK(damaged == hit);
        explosions += st.bombs[0] >= 0;
        damages += damaged;
      } else {
        CHECK(nt.bombs == st.bombs);
        CHECK_FALSE(damaged);
      }
    }
  }
  CHECK(explosions > 0);
  CHECK(damages > 0);
  CHECK(damages < explosions);
}

TEST_CASE("bombardment: bombs dropped ahead fall in front of the character", "[scenario]") {
  Environment ahead = testing::small_corridor();
  ahead.bombs.drop = BombSchedule::Drop::kAhead;
  ahead.bombs.ahead_m = 1.2;
  const auto m = build(ahead);
  const ScenarioState s0 = m->decode(m->mdp().start_states()[0]);  // z 2.1 facing +z
  CHECK(s0.bombs[1] == m->bomb_cell_at(3.3));
  const ScenarioState s1 = m->decode(m->mdp().start_states()[1]);  // z 1.3 facing -z
  CHECK(s1.bombs[1] == m->bomb_cell_at(0.1));
}

TEST_CASE("floor: standing on a fallen tile is damage, tiles about to fall fill the slots",
          "[scenario]") {
  const auto m = build(testing::small_floor());
  const Mdp& mdp = m->mdp();
  const Environment& env = m->environment();
  int damages = 0, warned = 0;
  for (StateId s = 0; s < mdp.num_states(); ++s) {
    const ScenarioState st = m->decode(s);
    const std::vector<int> countdowns = m->tile_countdowns(s);
    REQUIRE(countdowns.size() == env.floor.tiles.size());
    for (size_t k = 0; k < countdowns.size(); ++k) {
      CHECK(countdowns[k] == env.floor.tiles[k].fall_step - st.phase);
    }
    for (int a = 0; a < mdp.num_actions(s); ++a) {
      const EdgeId e = mdp.first_edge(s) + a;
      const ScenarioState nt = m->decode(mdp.next(e));
      CHECK(nt.phase == std::min(st.phase + 1, 10));
      const WorldPose at = m->world_pose(mdp.next(e));
      bool fallen = false;
      for (const FallingTile& t : env.floor.tiles) {
        const bool on = at.x >= t.min_x && at.x <= t.max_x && at.z >= t.min_z && at.z <= t.max_z;
        fallen = fallen || (on && t.fall_step <= st.phase + 1);
      }
      CHECK((mdp.phi(e)[0] > 0.5f) == fallen);
      damages += fallen;
      warned += mdp.phi(e)[4] > 0;
    }
  }
  CHECK(damages > 0);
  CHECK(warned > 0);
  CHECK(m->bombs(0).empty());
}

TEST_CASE("bombardment: a sliced example starts mid-way and replays", "[scenario]") {
  const auto m = build(testing::small_corridor());
  Result<Trajectory> run = run_scripted(*m, "relaxed", m->mdp().start_states()[0], 20);
  REQUIRE(run.ok());
  Trajectory piece;
  piece.steps.assign(run->steps.begin() + 7, run->steps.end());
  const ScenarioExample ex = decode_trajectory(*m, piece, "piece");
  REQUIRE(ex.start_state.phase.has_value());
  CHECK(*ex.start_state.phase == 1);
  CHECK(ex.start_state.bombs_z[0].has_value());
  CHECK(ex.start_state.bombs_z[1].has_value());
  // Through the file format and back.
  ExampleSet set{"relaxed", {ex}};
  Result<ExampleSet> back = parse_examples(examples_to_json(set), "mem");
  REQUIRE(back.ok());
  REQUIRE(back->examples.size() == 1);
  CHECK(back->examples[0] == ex);
  Result<Trajectory> replay = encode_example(*m, back->examples[0]);
  REQUIRE(replay.ok());
  CHECK(*replay == piece);
}

RolloutStatistics scripted(const ScenarioMdp& m, const std::string& style, int start) {
  Result<Trajectory> t = run_scripted(m, style, m.mdp().start_states()[start], 40);
  REQUIRE(t.ok());
  return rollout_statistics(m, *t);
}

TEST_CASE("controllers: the procrastinating style moves least, the scared one keeps away",
          "[scenario]") {
  const auto m = build(testing::small_corridor());
  for (int start : {0, 1}) {
    const RolloutStatistics relaxed = scripted(*m, "relaxed", start),
                            scared = scripted(*m, "scared", start),
                            lazy = scripted(*m, "procrastinating", start);
    INFO("start " << start << ": moving " << relaxed.moving_share << " " << scared.moving_share
                  << " " << lazy.moving_share << ", distance " << relaxed.mean_bomb_distance_m
                  << " " << scared.mean_bomb_distance_m << " " << lazy.mean_bomb_distance_m
                  << ", damage " << relaxed.damage_count << " " << scared.damage_count << " "
                  << lazy.damage_count);
    CHECK(lazy.moving_share < relaxed.moving_share);
    CHECK(lazy.moving_share < scared.moving_share);
    CHECK(scared.mean_bomb_distance_m > relaxed.mean_bomb_distance_m);
    CHECK(scared.mean_bomb_distance_m > lazy.mean_bomb_distance_m);
    // Bombs fall on the character every three steps: each style dodges nearly all of the ~13
    // explosions (turning at the corridor's end can cost one).
    CHECK(relaxed.damage_count <= 3);
    CHECK(scared.damage_count <= 3);
    CHECK(lazy.damage_count <= 3);
  }
}

// The shipped weights of a style: the bombardment's, or (prefix "floor") the floor's own.
std::vector<double> shipped_weights(const std::string& style, const std::string& prefix) {
  const std::string path =
      std::string(STYLEIRL_SOURCE_DIR) + "/assets/styles/" + prefix + "_" + style + ".style.json";
  std::ifstream f(path);
  REQUIRE(f.good());
  const nlohmann::json j = nlohmann::json::parse(f);
  return j.at("weights").get<std::vector<double>>();
}

RolloutStatistics shipped(const ScenarioMdp& m, const std::string& style, int start,
                          const std::string& prefix) {
  const std::vector<double> w = shipped_weights(style, prefix);
  REQUIRE(static_cast<int>(w.size()) == m.mdp().num_features());
  Result<Solution> solved = solve(m.mdp(), w);
  REQUIRE(solved.ok());
  const Trajectory t = record_policy(m.mdp(), solved->policy, m.mdp().start_states()[start], 40);
  return rollout_statistics(m, t);
}

// The signature on an environment no example came from, summed over its starts. On a floor
// the scared and the procrastinating style may both settle on a tile that never falls, so
// there only the relaxed one is held to keep closer to the hazards.
void check_shipped_signature(const Environment& env, const std::string& prefix = "bombardment") {
  const auto m = build(env);
  RolloutStatistics relaxed, scared, lazy;
  for (int start = 0; start < static_cast<int>(m->mdp().start_states().size()); ++start) {
    for (auto [style, sum] : {std::pair{"relaxed", &relaxed}, std::pair{"scared", &scared},
                              std::pair{"procrastinating", &lazy}}) {
      const RolloutStatistics r = shipped(*m, style, start, prefix);
      sum->moving_share += r.moving_share;
      sum->mean_bomb_distance_m += r.mean_bomb_distance_m;
      sum->damage_count += r.damage_count;
    }
  }
  INFO(env.name << ": moving " << relaxed.moving_share << " " << scared.moving_share << " "
                << lazy.moving_share << ", distance " << relaxed.mean_bomb_distance_m << " "
                << scared.mean_bomb_distance_m << " " << lazy.mean_bomb_distance_m << ", damage "
                << relaxed.damage_count << " " << scared.damage_count << " " << lazy.damage_count);
  CHECK(lazy.moving_share < relaxed.moving_share);
  CHECK(lazy.moving_share < scared.moving_share);
  CHECK(scared.mean_bomb_distance_m > relaxed.mean_bomb_distance_m);
  if (env.kind == ScenarioKind::kBombardment) {
    CHECK(scared.mean_bomb_distance_m > lazy.mean_bomb_distance_m);
  }
  // The scared and the procrastinating style take (almost) no damage. The relaxed one learned a
  // small damage weight from examples that take a little, and on a floor walks over fallen
  // tiles, so it is not held to this.
  const int starts = static_cast<int>(m->mdp().start_states().size());
  CHECK(scared.damage_count <= 2 * starts);
  CHECK(lazy.damage_count <= 2 * starts);
}

TEST_CASE("shipped bombardment styles keep their signatures on an unseen corridor", "[scenario]") {
  check_shipped_signature(testing::small_corridor());
  Environment ahead = testing::small_corridor();
  ahead.name = "small_corridor_ahead";
  ahead.bombs.drop = BombSchedule::Drop::kAhead;
  check_shipped_signature(ahead);
}

TEST_CASE("shipped bombardment styles run unchanged on the falling floor", "[scenario]") {
  check_shipped_signature(testing::small_floor());
}

TEST_CASE("controllers: on a floor the procrastinating style moves least", "[scenario]") {
  const auto m = build(testing::small_floor());
  for (int start : {0, 1}) {
    const RolloutStatistics relaxed = scripted(*m, "relaxed", start),
                            scared = scripted(*m, "scared", start),
                            lazy = scripted(*m, "procrastinating", start);
    INFO("start " << start << ": moving " << relaxed.moving_share << " " << scared.moving_share
                  << " " << lazy.moving_share << ", damage " << relaxed.damage_count << " "
                  << scared.damage_count << " " << lazy.damage_count);
    CHECK(lazy.moving_share < relaxed.moving_share);
    CHECK(scared.damage_count <= 3);
    CHECK(lazy.damage_count <= 3);
  }
}

}  // namespace
}  // namespace styleirl
