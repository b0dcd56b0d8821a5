#pragma once
// Shared helpers of the learner tests: random problems with planted or random experts, and
// the learners run to a stop.

#include <cmath>
#include <memory>
#include <vector>

#include "core/learn/learner.h"
#include "core/learn/make_learner.h"
#include "core/mdp/random_mdp.h"
#include "core/solve/feature_expectations.h"
#include "core/solve/optimal_policy.h"

namespace styleirl::testing {

inline Mdp random_mdp(int64_t states, int actions, int features, uint64_t seed, double gamma = 0.9,
                      int quantize = 0) {
  RandomMdpSpec spec;
  spec.states = states;
  spec.actions = actions;
  spec.features = features;
  spec.seed = seed;
  spec.gamma = gamma;
  spec.quantize = quantize;
  Result<Mdp> mdp = make_random_mdp(spec);
  assert(mdp.ok());
  return std::move(*mdp);
}

// Uniform on the unit sphere (normalized Gaussian-ish: normalized uniform cube, good enough).
inline std::vector<double> random_unit(SplitMix64& rng, int k) {
  std::vector<double> w(k);
  double n = 0.0;
  do {
    n = 0.0;
    for (double& x : w) {
      x = 2.0 * rng.uniform() - 1.0;
      n += x * x;
    }
  } while (n < 1e-6 || n > 1.0);
  for (double& x : w) x /= std::sqrt(n);
  return w;
}

// Follows a policy from `start` for `steps` steps.
inline Trajectory follow(const Mdp& mdp, const Policy& policy, StateId start, int steps) {
  Trajectory t;
  StateId s = start;
  for (int i = 0; i < steps; ++i) {
    t.steps.push_back({s, policy[s]});
    s = mdp.next(mdp.first_edge(s) + static_cast<EdgeId>(policy[s]));
  }
  return t;
}

// Uniformly random actions (not a stationary policy: the expert is optimal for no reward).
inline Trajectory random_walk(const Mdp& mdp, StateId start, int steps, uint64_t seed) {
  SplitMix64 rng(seed);
  Trajectory t;
  StateId s = start;
  for (int i = 0; i < steps; ++i) {
    const int a = static_cast<int>(rng.below(static_cast<uint64_t>(mdp.num_actions(s))));
    t.steps.push_back({s, a});
    s = mdp.next(mdp.first_edge(s) + static_cast<EdgeId>(a));
  }
  return t;
}

// Steps after which gamma^T * bound falls below `tolerance`.
inline int steps_for(double gamma, double bound, double tolerance) {
  return static_cast<int>(std::ceil(std::log(tolerance / bound) / std::log(gamma))) + 1;
}

inline LearningProblem problem_of(std::vector<Example> examples,
                                  HorizonMode horizon = HorizonMode::kInfinite) {
  Result<LearningProblem> p = LearningProblem::create(std::move(examples), horizon);
  assert(p.ok());
  return std::move(*p);
}

inline std::unique_ptr<Learner> learner_of(Algorithm a, LearningProblem problem,
                                           const LearnerOptions& options = {}) {
  Result<std::unique_ptr<Learner>> l = make_learner(a, std::move(problem), options);
  assert(l.ok());
  return std::move(*l);
}

inline void run(Learner& learner) {
  while (learner.step()) {
  }
}

inline double norm_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (size_t k = 0; k < a.size(); ++k) s += (a[k] - b[k]) * (a[k] - b[k]);
  return std::sqrt(s);
}

}  // namespace styleirl::testing
