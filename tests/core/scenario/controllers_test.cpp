// The scripted controllers that make the bundled styles' examples: each shows its style on
// small environments (so the examples teach what their names say).

#include <catch2/catch.hpp>

#include "core/scenario/controllers.h"
#include "core/scenario/environment_json.h"
#include "tests/core/scenario/scenario_test_util.h"

namespace styleirl {
namespace {

std::shared_ptr<const ScenarioMdp> build(const Environment& env) {
  Result<std::shared_ptr<const ScenarioMdp>> m = build_scenario(env, testing::starter_clips());
  INFO((m.ok() ? "" : m.error()));
  REQUIRE(m.ok());
  return *m;
}

struct Stats {
  double mean_speed = 0, backward_share = 0, jump_over = 0, face = 0;
  bool goal = false;
};

Stats run(const ScenarioMdp& m, const std::string& style, int start, int steps) {
  Result<Trajectory> t = run_scripted(m, style, m.mdp().start_states()[start], steps);
  REQUIRE(t.ok());
  REQUIRE(!t->steps.empty());
  Stats s;
  for (const Step& step : t->steps) {
    const EdgeId e = m.mdp().first_edge(step.state) + step.action;
    const LibraryClipInfo& clip = m.clip(m.action_clip(step.state, step.action));
    s.backward_share += clip.tags.backward;
    if (m.kind() == ScenarioKind::kNavigation) s.mean_speed += m.mdp().phi(e)[6];
    if (m.kind() == ScenarioKind::kMap) {
      s.jump_over += m.mdp().phi(e)[2];
      s.face += m.mdp().phi(e)[7];
    }
    s.goal = s.goal || m.is_goal(m.mdp().next(e));
  }
  const double n = static_cast<double>(t->steps.size());
  s.mean_speed /= n;
  s.backward_share /= n;
  s.face /= n;
  return s;
}

TEST_CASE("controllers: navigation styles walk, walk backwards and run", "[scenario]") {
  Result<Environment> env =
      load_environment(std::string(STYLEIRL_SOURCE_DIR) + "/assets/environments/navigation.json");
  REQUIRE(env.ok());
  const auto m = build(*env);
  for (int start : {0, 2}) {  // desired direction ahead, then behind
    const Stats walk = run(*m, "walk", start, 20), back = run(*m, "backward", start, 20),
                fast = run(*m, "run", start, 20);
    CHECK(back.backward_share > 0.6);
    CHECK(walk.backward_share < back.backward_share);
    CHECK(fast.backward_share < back.backward_share);
    CHECK(fast.mean_speed > 2.0);
    CHECK(fast.mean_speed > walk.mean_speed + 1);
  }
}

TEST_CASE("controllers: every map style reaches the goal, only the playful one jumps",
          "[scenario]") {
  const auto m = build(testing::small_map());
  double jumps_normal = 0, jumps_playful = 0, face_normal = 0, face_watchful = 0;
  for (int start : {0, 1}) {
    const Stats normal = run(*m, "normal", start, 60), playful = run(*m, "playful", start, 60),
                watchful = run(*m, "watchful", start, 60);
    CHECK(normal.goal);
    CHECK(playful.goal);
    CHECK(watchful.goal);
    jumps_normal += normal.jump_over;
    jumps_playful += playful.jump_over;
    face_normal += normal.face;
    face_watchful += watchful.face;
  }
  CHECK(jumps_normal == 0);
  CHECK(jumps_playful >= 1);
  CHECK(face_watchful > face_normal);
}

TEST_CASE("controllers: an unknown style is refused", "[scenario]") {
  const auto m = build(testing::small_map());
  Result<Trajectory> t = run_scripted(*m, "run", 0, 10);
  REQUIRE_FALSE(t.ok());
  CHECK(t.error() == "no scripted controller \"run\" for the map scenario");
}

}  // namespace
}  // namespace styleirl
