#include <catch2/catch.hpp>

#include <algorithm>
#include <vector>

#include "core/mdp/random_mdp.h"
#include "core/solve/policy_evaluation.h"
#include "core/solve/rewards.h"
#include "core/solve/value_growth.h"
#include "tests/core/solve/solver_test_util.h"

using namespace styleirl;
using styleirl::testing::random_test_mdp;
using styleirl::testing::random_weights;

namespace {

// The layout evaluate_switched relies on: order is a permutation; each peeled state comes
// before its successor; the cycles follow, each contiguous in successor order from its
// lowest-numbered state, with the lengths recorded.
void check_order(const EvaluationWorkspace& ws) {
  const int64_t n = static_cast<int64_t>(ws.nodes.size());
  std::vector<int64_t> position(n, -1);
  for (int64_t i = 0; i < n; ++i) {
    REQUIRE(position[ws.order[i]] == -1);
    position[ws.order[i]] = i;
  }
  for (int64_t i = 0; i < ws.peeled; ++i) {
    REQUIRE(position[ws.nodes[ws.order[i]].succ] > i);
  }
  int64_t at = ws.peeled;
  for (const uint32_t len : ws.cycle_lengths) {
    const StateId head = ws.order[at];
    for (uint32_t j = 0; j < len; ++j) {
      const StateId c = ws.order[at + j];
      REQUIRE(c >= head);
      REQUIRE(ws.nodes[c].succ == ws.order[at + (j + 1) % len]);
    }
    at += len;
  }
  REQUIRE(at == n);
  REQUIRE(std::all_of(ws.marks.begin(), ws.marks.end(), [](uint8_t m) { return m == 0; }));
}

struct Fixture {
  Mdp mdp;
  std::vector<double> r;
  Policy policy;

  explicit Fixture(uint64_t seed) : mdp(make()) {
    r.resize(mdp.num_edges());
    compute_rewards(mdp, random_weights(seed, mdp.num_features()), r);
    SplitMix64 rng(seed);
    policy.resize(mdp.num_states());
    for (int64_t s = 0; s < mdp.num_states(); ++s) {
      policy[s] = static_cast<int32_t>(rng.below(mdp.num_actions(static_cast<StateId>(s))));
    }
  }
  static Mdp make() { return random_test_mdp(3000, 3, 3, 5); }
  // Switches s to another action, as an improvement sweep would: its node and its mark.
  void switch_state(StateId s, SplitMix64& rng, EvaluationWorkspace& ws) {
    const int a = mdp.num_actions(s);
    policy[s] = static_cast<int32_t>((policy[s] + 1 + rng.below(a - 1)) % a);
    const EdgeId e = mdp.first_edge(s) + static_cast<EdgeId>(policy[s]);
    ws.nodes[s].reward = r[e];
    ws.nodes[s].succ = mdp.next(e);
    ws.marks[s] = 1;
  }
};

}  // namespace

TEST_CASE("incremental evaluations give exactly a full evaluation's values and growth classes",
          "[solve]") {
  // Random switches of 1 to 300 states, some of them on cycles, so that cycles break, join and
  // form; after each, the incremental evaluation must agree bit for bit with a full one of the
  // same policy, growth classes included, and leave a valid order for the next one.
  Fixture f(7);
  const int64_t n = f.mdp.num_states();
  EvaluationWorkspace ws, ref;
  std::vector<double> values(n), ref_values(n);
  evaluate_policy(f.mdp, f.r, f.policy, values, ws);
  check_order(ws);
  const ValueGrowth growth(1e-12, 1e-14);
  std::vector<uint8_t> classes(n), ref_classes(n);
  SplitMix64 rng(99);
  int64_t grown_total = 0, cycles_touched = 0;
  for (int round = 0; round < 60; ++round) {
    // A full evaluation of the new policy from the same starting values, for reference.
    const int switches = round % 3 == 0 ? 1 : round % 3 == 1 ? 20 : 300;
    for (int i = 0; i < switches; ++i) {
      // Every fourth switch at a cycle state.
      const bool on_cycle = i % 4 == 0 && ws.peeled < n;
      const int64_t cycle_states = n - ws.peeled;
      const StateId s = on_cycle
                            ? ws.order[ws.peeled + static_cast<int64_t>(rng.below(cycle_states))]
                            : static_cast<StateId>(rng.below(n));
      cycles_touched += on_cycle;
      f.switch_state(s, rng, ws);
    }
    ref.prepare(n);
    for (int64_t s = 0; s < n; ++s) ref.nodes[s] = {ws.nodes[s].reward, ws.nodes[s].succ, 0};
    ref_values = values;
    const int64_t ref_grown =
        evaluate_gathered(f.mdp.gamma(), ref_values, ref, &growth, ref_classes.data());
    const int64_t grown = evaluate_switched(f.mdp.gamma(), values, ws, n, &growth, classes.data());
    REQUIRE(grown == ref_grown);
    REQUIRE(values == ref_values);
    REQUIRE(classes == ref_classes);
    check_order(ws);
    grown_total += grown;
  }
  CHECK(grown_total > 0);
  CHECK(cycles_touched > 0);
  // And the values are the policy's: a fresh evaluation from scratch.
  evaluate_policy(f.mdp, f.r, f.policy, ref_values, ref);
  CHECK(values == ref_values);
}

TEST_CASE("an incremental evaluation that would re-value too many states changes nothing",
          "[solve]") {
  Fixture f(8);
  const int64_t n = f.mdp.num_states();
  EvaluationWorkspace ws;
  std::vector<double> values(n);
  evaluate_policy(f.mdp, f.r, f.policy, values, ws);
  // Switch a cycle state: every state leading into that cycle must be re-valued.
  SplitMix64 rng(3);
  const StateId on_cycle = ws.order[ws.peeled];
  f.switch_state(on_cycle, rng, ws);
  const std::vector<double> before = values;
  CHECK(evaluate_switched(f.mdp.gamma(), values, ws, /*max_dirty=*/1) == -1);
  CHECK(values == before);
  // The caller then evaluates in full, which also clears the marks.
  evaluate_gathered(f.mdp.gamma(), values, ws);
  check_order(ws);
  std::vector<double> ref_values(n);
  EvaluationWorkspace ref;
  evaluate_policy(f.mdp, f.r, f.policy, ref_values, ref);
  CHECK(values == ref_values);
}

namespace {

// V^pi the plain way: follow each path until it meets a valued state or closes a cycle; a
// cycle is valued from its lowest-numbered state in closed form, every other state from its
// successor. The same arithmetic as the evaluation's, so the values must agree bit for bit.
std::vector<double> path_values(const Mdp& mdp, const std::vector<double>& r, const Policy& pi) {
  const int64_t n = mdp.num_states();
  const double gamma = mdp.gamma();
  auto edge = [&](int64_t s) {
    return mdp.first_edge(static_cast<StateId>(s)) + static_cast<EdgeId>(pi[s]);
  };
  auto succ = [&](int64_t s) { return static_cast<int64_t>(mdp.next(edge(s))); };
  std::vector<double> v(n);
  std::vector<uint8_t> state(n, 0);  // 0 unseen, 1 on the current path, 2 valued
  std::vector<int64_t> path;
  for (int64_t s0 = 0; s0 < n; ++s0) {
    int64_t x = s0;
    while (state[x] == 0) {
      state[x] = 1;
      path.push_back(x);
      x = succ(x);
    }
    if (state[x] == 1) {  // the path closed a cycle through x
      const auto at = std::find(path.begin(), path.end(), x) - path.begin();
      const int64_t head = *std::min_element(path.begin() + at, path.end());
      std::vector<int64_t> cycle{head};
      for (int64_t c = succ(head); c != head; c = succ(c)) cycle.push_back(c);
      double sum = 0.0, discount = 1.0;
      for (const int64_t c : cycle) {
        sum += discount * r[edge(c)];
        discount *= gamma;
      }
      v[head] = sum / (1.0 - discount);
      for (size_t j = cycle.size() - 1; j >= 1; --j) {
        v[cycle[j]] = r[edge(cycle[j])] + gamma * v[succ(cycle[j])];
      }
      for (const int64_t c : cycle) state[c] = 2;
      path.resize(static_cast<size_t>(at));
    }
    for (size_t j = path.size(); j-- > 0;) {
      v[path[j]] = r[edge(path[j])] + gamma * v[succ(path[j])];
      state[path[j]] = 2;
    }
    path.clear();
  }
  return v;
}

}  // namespace

TEST_CASE("team evaluations of large MDPs agree bit for bit with path following, on any team",
          "[solve]") {
  // 100,000 states: above the size from which evaluations run on a team, which peels and
  // back-fills the large rounds of the peeling together. Teams of 1 to 4 threads (3 splits
  // the states unevenly), a random policy and the myopic one; then an incremental evaluation
  // on the order a team left, and growth classes as a single thread computes them.
  const Mdp mdp = random_test_mdp(100000, 4, 3, 21);
  const int64_t n = mdp.num_states();
  std::vector<double> r(mdp.num_edges());
  compute_rewards(mdp, random_weights(21, 3), r);
  SplitMix64 rng(4);
  Policy random_policy(n), myopic(n);
  for (int64_t s = 0; s < n; ++s) {
    random_policy[s] = static_cast<int32_t>(rng.below(4));
    const EdgeId first = mdp.first_edge(static_cast<StateId>(s));
    for (int a = 1; a < 4; ++a) myopic[s] = r[first + a] > r[first + myopic[s]] ? a : myopic[s];
  }
  for (const Policy* pi : {&random_policy, &myopic}) {
    const std::vector<double> expected = path_values(mdp, r, *pi);
    for (int threads = 1; threads <= 4; ++threads) {
      EvaluationWorkspace ws;
      ws.threads = threads;
      std::vector<double> values(n);
      evaluate_policy(mdp, r, *pi, values, ws);
      REQUIRE(values == expected);
      check_order(ws);
      if (threads > 1) CHECK(!ws.rounds.empty());  // the team peeled some rounds
    }
  }
  // Switches after a team evaluation, then an incremental one.
  EvaluationWorkspace ws;
  ws.threads = 2;
  std::vector<double> values(n);
  Policy pi = myopic;
  evaluate_policy(mdp, r, pi, values, ws);
  for (int i = 0; i < 50; ++i) {
    const auto s = static_cast<StateId>(rng.below(n));
    pi[s] = static_cast<int32_t>((pi[s] + 1) % 4);
    const EdgeId e = mdp.first_edge(s) + static_cast<EdgeId>(pi[s]);
    ws.nodes[s] = {r[e], mdp.next(e), 0};
    ws.marks[s] = 1;
  }
  REQUIRE(evaluate_switched(mdp.gamma(), values, ws, n) >= 0);
  CHECK(values == path_values(mdp, r, pi));
  check_order(ws);
  // Growth classes from the same baseline, by one thread and by three.
  const ValueGrowth growth(1e-12, 1e-14);
  std::vector<double> baseline = path_values(mdp, r, random_policy), single_values = baseline;
  std::vector<uint8_t> single_classes(n), team_classes(n);
  EvaluationWorkspace single, team;
  single.threads = 1;
  team.threads = 3;
  single.prepare(n);
  team.prepare(n);
  for (int64_t s = 0; s < n; ++s)
    single.nodes[s] = team.nodes[s] = {ws.nodes[s].reward, ws.nodes[s].succ, 0};
  const int64_t single_grown =
      evaluate_gathered(mdp.gamma(), single_values, single, &growth, single_classes.data());
  const int64_t team_grown =
      evaluate_gathered(mdp.gamma(), baseline, team, &growth, team_classes.data());
  CHECK(team_grown == single_grown);
  CHECK(single_grown > 0);
  CHECK(baseline == single_values);
  CHECK(team_classes == single_classes);
}

TEST_CASE("team evaluations count a hub's predecessors past 16 bits", "[solve]") {
  // A team counts in-degrees in 16 bits per member and recounts exactly when a count wraps.
  // Here every other state leads to state 0 (a self-loop), so state 0 has 65,536 predecessors
  // among each half of the states (a count that wraps to exactly 0 with two members, and more
  // than 16 bits with any team); the other states follow random successors.
  constexpr int64_t n = 262144;
  MdpBuilder builder(2);
  builder.set_gamma(0.9);
  builder.add_start_state(0);
  SplitMix64 rng(8);
  for (int64_t s = 0; s < n; ++s) {
    builder.add_state();
    const int64_t next = s % 2 == 1 || s == 0 ? 0 : static_cast<int64_t>(rng.below(n));
    const float phi[2] = {static_cast<float>(rng.uniform()), static_cast<float>(rng.uniform())};
    builder.add_action(next, phi);
  }
  Result<Mdp> built = builder.build();
  REQUIRE(built);
  const Mdp& mdp = built.value();
  std::vector<double> r(n);
  compute_rewards(mdp, std::vector<double>{0.6, -0.8}, r);
  const Policy policy(n, 0);
  const std::vector<double> expected = path_values(mdp, r, policy);
  for (int threads = 1; threads <= 4; ++threads) {
    EvaluationWorkspace ws;
    ws.threads = threads;
    std::vector<double> values(n);
    evaluate_policy(mdp, r, policy, values, ws);
    CHECK(values == expected);
    check_order(ws);
  }
}

TEST_CASE("re-evaluating the same policy under new rewards reuses the order, exactly", "[solve]") {
  // A warm re-solve evaluates its start policy under new rewards: the graph is the one the
  // last evaluation ordered, so only the values are recomputed. They must equal path
  // following's; a different policy must not reuse the order.
  const Mdp mdp = random_test_mdp(100000, 4, 3, 9);
  const int64_t n = mdp.num_states();
  std::vector<double> r(mdp.num_edges());
  compute_rewards(mdp, random_weights(9, 3), r);
  SplitMix64 rng(6);
  Policy pi(n);
  for (int64_t s = 0; s < n; ++s) pi[s] = static_cast<int32_t>(rng.below(4));
  EvaluationWorkspace ws;
  std::vector<double> values(n);
  evaluate_policy(mdp, r, pi, values, ws);
  REQUIRE(values == path_values(mdp, r, pi));
  // A full evaluation rewrites the peeling rounds; reusing the order leaves them be.
  ws.rounds = {-1};
  compute_rewards(mdp, random_weights(10, 3), r);
  evaluate_policy(mdp, r, pi, values, ws);
  CHECK(values == path_values(mdp, r, pi));
  CHECK(ws.rounds == std::vector<int64_t>{-1});
  check_order(ws);
  // One state switched: a full evaluation.
  pi[12345] = (pi[12345] + 1) % 4;
  evaluate_policy(mdp, r, pi, values, ws);
  CHECK(values == path_values(mdp, r, pi));
  CHECK(ws.rounds != std::vector<int64_t>{-1});
  check_order(ws);
}
