#pragma once
// FeatureOracle: w -> mu(w) for a LearningProblem, the one expensive step every learner
// repeats (Lee & Popovic 2010, Algorithm 1 line "solve for pi_w"; Abbeel & Ng 2004 step 4).
//
// For each distinct MDP of the problem it solves the optimal policy once (solve_into with a
// SolveWorkspace kept per MDP; warm-started from that MDP's previous solution when w is within
// about 8 degrees of the previous w, cold otherwise: see kWarmCosine), then sums policy_mu over
// the MDP's examples. The per-example sums are returned too, so refinement (Section 4.4) can
// extend a known policy's mu to new examples only.
//
// Refinement needs a known policy's actions in an MDP it was solved in, for the new examples
// that start somewhere new. The oracle keeps the policies it solved while their total size is
// under `policy_store_bytes`; beyond that, extending re-solves the w (warm-started).

#include <cstddef>
#include <span>
#include <vector>

#include "core/learn/learning_problem.h"
#include "core/solve/optimal_policy.h"

namespace styleirl {

struct OracleParams {
  SolveParams solve;
  size_t policy_store_bytes = size_t{256} << 20;  // 256 MiB of kept policies
};

class FeatureOracle {
 public:
  // problem must outlive the oracle; params must be valid for each of its MDPs.
  FeatureOracle(const LearningProblem& problem, OracleParams params);

  // mu(w) as the sum over all examples (divide by num_examples() for the mean). w must be
  // finite with K entries. `policy_id` names the solved policies for later extend() calls.
  Result<std::vector<double>> sum_mu(std::span<const double> w, int policy_id);

  // The sum over examples [first_example, num_examples) of policy `policy_id` (whose weights are
  // w), using its kept policies where possible and solving otherwise. For refinement.
  Result<std::vector<double>> extend(std::span<const double> w, int policy_id,
                                     size_t first_example);

  double solve_seconds() const { return solve_seconds_; }  // cumulative, solves + mu
  int solves() const { return solves_; }                   // MDP solves so far
  // Of those solves, the tie rule's part (optimal_policy.h): restricted solves (one feature
  // each), their evaluations, and their seconds.
  int tie_solves() const { return tie_solves_; }
  int tie_evaluations() const { return tie_evaluations_; }
  double tie_seconds() const { return tie_seconds_; }
  size_t stored_policy_bytes() const { return stored_bytes_; }
  // The flag every solve checks (SolveParams::cancel): a cancelled sum_mu fails with
  // kSolveCancelled, keeps nothing, and leaves the oracle usable.
  void set_cancel(const std::atomic<bool>* cancel) { params_.solve.cancel = cancel; }

 private:
  struct PerMdp {
    SolveWorkspace workspace;
    Solution solution;
    bool has_solution = false;
    std::vector<std::pair<int, Policy>> kept;  // (policy id, policy), ids increasing
  };
  Status solve_in(size_t mdp, std::span<const double> w);
  const Policy* kept_policy(size_t mdp, int policy_id) const;
  void keep(size_t mdp, int policy_id);
  void forget(int policy_id);
  void grow();  // new MDPs in the problem

  const LearningProblem* problem_;
  OracleParams params_;
  std::vector<PerMdp> per_mdp_;
  double solve_seconds_ = 0.0;
  int solves_ = 0;
  int tie_solves_ = 0, tie_evaluations_ = 0;
  double tie_seconds_ = 0.0;
  size_t stored_bytes_ = 0;
};

}  // namespace styleirl
