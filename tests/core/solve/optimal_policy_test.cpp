#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "core/mdp/random_mdp.h"
#include "core/solve/optimal_policy.h"
#include "core/solve/rewards.h"
#include "core/solve/value_growth.h"
#include "tests/core/solve/solver_test_util.h"

using namespace styleirl;
using styleirl::testing::bellman_violations;
using styleirl::testing::dense_policy_values;
using styleirl::testing::for_each_policy;
using styleirl::testing::random_test_mdp;
using styleirl::testing::random_weights;

TEST_CASE("the solver's values dominate every deterministic policy's, in every state", "[solve]") {
  // Small random MDPs, all policies enumerated: the optimal policy is optimal from every state
  // at once, so its V must equal the per-state maximum over all policies.
  for (uint64_t seed = 1; seed <= 40; ++seed) {
    RandomMdpSpec spec;
    spec.states = 2 + static_cast<int64_t>(seed % 5);  // 2..6
    spec.actions = 1 + static_cast<int>(seed % 3);     // 1..3
    spec.features = 1 + static_cast<int>(seed % 4);
    spec.gamma = seed % 2 ? 0.9 : 0.5;
    spec.seed = seed;
    Result<Mdp> mdp = make_random_mdp(spec);
    REQUIRE(mdp.ok());
    const std::vector<double> w = random_weights(seed, spec.features);

    Eigen::VectorXd best = Eigen::VectorXd::Constant(spec.states, -1e300);
    for_each_policy(
        *mdp, [&](const Policy& p) { best = best.cwiseMax(dense_policy_values(*mdp, p, w)); });
    Result<Solution> sol = solve(*mdp, w);
    REQUIRE(sol.ok());
    const Eigen::VectorXd own = dense_policy_values(*mdp, sol->policy, w);
    for (int s = 0; s < spec.states; ++s) {
      INFO("seed " << seed << " state " << s);
      CHECK(sol->values[s] == Approx(best(s)).margin(1e-9));
      CHECK(own(s) == Approx(best(s)).margin(1e-9));
    }
  }
}

TEST_CASE("policy iteration converges on a large MDP solved in parallel", "[solve]") {
  // 60,000 states: above the serial threshold, so sweeps and rewards run on worker threads.
  const Mdp mdp = random_test_mdp(60000, 6, 3, 7);
  const std::vector<double> w = random_weights(3, 3);
  Result<Solution> sol = solve(mdp, w);
  REQUIRE(sol.ok());
  // Bellman optimality: no action beats the chosen one, and V is the chosen action's Q.
  std::vector<double> r(mdp.num_edges());
  const double tol = 1e-9 * compute_rewards(mdp, w, r) / (1 - mdp.gamma()) + 1e-12;
  CHECK(bellman_violations(mdp, w, *sol, tol) == 0);
  CHECK(sol->iterations >= 1);
}

TEST_CASE("ties are broken by the feature priority order, then the lower action index", "[solve]") {
  // One state, three self-loops with equal reward under w = (1, 1).
  auto build = [](std::vector<std::vector<float>> phis) {
    MdpBuilder b({"a", "b"});
    b.add_state();
    for (const auto& p : phis) b.add_action(0, p);
    b.add_start_state(0);
    return b.build();
  };
  const std::vector<double> w{1.0, 1.0};
  Result<Mdp> mdp = build({{0.f, 1.f}, {1.f, 0.f}, {0.5f, 0.5f}});
  REQUIRE(mdp.ok());

  SECTION("default order: the largest feature 0 wins") {
    Result<Solution> sol = solve(*mdp, w);
    REQUIRE(sol.ok());
    CHECK(sol->policy[0] == 1);
  }
  SECTION("priority [1, 0]: the largest feature 1 wins") {
    SolveParams params;
    params.feature_priority = {1};
    Result<Solution> sol = solve(*mdp, w, params);
    REQUIRE(sol.ok());
    CHECK(sol->policy[0] == 0);
  }
  SECTION("identical features: the lower index wins") {
    Result<Mdp> same = build({{0.3f, 0.7f}, {0.f, 0.f}, {0.3f, 0.7f}});
    REQUIRE(same.ok());
    Result<Solution> sol = solve(*same, w);
    REQUIRE(sol.ok());
    CHECK(sol->policy[0] == 0);
  }
  SECTION("a strictly better action is not a tie") {
    Result<Mdp> better = build({{1.f, 0.f}, {0.f, 1.0001f}});
    REQUIRE(better.ok());
    Result<Solution> sol = solve(*better, w);
    REQUIRE(sol.ok());
    CHECK(sol->policy[0] == 1);
  }
}

TEST_CASE("a warm re-solve gives the same policy and values as a cold solve", "[solve]") {
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    const Mdp mdp = random_test_mdp(seed % 2 ? 500 : 40000, 8, 4, seed);
    std::vector<double> w = random_weights(seed, 4);
    SolveWorkspace ws;
    Solution warm;
    REQUIRE(solve_into(mdp, w, {}, ws, warm, false).ok());
    for (int change = 0; change < 3; ++change) {
      for (double& x : w) x += 0.01 * (change + 1);
      REQUIRE(solve_into(mdp, w, {}, ws, warm, true).ok());
      Result<Solution> cold = solve(mdp, w);
      REQUIRE(cold.ok());
      INFO("seed " << seed << " change " << change);
      CHECK(warm.policy == cold->policy);
      for (int64_t s = 0; s < mdp.num_states(); s += 97) {
        CHECK(warm.values[s] == Approx(cold->values[s]).margin(1e-9));
      }
    }
  }
}

TEST_CASE("invalid weights and parameters are errors, not crashes", "[solve]") {
  RandomMdpSpec spec;
  spec.features = 2;
  Result<Mdp> mdp = make_random_mdp(spec);
  REQUIRE(mdp.ok());
  CHECK_THAT(solve(*mdp, std::vector<double>{1.0}).error(), Catch::Contains("expected 2 weights"));
  CHECK_THAT(solve(*mdp, std::vector<double>{1.0, std::nan("")}).error(),
             Catch::Contains("weight 1 is not a finite number"));
  CHECK_THAT(solve(*mdp, std::vector<double>{1.0, std::numeric_limits<double>::infinity()}).error(),
             Catch::Contains("weight 1"));
  SolveParams bad;
  bad.feature_priority = {0, 0};
  CHECK_THAT(solve(*mdp, std::vector<double>{1, 1}, bad).error(), Catch::Contains("twice"));
  bad.feature_priority = {5};
  CHECK_THAT(solve(*mdp, std::vector<double>{1, 1}, bad).error(), Catch::Contains("feature 5"));
  bad.feature_priority = {};
  bad.tie_tolerance = -1;
  CHECK_THAT(solve(*mdp, std::vector<double>{1, 1}, bad).error(), Catch::Contains("tie_tolerance"));
}

TEST_CASE("zero weights make every action tie, and the rule still picks one", "[solve]") {
  // With w = 0 every policy is optimal: the rule takes the largest mu of feature 0 from every
  // state, which is the optimum for w = (1, 0), then the largest feature 1 among those.
  RandomMdpSpec spec;
  spec.states = 50;
  spec.actions = 3;
  spec.features = 2;
  Result<Mdp> mdp = make_random_mdp(spec);
  REQUIRE(mdp.ok());
  Result<Solution> sol = solve(*mdp, std::vector<double>{0.0, 0.0});
  REQUIRE(sol.ok());
  Result<Solution> first = solve(*mdp, std::vector<double>{1.0, 0.0});
  REQUIRE(first.ok());
  const Eigen::VectorXd mu0 = dense_policy_values(*mdp, sol->policy, {1.0, 0.0});
  for (StateId s = 0; s < 50; ++s) {
    CHECK(sol->values[s] == 0.0);
    CHECK(mu0(s) == Approx(first->values[s]).margin(1e-9));
  }
  CHECK(sol->tie_solves >= 1);
}

TEST_CASE("warm starts from any policy, or after a large change of w, still end optimal",
          "[solve]") {
  const Mdp mdp = random_test_mdp(3000, 6, 5, 21);
  SolveWorkspace ws;
  SECTION("an arbitrary policy and no previous values") {
    Solution from_policy;
    from_policy.policy.assign(mdp.num_states(), 0);
    for (int64_t s = 0; s < mdp.num_states(); ++s)
      from_policy.policy[s] = static_cast<int32_t>(s % 6);
    const std::vector<double> w = random_weights(4, 5);
    REQUIRE(solve_into(mdp, w, {}, ws, from_policy, /*warm=*/true).ok());
    CHECK(from_policy.policy == solve(mdp, w)->policy);
  }
  SECTION("the previous solution, for very different weights") {
    Solution sol;
    REQUIRE(solve_into(mdp, random_weights(5, 5), {}, ws, sol, false).ok());
    CHECK(sol.weights == random_weights(5, 5));
    const std::vector<double> w = random_weights(6, 5);  // unrelated direction
    REQUIRE(solve_into(mdp, w, {}, ws, sol, true).ok());
    Result<Solution> cold = solve(mdp, w);
    CHECK(sol.policy == cold->policy);
    for (int64_t s = 0; s < mdp.num_states(); s += 31) {
      CHECK(sol.values[s] == Approx(cold->values[s]).margin(1e-9));
    }
  }
}

TEST_CASE("warm re-solves, with skipping sweeps, break ties exactly as cold solves do", "[solve]") {
  // Features in {0, 0.5} on 40,000 states with 2 successors per state: many exact ties, and
  // large enough that the solver's sweeps skip states by their bounds.
  const int64_t n = 40000;
  SplitMix64 rng(5);
  MdpBuilder b(3);
  for (int64_t s = 0; s < n; ++s) {
    b.add_state();
    for (int a = 0; a < 5; ++a) {
      std::span<float> phi = b.add_action((s + 1 + static_cast<int64_t>(rng.below(2)) * 7) % n);
      for (float& x : phi) x = rng.below(2) ? 0.5f : 0.0f;
    }
  }
  b.add_start_state(0);
  Result<Mdp> mdp = b.build();
  REQUIRE(mdp.ok());
  SolveParams params;
  params.feature_priority = {2, 1};
  SolveWorkspace ws;
  Solution warm;
  REQUIRE(solve_into(*mdp, std::vector<double>{1.0, 0.4, 0.0}, params, ws, warm, false).ok());
  for (const std::vector<double>& w :
       {std::vector<double>{1.0, 0.5, 0.0}, std::vector<double>{0.9, 0.5, 0.01},
        std::vector<double>{-0.2, 1.0, 0.0}}) {
    REQUIRE(solve_into(*mdp, w, params, ws, warm, true).ok());
    Result<Solution> cold = solve(*mdp, w, params);
    REQUIRE(cold.ok());
    int64_t differ = 0;
    for (int64_t s = 0; s < n; ++s) differ += warm.policy[s] != cold->policy[s];
    CHECK(differ == 0);
  }
}

TEST_CASE("sweeps skip the states their bounds settle, and the solution stays optimal", "[solve]") {
  // Large enough that sweeps check the growth bounds (value_growth.h) and skip states: a cold
  // solve reads fewer states than sweeps * N, and a warm re-solve after a 1 % change of w
  // fewer than 2 * N (its first sweep reads all). Skipping must not cost optimality.
  const Mdp mdp = random_test_mdp(60000, 8, 4, 11);
  std::vector<double> w = random_weights(11, 4);
  SolveWorkspace ws;
  Solution sol;
  REQUIRE(solve_into(mdp, w, {}, ws, sol, false).ok());
  const auto n = static_cast<int64_t>(mdp.num_states());
  std::vector<double> r(mdp.num_edges());
  const double tol = 1e-9 * compute_rewards(mdp, w, r) / (1 - mdp.gamma()) + 1e-12;
  CHECK(bellman_violations(mdp, w, sol, tol) == 0);
  CHECK(sol.states_processed < sol.iterations * n);
  // Its early sweeps, where most states switch, find best edges only (no margins).
  CHECK(sol.sweeps_without_margins > 0);
  CHECK(sol.sweeps_without_margins < sol.iterations);
  for (double& x : w) x *= 1.01;
  w[0] += 0.01;
  REQUIRE(solve_into(mdp, w, {}, ws, sol, true).ok());
  CHECK(sol.states_processed < 2 * n);
  // Its late sweeps switch few states, the evaluations after them are incremental, and the
  // sweeps after those first read which successors grew, one bit each.
  CHECK(sol.incremental_evaluations > 0);
  CHECK(sol.bitmap_sweeps > 0);
  CHECK(bellman_violations(mdp, w, sol, tol * 1.1) == 0);
  Result<Solution> cold = solve(mdp, w);
  REQUIRE(cold.ok());
  CHECK(cold->policy == sol.policy);
}

namespace {
// States whose actions differ by rewards of 1e-7 steps: feature 0 is 1 on every action, feature
// 1 a random multiple of 1e-7 up to 2e-6; successors are random, gamma 0.9. Q-values differ by
// about the tie tolerance (1e-8 here), and far less than floats resolve at values near 10
// (1e-6 apart).
Mdp near_tie_mdp(int64_t n, int actions, uint64_t seed) {
  SplitMix64 rng(seed);
  MdpBuilder b(2);
  for (int64_t s = 0; s < n; ++s) {
    b.add_state();
    for (int a = 0; a < actions; ++a) {
      std::span<float> phi = b.add_action(static_cast<StateId>(rng.below(n)));
      phi[0] = 1.0f;
      phi[1] = 1e-7f * static_cast<float>(rng.below(21));
    }
  }
  b.add_start_state(0);
  Result<Mdp> mdp = b.build();
  if (!mdp.ok()) std::abort();  // valid by construction
  return std::move(*mdp);
}
}  // namespace

TEST_CASE("near-ties at the tie tolerance, and below float precision, end in the rule's policy",
          "[solve]") {
  // Q-values here differ by about the tie tolerance: iteration must still end at the optimum
  // (switches for any gain above rounding), and the tie rule decide the states within tol.
  // Sweeps read the values as floats first (optimal_policy.cpp); where that cannot decide,
  // they read the doubles, as they must nearly everywhere here.
  const std::vector<double> w{1.0, 1.0};
  SECTION("every policy enumerated on small MDPs") {
    for (uint64_t seed = 1; seed <= 12; ++seed) {
      const Mdp mdp = near_tie_mdp(6, 3, seed);
      Eigen::VectorXd best = Eigen::VectorXd::Constant(6, -1e300);
      for_each_policy(
          mdp, [&](const Policy& p) { best = best.cwiseMax(dense_policy_values(mdp, p, w)); });
      Result<Solution> sol = solve(mdp, w);
      REQUIRE(sol.ok());
      std::vector<double> r(mdp.num_edges());
      const double tol = 1e-9 * compute_rewards(mdp, w, r) / (1 - mdp.gamma());
      CHECK(bellman_violations(mdp, w, *sol, tol) == 0);
      // Within the tie rule's reach of the optimum (a float's error would be 1e-6).
      const Eigen::VectorXd own = dense_policy_values(mdp, sol->policy, w);
      for (int s = 0; s < 6; ++s) {
        INFO("seed " << seed << " state " << s);
        CHECK(own(s) >= best(s) - tol / (1 - mdp.gamma()));
      }
    }
  }
  SECTION("Bellman optimality on a large MDP, cold and warm") {
    const Mdp mdp = near_tie_mdp(70000, 6, 3);
    SolveWorkspace ws;
    Solution sol;
    REQUIRE(solve_into(mdp, w, {}, ws, sol, false).ok());
    std::vector<double> r(mdp.num_edges());
    const double tol = 1e-9 * compute_rewards(mdp, w, r) / (1 - mdp.gamma());
    CHECK(bellman_violations(mdp, w, sol, tol) == 0);
    CHECK(sol.states_rechecked > mdp.num_states() / 2);  // the exact reads really happen
    CHECK(sol.tied_states > 0);                          // the tie rule really decides states here
    CHECK(sol.tie_solves > 0);
    const std::vector<double> w2{1.0, 1.02};
    REQUIRE(solve_into(mdp, w2, {}, ws, sol, true).ok());
    CHECK(bellman_violations(mdp, w2, sol, tol) == 0);
    CHECK(sol.policy == solve(mdp, w2)->policy);
  }
}

TEST_CASE("values too large for floats are solved on doubles, with the same answer", "[solve]") {
  // Scaling w by 2^103 scales every reward, value and tolerance exactly (a power of two), so
  // the answer must be the same policy with values scaled to the bit; at that scale the
  // sweeps cannot use their float copy of the values and read doubles only.
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    const Mdp mdp = random_test_mdp(seed % 2 ? 3000 : 70000, 6, 3, seed);
    const std::vector<double> w = random_weights(seed, 3);
    std::vector<double> scaled = w;
    for (double& x : scaled) x *= 0x1p103;
    Result<Solution> small = solve(mdp, w), large = solve(mdp, scaled);
    REQUIRE(small.ok());
    REQUIRE(large.ok());
    INFO("seed " << seed);
    CHECK(large->policy == small->policy);
    int64_t differ = 0;
    for (int64_t s = 0; s < mdp.num_states(); ++s) {
      differ += large->values[s] != small->values[s] * 0x1p103;
    }
    CHECK(differ == 0);
    CHECK(large->states_rechecked == 0);
    CHECK(small->states_rechecked < mdp.num_states());
  }
}

TEST_CASE("growth classes bound every growth, at most 25 % above it", "[solve]") {
  const ValueGrowth growth(1e-12, 1e-14);
  CHECK(growth.classify(3.0, 3.0) == ValueGrowth::kNone);
  CHECK(growth.classify(3.0, 3.0 - 1e-15) == ValueGrowth::kNone);  // rounding
  CHECK(growth.classify(3.0, 2.9) == ValueGrowth::kUnbounded);     // a real decrease
  CHECK(growth.classify(0.0, std::numeric_limits<double>::quiet_NaN()) == ValueGrowth::kUnbounded);
  CHECK(growth.classify(0.0, 1e30) == ValueGrowth::kUnbounded);  // beyond the top class
  CHECK(growth.bound(ValueGrowth::kNone) == 0.0);
  SplitMix64 rng(3);
  uint8_t previous = 0;
  for (int i = 0; i < 20000; ++i) {
    const double before = 100.0 * rng.uniform() - 50.0;
    const double g = std::pow(10.0, -13.0 + 14.0 * rng.uniform());  // 1e-13 .. 10
    const double after = before + g;
    const double real = after - before;  // the growth as the double arithmetic has it
    const uint8_t c = growth.classify(before, after);
    REQUIRE(c != ValueGrowth::kNone);
    REQUIRE(c != ValueGrowth::kUnbounded);
    CHECK(growth.bound(c) >= real);
    if (real > 1e-11) CHECK(growth.bound(c) <= real * 1.25);  // four classes an octave
    previous = c;
  }
  CHECK(previous > 0);
  // Classes are ordered like growths.
  CHECK(growth.classify(0.0, 1e-6) < growth.classify(0.0, 2e-6));
  CHECK(growth.classify(0.0, 1e-3) < growth.classify(0.0, 1.0));
}
