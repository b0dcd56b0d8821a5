#pragma once
// Shared helpers of the solver tests: reference computations written the slow, obvious way.

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "core/mdp/mdp.h"
#include "core/mdp/random_mdp.h"
#include "core/solve/policy.h"

namespace styleirl::testing {

// V^pi by solving (I - gamma P_pi) V = r_pi densely (small MDPs only).
inline Eigen::VectorXd dense_policy_values(const Mdp& mdp, const Policy& policy,
                                           const std::vector<double>& w) {
  const int n = static_cast<int>(mdp.num_states());
  Eigen::MatrixXd a = Eigen::MatrixXd::Identity(n, n);
  Eigen::VectorXd r(n);
  for (int s = 0; s < n; ++s) {
    const EdgeId e = mdp.first_edge(static_cast<StateId>(s)) + static_cast<EdgeId>(policy[s]);
    a(s, mdp.next(e)) -= mdp.gamma();
    double sum = 0.0;
    for (int k = 0; k < mdp.num_features(); ++k) sum += w[k] * mdp.phi(e)[k];
    r(s) = sum;
  }
  return a.partialPivLu().solve(r);
}

// Calls visit(policy) for every deterministic policy of mdp.
template <typename Visit>
void for_each_policy(const Mdp& mdp, Visit visit) {
  const int64_t n = mdp.num_states();
  Policy policy(n, 0);
  while (true) {
    visit(policy);
    int64_t s = 0;
    while (s < n && ++policy[s] == mdp.num_actions(static_cast<StateId>(s))) policy[s++] = 0;
    if (s == n) return;
  }
}

// Bellman optimality of a solution, checked the obvious way: the number of states whose value
// is not their chosen action's Q, plus the number of actions that beat the chosen one or the
// state's value, by more than tol.
template <typename SolutionT>
int64_t bellman_violations(const Mdp& mdp, const std::vector<double>& w, const SolutionT& sol,
                           double tol) {
  int64_t violations = 0;
  for (int64_t s = 0; s < mdp.num_states(); ++s) {
    auto q = [&](int a) {
      const EdgeId e = mdp.first_edge(static_cast<StateId>(s)) + static_cast<EdgeId>(a);
      double r = 0.0;
      for (int k = 0; k < mdp.num_features(); ++k) r += w[k] * mdp.phi(e)[k];
      return r + mdp.gamma() * sol.values[mdp.next(e)];
    };
    const double chosen = q(sol.policy[s]);
    violations += std::abs(chosen - sol.values[s]) > tol;
    for (int a = 0; a < mdp.num_actions(static_cast<StateId>(s)); ++a) {
      violations += q(a) > std::min(chosen, sol.values[s]) + tol;
    }
  }
  return violations;
}

// A random MDP (random_mdp.h) that the test needs to exist.
inline Mdp random_test_mdp(int64_t states, int actions, int features, uint64_t seed) {
  RandomMdpSpec spec;
  spec.states = states;
  spec.actions = actions;
  spec.features = features;
  spec.seed = seed;
  Result<Mdp> mdp = make_random_mdp(spec);
  if (!mdp.ok()) std::abort();  // the spec above is valid by construction
  return std::move(*mdp);
}

inline std::vector<double> random_weights(uint64_t seed, int k) {
  std::vector<double> w(k);
  uint64_t x = seed * 0x9e3779b97f4a7c15ULL + 1;
  for (double& v : w) {
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    v = static_cast<double>(x >> 11) * 0x1.0p-53 * 2.0 - 1.0;
  }
  return w;
}

}  // namespace styleirl::testing
