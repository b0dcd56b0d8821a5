#pragma once
// Learner: the step-by-step interface shared by the apprenticeship learners (Abbeel & Ng 2004,
// projection and max-margin; Lee & Popovic 2010, Convex AL). A learner owns its problem and
// its FeatureOracle; each step() runs one iteration, which solves one reward w (for every MDP
// of the problem) and updates the algorithm's state. Callers report last() and cancel between
// steps; a UI runs the learner on a worker thread and copies the reports out.
//
//   while (learner.step()) show(learner.last());
//   LearnerResult r = learner.result();
//
// Stops, checked before each iteration (stop_reason() says which fired):
//   - the algorithm's own end (kConverged: e.g. Convex AL has no non-saturated facet left;
//     kCertified: Convex AL proved no undiscovered policy is nearer mu_E, convex_learner.h);
//   - max_iterations; patience (that many iterations without a better best distance);
//   - time_budget_seconds (time spent inside step(), so a paused UI does not use it up);
//   - target_distance (the best distance is at or below it);
//   - cancel (an atomic flag set by another thread), checked before each iteration and by the
//     solver between its passes (optimal_policy.h), so a running solve stops within one pass.
// A failure (a solver or hull error) stops with kFailed and error().
//
// Every learner's answer, like the paper's (Section 4.3, "return the w whose mu is closest"), is
// the discovered policy nearest mu_E: result().w, .mu, .distance. The AL methods also report
// their mixed policy (mixture weights over the discovered policies and its mu).

#include <atomic>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/learn/feature_oracle.h"
#include "core/learn/learning_problem.h"

namespace styleirl {

struct StopCriteria {
  int max_iterations = 200;          // >= 1
  int patience = 0;                  // 0: no "no improvement" stop
  double time_budget_seconds = 0.0;  // 0: none
  double target_distance = 0.0;      // stop once the best distance is <= this
  const std::atomic<bool>* cancel = nullptr;

  Status validate() const;
};

struct LearnerOptions {
  StopCriteria stop;
  // The first policy's weights (Abbeel & Ng's pi^(0)); empty: mu_E / ||mu_E|| (e_0 if mu_E = 0).
  // Normalized before use; must be finite and not all zero.
  std::vector<double> initial_weights;
  // Relative tolerances, times the problem's mu_scale(). The AL methods stop when the margin
  // t = ||mu_E - mu_bar|| (projection) or ||mu_E - Co(mu_j)|| (max-margin) is at most
  // epsilon; Convex AL counts a facet saturated when n . mu(n) <= o + saturation_tolerance, a
  // point a duplicate within saturation_tolerance, and a point outside the current affine span
  // when it is farther than span_tolerance (coarser: features are floats, see convex_learner.h).
  double epsilon = 1e-10;
  double saturation_tolerance = 1e-9;
  double span_tolerance = 1e-6;
  // Convex AL stops as soon as Claims 3-4 prove the answer (kCertified); false: only when no
  // open facet is left (kConverged), which finds every vertex of Co(U) (tests, measurements).
  bool certified_stop = true;
  // Convex AL stops (kHullLimit) before a hull insertion once the hull has more facets than
  // this (about 1 KB each in Qhull and the facet table at K = 10), or when the insertion,
  // predicted from the last one, would overrun the time budget. 0: no facet limit.
  int64_t max_hull_facets = 1000000;
  OracleParams oracle;

  Status validate(int num_features) const;
};

enum class StopReason {
  kRunning,
  kConverged,
  kCertified,
  kMaxIterations,
  kPatience,
  kTimeBudget,
  kTargetReached,
  kHullLimit,
  kCancelled,
  kFailed,
};
std::string_view to_string(StopReason reason);

// One iteration, as the learners report it.
struct LearnerReport {
  int iteration = 0;              // 1-based
  std::string phase;              // the algorithm's step kind ("al", "probe", "facet", ...)
  std::vector<double> w;          // the unit weights solved
  std::vector<double> mu;         // mu(w)
  double distance = 0.0;          // ||mu_E - mu(w)||
  double best_distance = 0.0;     // min over all iterations so far
  int64_t facets = 0;             // hull facets (Convex AL's hull phase; 0 otherwise)
  int64_t open_facets = 0;        //   of which not saturated
  double solve_seconds = 0.0;     // this iteration's solves
  double geometry_seconds = 0.0;  // this iteration's hull, facet choice, QPs, projections
  // AL methods: the mixed policy's distance ||mu_E - mu_bar|| after this iteration (NaN else).
  double mixture_distance = std::numeric_limits<double>::quiet_NaN();
};

// A solved reward and its feature expectations.
struct DiscoveredPolicy {
  std::vector<double> w;       // unit
  std::vector<double> mu;      // mean over the examples
  std::vector<double> mu_sum;  // sum over the examples (refinement extends it)
  double distance = 0.0;       // ||mu_E - mu||
  int iteration = 0;           // the iteration that found it
};

struct LearnerResult {
  std::vector<double> w, mu;  // the discovered policy nearest mu_E
  double distance = std::numeric_limits<double>::infinity();
  int best_iteration = 0;
  int iterations = 0;
  StopReason stop = StopReason::kRunning;
  std::string error;
  double seconds = 0.0, solve_seconds = 0.0, geometry_seconds = 0.0;
  // AL methods' mixed policy: weights over policies() (empty for Convex AL).
  std::vector<double> mixture;
  std::vector<double> mixture_mu;
  double mixture_distance = std::numeric_limits<double>::quiet_NaN();
  // The answer is proven the nearest to mu_E of all the policies the solver can return (Convex
  // AL's converged or certified stop, with no facet closed by its rounding guard, infinite
  // horizon). False for every other stop and learner.
  bool certified = false;
};

class Learner {
 public:
  virtual ~Learner() = default;
  Learner(const Learner&) = delete;
  Learner& operator=(const Learner&) = delete;

  virtual std::string_view name() const = 0;

  // One iteration; false when the learner has stopped (then nothing was done).
  bool step();
  StopReason stop_reason() const { return stop_; }
  const std::string& error() const { return error_; }

  // The latest iteration's report (requires at least one iteration) and all of them.
  const LearnerReport& last() const { return history_.back(); }
  const std::vector<LearnerReport>& history() const { return history_; }
  LearnerResult result() const;

  const LearningProblem& problem() const { return problem_; }
  const std::vector<DiscoveredPolicy>& policies() const { return policies_; }
  const FeatureOracle& oracle() const { return oracle_; }

  // Refinement (Lee & Popovic 2010, Section 4.4): appends examples, keeps every discovered
  // policy and computes only the new examples' feature expectations of each, then lets
  // learning resume (a learner stopped by its own end or by a limit may step again; the
  // limits then count from here). Fails, changing nothing, if an example is invalid.
  Status add_examples(std::vector<Example> more);

  // Replaces the stop criteria (e.g. "50 more iterations", a new target). A learner stopped by
  // a limit may step again; the iteration and time limits count from here. Invalid criteria
  // are an error and change nothing.
  Status set_stop_criteria(const StopCriteria& stop);

 protected:
  Learner(LearningProblem problem, const LearnerOptions& options);

  enum class Outcome { kContinue, kFinished, kCertified, kHullLimit };
  // One iteration: solve (through solve_policy) and update. Return kFinished when the
  // algorithm has ended; an iteration that ends without solving adds no report.
  virtual Result<Outcome> iterate(LearnerReport& report) = 0;
  // The policies' mu and mu_E have changed (refinement): rebuild derived state.
  virtual void on_examples_added() = 0;
  // The mixed policy, for result(); default none.
  virtual void fill_mixture(LearnerResult&) const {}
  // Whether the stop (kConverged or kCertified) proves the answer (LearnerResult::certified).
  virtual bool proves_answer() const { return false; }
  // Seconds left of the time budget in this segment (infinity without a budget).
  double time_left() const {
    return options_.stop.time_budget_seconds > 0.0
               ? options_.stop.time_budget_seconds - segment_seconds_
               : std::numeric_limits<double>::infinity();
  }
  // The best distance found so far (infinity before the first policy).
  double best_distance() const {
    return policies_.empty() ? std::numeric_limits<double>::infinity() : policies_[best_].distance;
  }

  // Solves unit weights w, records the policy (or finds the identical w solved before) and
  // fills the report's w, mu, distance and solve_seconds. Returns the policy's index.
  Result<size_t> solve_policy(std::span<const double> w, LearnerReport& report);

  const std::vector<double>& mu_expert() const { return problem_.mu_expert(); }
  double scale() const;  // problem().mu_scale(), at least the smallest normal double
  std::vector<double> initial_weights() const;
  const LearnerOptions& options() const { return options_; }
  double distance_to_expert(std::span<const double> mu) const;

 private:
  LearningProblem problem_;
  LearnerOptions options_;
  FeatureOracle oracle_;
  std::vector<DiscoveredPolicy> policies_;
  std::vector<LearnerReport> history_;
  StopReason stop_ = StopReason::kRunning;
  std::string error_;
  int iterations_ = 0;
  int segment_start_ = 0;  // iteration count when the limits were last reset (refinement)
  double seconds_ = 0.0, segment_seconds_ = 0.0;
  double geometry_seconds_ = 0.0;
  size_t best_ = 0;           // index of the policy nearest mu_E
  int last_improvement_ = 0;  // the iteration that last lowered the best distance
  bool solved_this_step_ = false;
};

}  // namespace styleirl
