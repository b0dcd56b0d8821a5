#include "core/learn/learner.h"

#include <cassert>
#include <chrono>
#include <cmath>

namespace styleirl {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

bool finite_nonnegative(double x) { return std::isfinite(x) && x >= 0.0; }

}  // namespace

Status StopCriteria::validate() const {
  if (max_iterations < 1) return Error{"max_iterations must be at least 1"};
  if (patience < 0) return Error{"patience must be 0 (off) or a positive iteration count"};
  if (!finite_nonnegative(time_budget_seconds)) {
    return Error{"time_budget_seconds must be a finite number >= 0 (0 is no budget)"};
  }
  if (!finite_nonnegative(target_distance)) {
    return Error{"target_distance must be a finite number >= 0"};
  }
  return {};
}

Status LearnerOptions::validate(int num_features) const {
  if (Status s = stop.validate(); !s) return s;
  if (!initial_weights.empty()) {
    if (static_cast<int>(initial_weights.size()) != num_features) {
      return Error{"initial_weights has " + std::to_string(initial_weights.size()) +
                   " entries, but the problem has " + std::to_string(num_features) + " features"};
    }
    double norm = 0.0;
    for (double x : initial_weights) {
      if (!std::isfinite(x)) return Error{"initial_weights must be finite (got NaN or infinity)"};
      norm += x * x;
    }
    if (norm == 0.0) return Error{"initial_weights must not be all zero"};
  }
  if (!finite_nonnegative(epsilon)) return Error{"epsilon must be a finite number >= 0"};
  if (!finite_nonnegative(saturation_tolerance)) {
    return Error{"saturation_tolerance must be a finite number >= 0"};
  }
  if (max_hull_facets < 0) return Error{"max_hull_facets must be 0 (no limit) or positive"};
  if (!finite_nonnegative(span_tolerance)) {
    return Error{"span_tolerance must be a finite number >= 0"};
  }
  return {};
}

std::string_view to_string(StopReason reason) {
  switch (reason) {
    case StopReason::kRunning:
      return "running";
    case StopReason::kConverged:
      return "converged";
    case StopReason::kCertified:
      return "certified";
    case StopReason::kMaxIterations:
      return "max_iterations";
    case StopReason::kPatience:
      return "no_improvement";
    case StopReason::kTimeBudget:
      return "time_budget";
    case StopReason::kTargetReached:
      return "target_distance";
    case StopReason::kHullLimit:
      return "hull_limit";
    case StopReason::kCancelled:
      return "cancelled";
    case StopReason::kFailed:
      return "failed";
  }
  return "unknown";
}

Learner::Learner(LearningProblem problem, const LearnerOptions& options)
    : problem_(std::move(problem)), options_(options), oracle_(problem_, options.oracle) {
  assert(options.validate(problem_.num_features()).ok());
  oracle_.set_cancel(options.stop.cancel);
}

double Learner::scale() const { return std::max(problem_.mu_scale(), 1e-300); }

double Learner::distance_to_expert(std::span<const double> mu) const {
  double d = 0.0;
  for (size_t k = 0; k < mu.size(); ++k) {
    const double e = mu[k] - problem_.mu_expert()[k];
    d += e * e;
  }
  return std::sqrt(d);
}

std::vector<double> Learner::initial_weights() const {
  std::vector<double> w =
      options_.initial_weights.empty() ? problem_.mu_expert() : options_.initial_weights;
  double norm = 0.0;
  for (double x : w) norm += x * x;
  norm = std::sqrt(norm);
  if (norm == 0.0) {
    w.assign(w.size(), 0.0);
    w[0] = 1.0;
    return w;
  }
  for (double& x : w) x /= norm;
  return w;
}

bool Learner::step() {
  if (stop_ != StopReason::kRunning) return false;
  const StopCriteria& stop = options_.stop;
  const int done = iterations_ - segment_start_;
  if (stop.cancel && stop.cancel->load(std::memory_order_relaxed)) {
    stop_ = StopReason::kCancelled;
  } else if (done >= stop.max_iterations) {
    stop_ = StopReason::kMaxIterations;
  } else if (stop.time_budget_seconds > 0.0 && segment_seconds_ >= stop.time_budget_seconds) {
    stop_ = StopReason::kTimeBudget;
  } else if (!policies_.empty() && policies_[best_].distance <= stop.target_distance) {
    stop_ = StopReason::kTargetReached;
  } else if (stop.patience > 0 && iterations_ - last_improvement_ >= stop.patience) {
    stop_ = StopReason::kPatience;
  }
  if (stop_ != StopReason::kRunning) return false;

  const auto t = Clock::now();
  LearnerReport report;
  report.iteration = iterations_ + 1;
  solved_this_step_ = false;
  Result<Outcome> outcome = iterate(report);
  const double dt = seconds_since(t);
  seconds_ += dt;
  segment_seconds_ += dt;
  if (!outcome && stop.cancel && stop.cancel->load(std::memory_order_relaxed)) {
    // Cancelled inside a solve: the iteration did not happen, every result so far stands.
    stop_ = StopReason::kCancelled;
    return false;
  }
  if (!outcome) {
    stop_ = StopReason::kFailed;
    error_ = outcome.error();
    return false;
  }
  if (solved_this_step_) {
    ++iterations_;
    report.best_distance = policies_[best_].distance;
    geometry_seconds_ += report.geometry_seconds;
    history_.push_back(std::move(report));
  } else if (*outcome == Outcome::kContinue) {
    stop_ = StopReason::kFailed;  // a programmer error: every iteration solves or finishes
    error_ = std::string(name()) + ": an iteration neither solved a reward nor finished";
    return false;
  }
  if (*outcome == Outcome::kFinished) stop_ = StopReason::kConverged;
  if (*outcome == Outcome::kCertified) stop_ = StopReason::kCertified;
  if (*outcome == Outcome::kHullLimit) stop_ = StopReason::kHullLimit;
  return solved_this_step_;
}

Result<size_t> Learner::solve_policy(std::span<const double> w, LearnerReport& report) {
  assert(!solved_this_step_ && static_cast<int>(w.size()) == problem_.num_features());
  const double before = oracle_.solve_seconds();
  const int id = static_cast<int>(policies_.size());
  Result<std::vector<double>> sum = oracle_.sum_mu(w, id);
  if (!sum) return Error{sum.error()};
  DiscoveredPolicy p;
  p.w.assign(w.begin(), w.end());
  p.mu_sum = std::move(*sum);
  p.mu = p.mu_sum;
  for (double& x : p.mu) x /= static_cast<double>(problem_.num_examples());
  p.distance = distance_to_expert(p.mu);
  p.iteration = iterations_ + 1;
  if (policies_.empty() || p.distance < policies_[best_].distance) {
    best_ = policies_.size();
    last_improvement_ = iterations_ + 1;
  }
  report.w = p.w;
  report.mu = p.mu;
  report.distance = p.distance;
  report.solve_seconds = oracle_.solve_seconds() - before;
  policies_.push_back(std::move(p));
  solved_this_step_ = true;
  return policies_.size() - 1;
}

Status Learner::add_examples(std::vector<Example> more) {
  const auto t = Clock::now();
  const size_t first = problem_.num_examples();
  if (Status s = problem_.add_examples(std::move(more)); !s) return s;
  const double n = static_cast<double>(problem_.num_examples());
  for (size_t j = 0; j < policies_.size(); ++j) {
    DiscoveredPolicy& p = policies_[j];
    Result<std::vector<double>> extra = oracle_.extend(p.w, static_cast<int>(j), first);
    if (!extra) {
      stop_ = StopReason::kFailed;
      error_ = extra.error();
      return Error{extra.error()};
    }
    for (size_t k = 0; k < p.mu.size(); ++k) {
      p.mu_sum[k] += (*extra)[k];
      p.mu[k] = p.mu_sum[k] / n;
    }
    p.distance = distance_to_expert(p.mu);
  }
  best_ = 0;
  for (size_t j = 1; j < policies_.size(); ++j) {
    if (policies_[j].distance < policies_[best_].distance) best_ = j;
  }
  on_examples_added();
  if (stop_ != StopReason::kFailed) stop_ = StopReason::kRunning;
  segment_start_ = iterations_;
  last_improvement_ = iterations_;
  segment_seconds_ = 0.0;
  seconds_ += seconds_since(t);
  return {};
}

Status Learner::set_stop_criteria(const StopCriteria& stop) {
  if (Status s = stop.validate(); !s) return s;
  options_.stop = stop;
  oracle_.set_cancel(stop.cancel);
  if (stop_ != StopReason::kFailed && stop_ != StopReason::kConverged &&
      stop_ != StopReason::kCertified) {
    stop_ = StopReason::kRunning;
  }
  segment_start_ = iterations_;
  last_improvement_ = iterations_;
  segment_seconds_ = 0.0;
  return {};
}

LearnerResult Learner::result() const {
  LearnerResult r;
  if (!policies_.empty()) {
    const DiscoveredPolicy& best = policies_[best_];
    r.w = best.w;
    r.mu = best.mu;
    r.distance = best.distance;
    r.best_iteration = best.iteration;
  }
  r.iterations = iterations_;
  r.stop = stop_;
  r.error = error_;
  r.seconds = seconds_;
  r.solve_seconds = oracle_.solve_seconds();
  r.geometry_seconds = geometry_seconds_;
  fill_mixture(r);
  r.certified =
      (stop_ == StopReason::kConverged || stop_ == StopReason::kCertified) && proves_answer();
  return r;
}

}  // namespace styleirl
