// The map builder's behaviour (Section 5.2) and the builders' refusals: obstacles keep the
// character out, low ones only jump clips cross, the goal absorbs, counts add up, and bad
// selections or starts give one message naming the item.

#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>

#include "tests/core/scenario/scenario_test_util.h"

namespace styleirl {
namespace {

std::shared_ptr<const ScenarioMdp> build(const Environment& env, const BuildOptions& o = {}) {
  Result<std::shared_ptr<const ScenarioMdp>> m = build_scenario(env, testing::starter_clips(), o);
  INFO((m.ok() ? "" : m.error()));
  REQUIRE(m.ok());
  return *m;
}

std::string build_error(const Environment& env, const BuildOptions& o = {}) {
  Result<std::shared_ptr<const ScenarioMdp>> m = build_scenario(env, testing::starter_clips(), o);
  REQUIRE_FALSE(m.ok());
  return m.error();
}

double box_distance(double x, double z, const Obstacle& o) {
  return std::hypot(std::max({o.min_x - x, 0.0, x - o.max_x}),
                    std::max({o.min_z - z, 0.0, z - o.max_z}));
}

TEST_CASE("map: states stand clear of obstacles, only jumps cross the low one", "[scenario]") {
  const Environment env = testing::small_map();
  const auto m = build(env);
  const Mdp& mdp = m->mdp();
  int jumps_over = 0;
  for (StateId s = 0; s < mdp.num_states(); ++s) {
    if (m->is_goal(s)) continue;
    const WorldPose p = m->world_pose(s);
    for (const Obstacle& o : env.obstacles) REQUIRE(box_distance(p.x, p.z, o) >= 0.25);
    for (int a = 0; a < mdp.num_actions(s); ++a) {
      if (mdp.phi(mdp.first_edge(s) + a)[2] == 0) continue;  // jump_over
      ++jumps_over;
      REQUIRE(m->clip(m->action_clip(s, a)).tags.jump);
      const StateId t = mdp.next(mdp.first_edge(s) + a);
      REQUIRE_FALSE(m->is_goal(t));
      // The jump's chord passes over the crate (0.8..2.4, 1.5..1.7).
      const WorldPose q = m->world_pose(t);
      bool over = false;
      for (double u = 0; u <= 1; u += 0.01) {
        const double x = p.x + u * (q.x - p.x), z = p.z + u * (q.z - p.z);
        over = over || box_distance(x, z, env.obstacles[0]) < 0.1;
      }
      CHECK(over);
    }
  }
  CHECK(jumps_over > 0);
  const BuildReport& r = m->report();
  CHECK(r.actions_dropped_blocked > 0);
  CHECK(r.actions_dropped_off_map > 0);
  CHECK(r.states_bound == int64_t{r.clips_used} * 16 * 16 * 16 + 1);
  CHECK(r.clips_used == 20);
}

TEST_CASE("map: the goal is one absorbing state, entered only inside the region", "[scenario]") {
  const Environment env = testing::small_map();
  const auto m = build(env);
  const Mdp& mdp = m->mdp();
  int goals = 0, entries = 0;
  for (StateId s = 0; s < mdp.num_states(); ++s) {
    if (m->is_goal(s)) {
      ++goals;
      REQUIRE(mdp.num_actions(s) == 1);
      CHECK(mdp.next(mdp.first_edge(s)) == s);
      CHECK(mdp.phi(mdp.first_edge(s))[1] == 1.0f);
      CHECK(m->action_clip(s, 0) == -1);
      continue;
    }
    for (int a = 0; a < mdp.num_actions(s); ++a) {
      const EdgeId e = mdp.first_edge(s) + a;
      CHECK(mdp.phi(e)[1] == 0.0f);
      if (!m->is_goal(mdp.next(e))) continue;
      ++entries;
      Trajectory t{{{s, a}}};
      const WorldPose end = m->poses(t).back();
      CHECK(env.goal->contains(end.x, end.z));
    }
  }
  CHECK(goals == 1);
  CHECK(entries > 0);
}

TEST_CASE("map: tall walls cut the map in two, and the far side is never reached", "[scenario]") {
  Environment env = testing::small_map();
  env.obstacles = {{"wall", 0, 1.5, 3.2, 1.7, 2.0}};
  env.goal = Region{1.2, 0.0, 2.0, 0.3};
  const auto m = build(env);
  for (StateId s = 0; s < m->mdp().num_states(); ++s) {
    if (!m->is_goal(s)) REQUIRE(m->world_pose(s).z < 1.5);
  }
}

TEST_CASE("map: every clip keeps a landing at 8 heading slots; narrow bounds drop some",
          "[scenario]") {
  Environment env = testing::small_map();
  env.grid.heading_slots = 8;
  CHECK(build(env)->report().landings_dropped == 0);
  BuildOptions strict;
  strict.widen_to_grid = false;
  const auto narrow = build(env, strict);
  CHECK(narrow->report().landings_dropped > 0);
  CHECK(narrow->report().actions_dropped_warp > 0);
}

TEST_CASE("builders refuse bad selections and starts naming them", "[scenario]") {
  Environment env = testing::small_map();
  env.clips = {{}, {"wlak"}, {}};
  CHECK(build_error(env) ==
        "small_map: clips: unknown tag \"wlak\" (tags are stand, walk, run, jump, sidestep, "
        "backward, turn)");
  env.clips = {{"walk", "no_such_take"}, {}, {}};
  CHECK(build_error(env) == "small_map: clips: no take \"no_such_take\" in the motion library");
  env.clips = {{"walk_start"}, {}, {}};
  CHECK(build_error(env).find("small_map: clips: the 2 selected clips have no usable component") ==
        0);
  env = testing::small_map();
  env.starts[1].clip = "run:0";
  CHECK(build_error(env) ==
        "small_map: start 1: clip \"run:0\" is not among the MDP's clips (not selected, or "
        "outside the largest strongly connected component of the selection)");
  env.starts[1].clip = "moonwalk:0";
  CHECK(build_error(env).find("no such clip in the motion library") != std::string::npos);
  // Start 1 walks in a pocket of walls, with no clip to stand or turn in place: no way on.
  env = testing::small_map();
  env.size_x = env.size_z = 8;
  env.clips = {{"walk", "walk_turn_left_45", "walk_turn_right_45"}, {}, {}};
  env.obstacles = {{"n", 0.0, 1.0, 1.2, 1.2, 2}, {"e", 1.0, 0.0, 1.2, 1.0, 2}};
  env.goal = Region{6.5, 6.5, 7.5, 7.5};
  env.starts = {{"walk:1", 4, 4, 0, 0}, {"walk:1", 0.5, 0.5, 0, 0}};
  CHECK(build_error(env).find("small_map: start 1 has no way on") == 0);
  env = testing::small_map();
  env.gamma = 1.5;
  CHECK(build_error(env) == "small_map: \"gamma\" is 1.5, expected a number in (0, 1)");
}

TEST_CASE("a set cancel flag stops the build", "[scenario]") {
  std::atomic<bool> cancel{true};
  BuildOptions o;
  o.cancel = &cancel;
  CHECK(build_error(testing::small_map(), o) == "small_map: cancelled");
}

}  // namespace
}  // namespace styleirl
