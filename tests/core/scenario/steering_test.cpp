// The recorder's clip choice rule (core/scenario/steering.h) on real built MDPs: it follows the
// stick's direction and speed, takes a jump only when asked, stops on stop, and in navigation
// the stick sets the desired direction the state holds.

#include <catch2/catch.hpp>

#include <cmath>

#include "core/scenario/environment_json.h"
#include "core/scenario/steering.h"
#include "tests/core/scenario/scenario_test_util.h"

namespace styleirl {
namespace {

constexpr double kDeg = M_PI / 180;

std::shared_ptr<const ScenarioMdp> build(const Environment& env) {
  Result<std::shared_ptr<const ScenarioMdp>> m = build_scenario(env, testing::starter_clips());
  INFO((m.ok() ? "" : m.error()));
  REQUIRE(m.ok());
  return *m;
}

StateId next_state(const ScenarioMdp& m, StateId s, int action) {
  return m.mdp().next(m.mdp().first_edge(s) + action);
}

std::shared_ptr<const ScenarioMdp> shipped(const std::string& name) {
  Result<Environment> env =
      load_environment(std::string(STYLEIRL_SOURCE_DIR) + "/assets/environments/" + name);
  REQUIRE(env.ok());
  return build(*env);
}

const ClipTags& tags_of(const ScenarioMdp& m, const ClipScore& c) { return m.clip(c.clip).tags; }

double turn_of(const ScenarioMdp& m, StateId s, const ClipScore& c) {
  return m.landing(m.mdp().first_edge(s) + c.action)->target.dtheta;
}

// Drives from s for n steps with one input, each step's direction from the state (navigation)
// or toward world heading `heading` (map); returns the states visited after each step.
std::vector<StateId> drive(const ScenarioMdp& m, StateId s, SteeringInput in, double heading,
                           int n) {
  std::vector<StateId> out;
  for (int k = 0; k < n; ++k) {
    in.direction = steering_direction(m, s, heading);
    const ClipScore c = choose_clip(m, s, in);
    REQUIRE(c.action >= 0);
    s = next_state(m, s, c.action);
    out.push_back(s);
  }
  return out;
}

TEST_CASE("steering: the choice is the lowest total of the documented scores", "[scenario]") {
  const auto m = build(testing::small_navigation());
  for (StateId s : {StateId{0}, StateId{17}, static_cast<StateId>(m->mdp().num_states() - 1)}) {
    for (double dir : {0.0, 1.0, -2.0, 3.1}) {
      const SteeringInput in{.direction = dir, .speed = 0.8, .jump = false, .stop = false};
      const std::vector<ClipScore> all = score_clips(*m, s, in);
      REQUIRE(static_cast<int>(all.size()) == m->mdp().num_actions(s));
      SteeringParams one_step;
      one_step.lookahead = 1;
      const ClipScore best = choose_clip(*m, s, in, one_step);
      for (const ClipScore& c : all) {
        CHECK(best.total() <= c.total());
        if (c.total() == best.total()) CHECK(best.action <= c.action);
        // heading cost: |wrap(delta - turn)| (+ half the travel error for a moving clip)
        CHECK(c.heading >= std::abs(wrap_angle(dir - turn_of(*m, s, c))) / kDeg - 1e-9);
      }
    }
  }
}

TEST_CASE("steering: navigation follows the desired direction the state holds", "[scenario]") {
  const auto m = shipped("navigation.json");
  const StateId stand = m->mdp().start_states()[0];  // stand_idle, desired straight ahead
  REQUIRE(m->clip(m->decode(stand).clip).tags.stand);

  // Not steering: stay standing, without turning.
  const ClipScore still = choose_clip(*m, stand, SteeringInput{});
  CHECK(tags_of(*m, still).stand);
  CHECK(std::abs(turn_of(*m, stand, still)) < 10 * kDeg);

  // The stick sets the state's desired direction: 90 degrees to the left.
  const StateId left = with_desired_direction(*m, stand, 90 * kDeg);
  REQUIRE(left != stand);
  CHECK(m->decode(left).clip == m->decode(stand).clip);
  CHECK(steering_direction(*m, left, 0.0) == Approx(90 * kDeg).margin(1e-9));
  CHECK(with_desired_direction(*m, left, 0.0) == stand);

  // Walking toward it: within a few steps the character moves, turned toward it.
  const std::vector<StateId> path = drive(*m, left, {.speed = 1}, 0, 8);
  const double rel = steering_direction(*m, path.back(), 0);
  CHECK(std::abs(rel) < 30 * kDeg);
  const LibraryClipInfo& last = m->clip(m->decode(path.back()).clip);
  CHECK_FALSE(last.tags.stand);
  CHECK(last.tags.speed_mps > 0.8);
  CHECK(last.tags.speed_mps < 2.2);

  // Run held: it speeds up to a run clip.
  const std::vector<StateId> run = drive(*m, path.back(), {.speed = 1, .run = true}, 0, 6);
  CHECK(m->clip(m->decode(run.back()).clip).tags.run);

  // Asked to go back the way it came, it turns round.
  const StateId behind = with_desired_direction(*m, path.back(), 180 * kDeg);
  const std::vector<StateId> round = drive(*m, behind, {.speed = 1}, 0, 8);
  CHECK(std::abs(steering_direction(*m, round.back(), 0)) < 30 * kDeg);

  // Stop held: it comes to a stand.
  const std::vector<StateId> stop = drive(*m, run.back(), {.speed = 1, .stop = true}, 0, 8);
  CHECK(m->clip(m->decode(stop.back()).clip).tags.stand);
}

TEST_CASE("steering: on a map the stick turns the character to its world direction", "[scenario]") {
  const auto m = shipped("map_open_6m.json");
  const StateId start = m->mdp().start_states()[0];  // facing +Z
  // The direction is the world heading minus the state's.
  CHECK(steering_direction(*m, start, 0.5) == Approx(0.5 - m->world_pose(start).heading));
  CHECK(with_desired_direction(*m, start, 1.0) == start);  // maps hold no direction

  // Walk forward a few steps, then steer to the world's +X (heading +90): it turns left.
  std::vector<StateId> path = drive(*m, start, {.speed = 1}, 0, 3);
  const StateId walking = path.back();
  // Within two clips it turns left toward +X, or right toward -X.
  for (const double side : {1.0, -1.0}) {
    double most = 0;
    StateId s = walking;
    for (int k = 0; k < 2; ++k) {
      const ClipScore c = choose_clip(
          *m, s, {.direction = steering_direction(*m, s, side * 90 * kDeg), .speed = 1});
      most = std::max(most, side * turn_of(*m, s, c));
      s = next_state(*m, s, c.action);
    }
    CHECK(most > 20 * kDeg);
  }
  // Held to the left, the heading comes round to +90 degrees.
  path = drive(*m, walking, {.speed = 1}, 90 * kDeg, 4);
  CHECK(std::abs(wrap_angle(m->world_pose(path.back()).heading - 90 * kDeg)) < 25 * kDeg);
}

TEST_CASE("steering: a jump is taken when asked and offered, never otherwise", "[scenario]") {
  const auto m = shipped("map_open_6m.json");
  int offered = 0, taken_asked = 0;
  for (StateId s = 0; s < static_cast<StateId>(m->mdp().num_states()); s += 7) {
    bool has_jump = false, only_jump = true;
    for (const ClipScore& c : score_clips(*m, s, {})) {
      has_jump |= tags_of(*m, c).jump;
      only_jump &= tags_of(*m, c).jump;
    }
    const double toward = steering_direction(*m, s, 0.0);
    const ClipScore plain = choose_clip(*m, s, {.direction = toward, .speed = 1});
    if (plain.action >= 0 && !only_jump) CHECK_FALSE(tags_of(*m, plain).jump);
    if (!has_jump) continue;
    ++offered;
    const ClipScore jump = choose_clip(*m, s, {.direction = toward, .speed = 1, .jump = true});
    taken_asked += tags_of(*m, jump).jump ? 1 : 0;
  }
  REQUIRE(offered > 10);
  // Looking ahead, a jump a step later can beat one now; most of the time it is taken at once.
  CHECK(taken_asked * 10 >= offered * 8);
}

TEST_CASE("steering: the goal state offers no clip", "[scenario]") {
  const auto m = build(testing::small_map());
  const std::optional<StateId> goal = m->encode({.clip = -1, .scenario = 1});
  REQUIRE(goal);
  CHECK(score_clips(*m, *goal, {.speed = 1}).empty());
  CHECK(choose_clip(*m, *goal, {.speed = 1}).action == -1);
}

}  // namespace
}  // namespace styleirl
