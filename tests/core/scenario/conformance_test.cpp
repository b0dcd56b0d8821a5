// The one conformance suite every scenario builder passes (issue 15): a valid MDP, every state
// with an action, deterministic transitions, decode and encode round-trip, features finite and
// within their documented ranges, examples replay to the same states, the reachable count
// within the formula's bound, and world poses that agree with the states.

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <set>

#include "core/scenario/examples.h"
#include "tests/core/scenario/scenario_test_util.h"

namespace styleirl {
namespace {

void check_structure(const ScenarioMdp& m) {
  const Mdp& mdp = m.mdp();
  REQUIRE(mdp.num_states() >= 1);
  REQUIRE(mdp.num_states() == m.report().states);
  REQUIRE(mdp.num_edges() == m.report().actions);
  REQUIRE(m.report().states <= m.report().states_bound);
  REQUIRE(m.report().states + m.report().states_pruned == m.report().states_reached);
  for (StateId s = 0; s < mdp.num_states(); ++s) {
    REQUIRE(mdp.num_actions(s) >= 1);
    std::set<int> clips;  // one action per clip: the clip determines the next state
    for (int a = 0; a < mdp.num_actions(s); ++a) {
      REQUIRE(mdp.next(mdp.first_edge(s) + a) < mdp.num_states());
      REQUIRE(clips.insert(m.action_clip(s, a)).second);
    }
  }
}

void check_reachable(const ScenarioMdp& m) {
  const Mdp& mdp = m.mdp();
  std::vector<char> seen(mdp.num_states(), 0);
  std::vector<StateId> stack(mdp.start_states().begin(), mdp.start_states().end());
  for (StateId s : stack) seen[s] = 1;
  int64_t count = static_cast<int64_t>(stack.size());
  while (!stack.empty()) {
    const StateId s = stack.back();
    stack.pop_back();
    for (int a = 0; a < mdp.num_actions(s); ++a) {
      const StateId t = mdp.next(mdp.first_edge(s) + a);
      if (!seen[t]) {
        seen[t] = 1;
        ++count;
        stack.push_back(t);
      }
    }
  }
  CHECK(count == mdp.num_states());  // pruning left no unreachable state
}

void check_decoding(const ScenarioMdp& m) {
  for (StateId s = 0; s < m.mdp().num_states(); ++s) {
    const ScenarioState st = m.decode(s);
    const std::optional<StateId> back = m.encode(st);
    REQUIRE(back.has_value());
    REQUIRE(*back == s);
  }
  ScenarioState outside;
  outside.clip = m.num_clips();
  CHECK_FALSE(m.encode(outside).has_value());
}

void check_features(const ScenarioMdp& m, bool all_vary) {
  const std::vector<FeatureInfo>& info = m.features();
  REQUIRE(static_cast<int>(info.size()) == m.mdp().num_features());
  for (size_t k = 0; k < info.size(); ++k) CHECK(info[k].name == m.mdp().feature_names()[k]);
  std::vector<double> lo(info.size(), 1e300), hi(info.size(), -1e300);
  for (EdgeId e = 0; e < static_cast<EdgeId>(m.mdp().num_edges()); ++e) {
    const std::span<const float> phi = m.mdp().phi(e);
    for (size_t k = 0; k < info.size(); ++k) {
      REQUIRE(std::isfinite(phi[k]));
      lo[k] = std::min(lo[k], static_cast<double>(phi[k]));
      hi[k] = std::max(hi[k], static_cast<double>(phi[k]));
    }
  }
  for (size_t k = 0; k < info.size(); ++k) {
    INFO(info[k].name);
    CHECK(lo[k] >= info[k].min - 1e-5);
    CHECK(hi[k] <= info[k].max + 1e-4 * std::max(1.0, std::abs(info[k].max)));
    if (all_vary) CHECK(hi[k] > lo[k]);  // varies somewhere, or it could teach nothing
  }
}

// Random walks from every start: stored as examples, they replay to the same steps, and the
// poses along them are the states' own.
void check_examples(const ScenarioMdp& m) {
  std::mt19937 rng(7);
  const Mdp& mdp = m.mdp();
  for (StateId start : mdp.start_states()) {
    Trajectory t;
    StateId s = start;
    for (int k = 0; k < 25 && !m.is_goal(s); ++k) {
      const int a = static_cast<int>(rng() % static_cast<unsigned>(mdp.num_actions(s)));
      t.steps.push_back({s, a});
      s = mdp.next(mdp.first_edge(s) + a);
    }
    const ScenarioExample ex = decode_trajectory(m, t, "walk");
    REQUIRE(ex.clips.size() == t.steps.size());
    Result<Trajectory> back = encode_example(m, ex);
    REQUIRE(back.ok());
    REQUIRE(back->steps.size() >= t.steps.size());
    back->steps.resize(t.steps.size());  // beyond: the goal's stay steps, if it reached it
    CHECK(*back == t);
    const std::vector<WorldPose> poses = m.poses(t);
    REQUIRE(poses.size() == t.steps.size() + 1);
    for (size_t k = 0; k + 1 < poses.size(); ++k) {
      const StateId next = mdp.next(mdp.first_edge(t.steps[k].state) + t.steps[k].action);
      if (m.is_goal(next)) continue;
      const WorldPose want = m.world_pose(next);
      if (m.kind() != ScenarioKind::kNavigation) {
        CHECK(std::abs(poses[k + 1].x - want.x) < 1e-6);
        CHECK(std::abs(poses[k + 1].z - want.z) < 1e-6);
      }
      CHECK(std::abs(std::remainder(poses[k + 1].heading - want.heading, 2 * M_PI)) < 1e-6);
    }
  }
}

void conformance(const Environment& env, bool all_vary = true) {
  const std::shared_ptr<const ClipLibrary> lib = testing::starter_clips();
  REQUIRE(lib);
  Result<std::shared_ptr<const ScenarioMdp>> built = build_scenario(env, lib);
  REQUIRE(built.ok());
  const ScenarioMdp& m = **built;
  check_structure(m);
  check_reachable(m);
  check_decoding(m);
  check_features(m, all_vary);
  check_examples(m);
}

TEST_CASE("conformance: simple navigation", "[scenario]") {
  conformance(testing::small_navigation());
}

TEST_CASE("conformance: map navigation", "[scenario]") { conformance(testing::small_map()); }

TEST_CASE("conformance: bombardment", "[scenario]") { conformance(testing::small_corridor()); }

TEST_CASE("conformance: bombardment with bombs dropped ahead, 4 steps apart", "[scenario]") {
  Environment env = testing::small_corridor();
  env.bombs.drop = BombSchedule::Drop::kAhead;
  env.bombs.period_steps = 4;
  env.bombs.fuse_steps = 7;  // one bomb live for a step of each period
  env.size_z = 3;            // shorter, to stay quick
  env.starts = {env.starts[1]};
  conformance(env);
}

TEST_CASE("conformance: falling floor", "[scenario]") { conformance(testing::small_floor()); }

TEST_CASE("conformance: map navigation with 8 heading slots and 0.3 m cells", "[scenario]") {
  Environment env = testing::small_map();
  env.grid.heading_slots = 8;
  env.grid.cell_m = 0.3;
  conformance(env, false);  // no jump lands clear of the crate on this coarser grid
}

}  // namespace
}  // namespace styleirl