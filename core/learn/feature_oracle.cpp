#include "core/learn/feature_oracle.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace styleirl {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

void add_to(std::vector<double>& acc, const std::vector<double>& x) {
  for (size_t k = 0; k < acc.size(); ++k) acc[k] += x[k];
}

// Cosine of the angle between a and b (0 when either is zero).
double cosine(std::span<const double> a, std::span<const double> b) {
  double ab = 0.0, aa = 0.0, bb = 0.0;
  for (size_t k = 0; k < a.size(); ++k) {
    ab += a[k] * b[k];
    aa += a[k] * a[k];
    bb += b[k] * b[k];
  }
  return aa > 0.0 && bb > 0.0 ? ab / std::sqrt(aa * bb) : 0.0;
}

// A solve starts from the MDP's previous policy only when w is this close in angle to the
// previous w; otherwise from the myopic policy (a cold solve). Convex AL's successive w's are
// facet normals, nearly always more than 60 degrees apart, and a policy optimal for one of them
// is a worse start than the myopic one: warm starts took 18 % more sweeps over 40 iterations
// at 100,000 states (627 against 514, K = 8; 637 against 510, K = 4). Small steps of w (the
// AL methods near convergence, re-solves after a small edit) still start warm.
constexpr double kWarmCosine = 0.99;

}  // namespace

FeatureOracle::FeatureOracle(const LearningProblem& problem, OracleParams params)
    : problem_(&problem), params_(std::move(params)) {
  grow();
}

void FeatureOracle::grow() {
  while (per_mdp_.size() < problem_->mdps().size()) per_mdp_.emplace_back();
}

Status FeatureOracle::solve_in(size_t mdp, std::span<const double> w) {
  PerMdp& m = per_mdp_[mdp];
  const bool warm = m.has_solution && cosine(w, m.solution.weights) >= kWarmCosine;
  if (Status s =
          solve_into(*problem_->mdps()[mdp], w, params_.solve, m.workspace, m.solution, warm);
      !s) {
    return s;
  }
  m.has_solution = true;
  ++solves_;
  tie_solves_ += m.solution.tie_solves;
  tie_evaluations_ += m.solution.tie_evaluations;
  tie_seconds_ += m.solution.tie_seconds;
  return {};
}

const Policy* FeatureOracle::kept_policy(size_t mdp, int policy_id) const {
  for (const auto& [id, policy] : per_mdp_[mdp].kept) {
    if (id == policy_id) return &policy;
  }
  return nullptr;
}

void FeatureOracle::keep(size_t mdp, int policy_id) {
  PerMdp& m = per_mdp_[mdp];
  const size_t bytes = m.solution.policy.size() * sizeof(int32_t);
  if (stored_bytes_ + bytes > params_.policy_store_bytes || kept_policy(mdp, policy_id)) return;
  m.kept.emplace_back(policy_id, m.solution.policy);
  stored_bytes_ += bytes;
}

void FeatureOracle::forget(int policy_id) {
  for (PerMdp& m : per_mdp_) {
    for (size_t i = 0; i < m.kept.size(); ++i) {
      if (m.kept[i].first != policy_id) continue;
      stored_bytes_ -= m.kept[i].second.size() * sizeof(int32_t);
      m.kept.erase(m.kept.begin() + static_cast<std::ptrdiff_t>(i));
      break;
    }
  }
}

Result<std::vector<double>> FeatureOracle::sum_mu(std::span<const double> w, int policy_id) {
  const auto t = Clock::now();
  grow();
  std::vector<double> sum(problem_->num_features(), 0.0);
  for (size_t m = 0; m < per_mdp_.size(); ++m) {
    if (Status s = solve_in(m, w); !s) {
      forget(policy_id);  // a failed or cancelled sum keeps nothing under its id
      return Error{s.error()};
    }
    keep(m, policy_id);
    for (size_t i = 0; i < problem_->num_examples(); ++i) {
      if (static_cast<size_t>(problem_->mdp_of(i)) != m) continue;
      add_to(sum, problem_->policy_mu(i, per_mdp_[m].solution.policy));
    }
  }
  solve_seconds_ += seconds_since(t);
  return sum;
}

Result<std::vector<double>> FeatureOracle::extend(std::span<const double> w, int policy_id,
                                                  size_t first_example) {
  const auto t = Clock::now();
  grow();
  std::vector<double> sum(problem_->num_features(), 0.0);
  for (size_t m = 0; m < per_mdp_.size(); ++m) {
    const Policy* policy = nullptr;
    for (size_t i = first_example; i < problem_->num_examples(); ++i) {
      if (static_cast<size_t>(problem_->mdp_of(i)) != m) continue;
      if (!policy) {
        policy = kept_policy(m, policy_id);
        if (!policy) {
          if (Status s = solve_in(m, w); !s) return Error{s.error()};
          keep(m, policy_id);
          policy = &per_mdp_[m].solution.policy;
        }
      }
      add_to(sum, problem_->policy_mu(i, *policy));
    }
  }
  solve_seconds_ += seconds_since(t);
  return sum;
}

}  // namespace styleirl
