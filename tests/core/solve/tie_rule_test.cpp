// The solver's tie rule (optimal_policy.h, lexicographic_ties.h): among the policies optimal for
// w, the lexicographically largest feature expectations in priority order, from every state.
#include <catch2/catch.hpp>

#include <algorithm>
#include <numeric>

#include "core/mdp/random_mdp.h"
#include "core/solve/feature_expectations.h"
#include "core/solve/optimal_policy.h"
#include "tests/core/solve/solver_test_util.h"

using namespace styleirl;
using styleirl::testing::dense_policy_values;
using styleirl::testing::for_each_policy;

namespace {

// The example (gamma 0.5): state 0 -> 1 by (1, 0) or (0, 1); state 1 -> 2 by (0.5, 0)
// or -> 3 by (0, 0.5); state 2 loops with (0, 2), state 3 with (2, 0). For w = (1, 1) all four
// policies tie; the vertices are mu = (2, 0.25) and (0.25, 2), the middle (1.25, 1) is not one.
Mdp two_step_tie() {
  MdpBuilder b({"f0", "f1"});
  b.set_gamma(0.5);
  b.add_state();
  b.add_action(1, std::vector<float>{1, 0});
  b.add_action(1, std::vector<float>{0, 1});
  b.add_state();
  b.add_action(2, std::vector<float>{0.5f, 0});
  b.add_action(3, std::vector<float>{0, 0.5f});
  b.add_state();
  b.add_action(2, std::vector<float>{0, 2});
  b.add_state();
  b.add_action(3, std::vector<float>{2, 0});
  b.add_start_state(0);
  Result<Mdp> mdp = b.build();
  if (!mdp.ok()) std::abort();  // valid by construction
  return std::move(*mdp);
}

// Small MDPs full of exact ties: features in {0, 1}, a few successors, weights with zeros.
Mdp tied_mdp(uint64_t seed, int64_t n, int actions, int k) {
  SplitMix64 rng(seed);
  MdpBuilder b(k);
  b.set_gamma(seed % 2 ? 0.9 : 0.6);
  for (int64_t s = 0; s < n; ++s) {
    b.add_state();
    for (int a = 0; a < actions; ++a) {
      std::span<float> phi = b.add_action(static_cast<int64_t>(rng.below(n)));
      for (float& x : phi) x = static_cast<float>(rng.below(2));
    }
  }
  b.add_start_state(0);
  Result<Mdp> mdp = b.build();
  if (!mdp.ok()) std::abort();
  return std::move(*mdp);
}

std::vector<double> unit(int k, int f) {
  std::vector<double> e(k, 0.0);
  e[f] = 1.0;
  return e;
}

// mu(pi, s) for every state: row s.
Eigen::MatrixXd dense_mu(const Mdp& mdp, const Policy& p) {
  Eigen::MatrixXd mu(mdp.num_states(), mdp.num_features());
  for (int f = 0; f < mdp.num_features(); ++f) {
    mu.col(f) = dense_policy_values(mdp, p, unit(mdp.num_features(), f));
  }
  return mu;
}

// a > b lexicographically in `order`, with a margin for rounding.
bool lex_greater(const Eigen::RowVectorXd& a, const Eigen::RowVectorXd& b,
                 const std::vector<int>& order) {
  for (int f : order) {
    if (a(f) > b(f) + 1e-9) return true;
    if (a(f) < b(f) - 1e-9) return false;
  }
  return false;
}

}  // namespace

TEST_CASE("ties give a vertex: the issue's example, per start state and priority", "[solve]") {
  const Mdp mdp = two_step_tie();
  const std::vector<double> w{1.0, 1.0};
  SECTION("priority f0 first: mu = (2, 0.25) from state 0, (2, 0.5) from state 1") {
    Result<Solution> sol = solve(mdp, w);
    REQUIRE(sol.ok());
    const std::vector<double> mu = policy_feature_expectations(mdp, sol->policy, 0);
    CHECK(mu[0] == Approx(2.0));
    CHECK(mu[1] == Approx(0.25));
    const std::vector<double> mu1 = policy_feature_expectations(mdp, sol->policy, 1);
    CHECK(mu1[0] == Approx(2.0));
    CHECK(mu1[1] == Approx(0.5));
    CHECK(sol->values[0] == Approx(2.25));
  }
  SECTION("priority f1 first: mu = (0.25, 2)") {
    SolveParams params;
    params.feature_priority = {1};
    Result<Solution> sol = solve(mdp, w, params);
    REQUIRE(sol.ok());
    const std::vector<double> mu = policy_feature_expectations(mdp, sol->policy, 0);
    CHECK(mu[0] == Approx(0.25));
    CHECK(mu[1] == Approx(2.0));
    CHECK(sol->tie_solves >= 1);
  }
  SECTION("no tie, no restricted solve") {
    Result<Solution> sol = solve(mdp, std::vector<double>{1.0, 0.5});
    REQUIRE(sol.ok());
    CHECK(sol->tie_solves == 0);
    CHECK(sol->tied_states == 0);
    CHECK(policy_feature_expectations(mdp, sol->policy, 0)[0] == Approx(2.0));
  }
}

TEST_CASE("the tie rule matches enumeration of every deterministic policy, from every state",
          "[solve]") {
  // For each start state s: among the policies optimal for w from s, the lexicographically
  // largest mu(s) in priority order. The solver's one policy must attain it at every s at once.
  int64_t tied_cases = 0;
  for (uint64_t seed = 1; seed <= 30; ++seed) {
    const int64_t n = 3 + static_cast<int64_t>(seed % 4);  // 3..6
    const int actions = 2 + static_cast<int>(seed % 2);
    const int k = 2 + static_cast<int>(seed % 3);
    const Mdp mdp = tied_mdp(seed, n, actions, k);
    std::vector<double> w(k, 0.0);
    w[0] = 1.0;
    if (k > 2) w[1] = seed % 3 == 0 ? 0.0 : 1.0;  // zero weights: ties among the rest
    std::vector<int> order(k);
    std::iota(order.begin(), order.end(), 0);
    std::rotate(order.begin(), order.begin() + static_cast<int>(seed % k), order.end());
    SolveParams params;
    params.feature_priority = order;

    Eigen::VectorXd best = Eigen::VectorXd::Constant(n, -1e300);
    for_each_policy(mdp,
                    [&](const Policy& p) { best = best.cwiseMax(dense_policy_values(mdp, p, w)); });
    Eigen::MatrixXd lex_best(n, k);
    std::vector<bool> found(n, false);
    for_each_policy(mdp, [&](const Policy& p) {
      const Eigen::VectorXd v = dense_policy_values(mdp, p, w);
      const Eigen::MatrixXd mu = dense_mu(mdp, p);
      for (int s = 0; s < n; ++s) {
        if (v(s) < best(s) - 1e-9) continue;
        if (!found[s] || lex_greater(mu.row(s), lex_best.row(s), order))
          lex_best.row(s) = mu.row(s);
        found[s] = true;
      }
    });
    Result<Solution> sol = solve(mdp, w, params);
    REQUIRE(sol.ok());
    tied_cases += sol->tie_solves > 0;
    const Eigen::MatrixXd own = dense_mu(mdp, sol->policy);
    const Eigen::VectorXd own_v = dense_policy_values(mdp, sol->policy, w);
    for (int s = 0; s < n; ++s) {
      INFO("seed " << seed << " state " << s);
      CHECK(own_v(s) == Approx(best(s)).margin(1e-9));
      for (int f = 0; f < k; ++f) CHECK(own(s, f) == Approx(lex_best(s, f)).margin(1e-9));
    }
  }
  CHECK(tied_cases > 10);  // the instances really exercise the restricted solves
}

TEST_CASE("warm and cold solves agree under the tie rule", "[solve]") {
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    const Mdp mdp = tied_mdp(seed, seed % 2 ? 300 : 70000, 4, 3);
    SolveParams params;
    params.feature_priority = {2, 1};
    SolveWorkspace ws;
    Solution warm;
    REQUIRE(solve_into(mdp, std::vector<double>{1.0, 0.4, 0.0}, params, ws, warm, false).ok());
    for (const std::vector<double>& w :
         {std::vector<double>{1.0, 1.0, 0.0}, std::vector<double>{0.0, 1.0, 0.0},
          std::vector<double>{1.0, 0.0, 1.0}}) {
      REQUIRE(solve_into(mdp, w, params, ws, warm, true).ok());
      Result<Solution> cold = solve(mdp, w, params);
      REQUIRE(cold.ok());
      INFO("seed " << seed);
      CHECK(cold->tie_solves > 0);
      CHECK(warm.policy == cold->policy);
    }
  }
}
