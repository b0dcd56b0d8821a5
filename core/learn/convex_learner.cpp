#include "core/learn/convex_learner.h"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <limits>

#include "core/learn/min_norm_point.h"

namespace styleirl {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

double dot(std::span<const double> a, std::span<const double> b) {
  double s = 0.0;
  for (size_t k = 0; k < a.size(); ++k) s += a[k] * b[k];
  return s;
}

double distance(std::span<const double> a, std::span<const double> b) {
  double s = 0.0;
  for (size_t k = 0; k < a.size(); ++k) s += (a[k] - b[k]) * (a[k] - b[k]);
  return std::sqrt(s);
}

// Two unit normals count as the same direction within this (max-norm) distance.
constexpr double kSameNormal = 1e-8;

}  // namespace

ConvexLearner::ConvexLearner(LearningProblem problem, const LearnerOptions& options)
    : Learner(std::move(problem), options),
      frame_(this->problem().num_features(), options.span_tolerance * scale()) {}

Result<ConvexLearner::Insert> ConvexLearner::add_point(size_t policy) {
  const std::vector<double>& x = policies()[policy].mu;
  const double dup = options().saturation_tolerance * scale();
  for (const Point& p : points_) {
    if (distance(p.x, x) <= dup) return Insert::kDuplicate;
  }
  points_.push_back({policy, x});
  if (frame_.add(x)) {
    coords_.clear();
    for (const Point& p : points_) coords_.push_back(frame_.coordinates(p.x));
    hull_.reset();
    table_.clear();
    return Insert::kGrew;
  }
  coords_.push_back(frame_.coordinates(x));
  if (!hull_) return Insert::kAdded;
  const Eigen::VectorXd& y = coords_.back();
  Result<bool> added =
      hull_->add({y.data(), static_cast<size_t>(y.size())}, static_cast<int>(points_.size() - 1));
  if (!added) return Error{added.error()};
  table_.apply(hull_->changes(), context());
  hull_->clear_changes();
  return *added ? Insert::kAdded : Insert::kNotOutside;
}

Status ConvexLearner::build_hull() {
  const int d = frame_.dim();
  assert(d >= 1 && points_.size() >= static_cast<size_t>(d) + 1);
  std::vector<double> flat;
  std::vector<int> labels;
  flat.reserve(points_.size() * d);
  for (size_t i = 0; i < points_.size(); ++i) {
    flat.insert(flat.end(), coords_[i].data(), coords_[i].data() + d);
    labels.push_back(static_cast<int>(i));
  }
  Result<FeatureHull> hull = FeatureHull::build(d, flat, labels);
  if (!hull) return Error{hull.error()};
  hull_.emplace(std::move(*hull));
  table_.clear();
  table_.apply(hull_->changes(), context());
  hull_->clear_changes();
  return {};
}

FacetTable::Context ConvexLearner::context() const {
  return {coords_, frame_.coordinates(mu_expert()),
          [this](const std::vector<double>& n, double o) { return known_saturated(n, o); }};
}

bool ConvexLearner::known_saturated(const std::vector<double>& normal, double offset) const {
  const Eigen::VectorXd n =
      frame_.basis() * Eigen::Map<const Eigen::VectorXd>(normal.data(), frame_.dim());
  const double offset_k = offset + n.dot(frame_.origin());
  const double tol = options().saturation_tolerance * scale();
  // The solved w's sorted by first coordinate: only those within kSameNormal of n(0) can match.
  auto it = std::lower_bound(solved_.begin(), solved_.end(),
                             std::make_pair(n(0) - kSameNormal, size_t{0}));
  for (; it != solved_.end() && it->first <= n(0) + kSameNormal; ++it) {
    const DiscoveredPolicy& p = policies()[it->second];
    bool same = true;
    for (int k = 1; k < n.size() && same; ++k) same = std::fabs(p.w[k] - n(k)) <= kSameNormal;
    if (same && dot(p.w, p.mu) <= offset_k + tol) return true;
  }
  return false;
}

void ConvexLearner::note_solved() {
  while (solved_.size() < policies().size()) {
    const size_t j = solved_.size();
    solved_.insert(
        std::upper_bound(solved_.begin(), solved_.end(), std::make_pair(policies()[j].w[0], j)),
        {policies()[j].w[0], j});
  }
}

void ConvexLearner::reset_probes() {
  probes_.clear();
  probes_ready_ = false;
}

Result<Learner::Outcome> ConvexLearner::iterate(LearnerReport& report) {
  const int k = problem().num_features();
  const std::vector<double>& mu_e = mu_expert();
  while (true) {
    switch (phase_) {
      case Phase::kInitial: {
        report.phase = "initial";
        Result<size_t> j = solve_policy(initial_weights(), report);
        if (!j) return Error{j.error()};
        note_solved();
        const auto t = Clock::now();
        if (Result<Insert> g = add_point(*j); !g) return Error{g.error()};
        mixture_.reset(*j, policies()[*j].mu);
        report.mixture_distance = distance(mu_e, mixture_.point());
        phase_ = frame_.dim() == k ? Phase::kHull : Phase::kAl;
        report.geometry_seconds += seconds_since(t);
        return Outcome::kContinue;
      }
      case Phase::kAl: {
        if (frame_.dim() == k) {
          phase_ = Phase::kHull;
          continue;
        }
        std::vector<double> w(k);
        for (int i = 0; i < k; ++i) w[i] = mu_e[i] - mixture_.point()[i];
        const double t = distance(mu_e, mixture_.point());
        if (t <= options().epsilon * scale()) {
          phase_ = Phase::kProbe;
          reset_probes();
          continue;
        }
        for (double& x : w) x /= t;
        report.phase = "al";
        Result<size_t> j = solve_policy(w, report);
        if (!j) return Error{j.error()};
        note_solved();
        const auto t0 = Clock::now();
        Result<Insert> added = add_point(*j);
        if (!added) return Error{added.error()};
        mixture_.absorb(*j, policies()[*j].mu, mu_e);
        report.mixture_distance = distance(mu_e, mixture_.point());
        if (frame_.dim() == k) {
          phase_ = Phase::kHull;
        } else if (*added != Insert::kGrew) {
          phase_ = Phase::kProbe;  // AL stopped adding dimensions
          reset_probes();
        }
        report.geometry_seconds += seconds_since(t0);
        return Outcome::kContinue;
      }
      case Phase::kProbe: {
        if (frame_.dim() == k) {
          phase_ = Phase::kHull;
          continue;
        }
        if (!probes_ready_) {
          const Eigen::MatrixXd c = frame_.complement();
          for (Eigen::Index i = 0; i < c.cols(); ++i) {
            probes_.push_back(c.col(i));
            probes_.push_back(-c.col(i));
          }
          probes_ready_ = true;
        }
        if (probes_.empty()) {  // every probe stayed in the span: Co(U) lies in it
          phase_ = Phase::kHull;
          continue;
        }
        const Eigen::VectorXd u = probes_.front();
        report.phase = "probe";
        Result<size_t> j = solve_policy({u.data(), static_cast<size_t>(u.size())}, report);
        if (!j) return Error{j.error()};  // (a cancelled probe stays pending)
        probes_.erase(probes_.begin());
        note_solved();
        const auto t0 = Clock::now();
        Result<Insert> added = add_point(*j);
        if (!added) return Error{added.error()};
        if (*added == Insert::kGrew) reset_probes();  // the complement changed
        report.geometry_seconds += seconds_since(t0);
        return Outcome::kContinue;
      }
      case Phase::kHull: {
        if (frame_.dim() == 0) return Outcome::kFinished;  // Co(U) is one point
        const auto t0 = Clock::now();
        if (!hull_) {
          if (Status s = build_hull(); !s) return Error{s.error()};
        }
        const FacetTable::Context ctx = context();
        std::optional<FacetTable::Choice> choice =
            table_.choose(ctx, options().saturation_tolerance * scale());
        if (!choice && !hull_->verify()) {
          // The change log had drifted from Qhull (verify() made it a reset): re-read the hull
          // before concluding that no open facet is left.
          table_.apply(hull_->changes(), ctx);
          hull_->clear_changes();
          choice = table_.choose(ctx, options().saturation_tolerance * scale());
        }
        report.geometry_seconds += seconds_since(t0);
        if (!choice) return Outcome::kFinished;  // Algorithm 1, line 13: N(C) is empty
        if (options().certified_stop && certified_by(*choice)) {
          certifying_claim_ = choice->outside ? 3 : 4;
          return Outcome::kCertified;  // line 13: Claims 3 and 4
        }
        // Section 4: a Qhull step cannot be interrupted, so one that would overrun the facet
        // limit or (predicted by the last, doubled) the time budget is not started.
        const int64_t max_facets = options().max_hull_facets;
        if ((max_facets > 0 && table_.size() > max_facets) ||
            2.0 * last_insert_seconds_ > time_left()) {
          return Outcome::kHullLimit;
        }
        report.phase = choice->outside ? "outside" : "inside";
        report.facets = table_.size();
        report.open_facets = table_.open();
        Eigen::VectorXd n =
            frame_.basis() * Eigen::Map<const Eigen::VectorXd>(choice->normal.data(), frame_.dim());
        n.normalize();
        const double offset = choice->offset + n.dot(frame_.origin());
        Result<size_t> j = solve_policy({n.data(), static_cast<size_t>(n.size())}, report);
        if (!j) return Error{j.error()};
        note_solved();
        const auto t1 = Clock::now();
        const std::vector<double>& mu = policies()[*j].mu;
        const double tol = options().saturation_tolerance * scale();
        const bool in_span = frame_.residual(mu) <= options().span_tolerance * scale();
        if (in_span && dot({n.data(), static_cast<size_t>(n.size())}, mu) <= offset + tol) {
          table_.mark_saturated(choice->id);
        } else {
          const auto ti = Clock::now();
          Result<Insert> added = add_point(*j);
          if (!added) return Error{added.error()};
          last_insert_seconds_ = seconds_since(ti);
          if (*added == Insert::kGrew && frame_.dim() < k) {
            phase_ = Phase::kProbe;  // the span was wrong after all: probe again
            reset_probes();
          } else if (*added == Insert::kDuplicate || *added == Insert::kNotOutside) {
            // Beyond the facet by more than the tolerance, yet a known point or inside the hull
            // by Qhull's own precision: a rounding corner. Close the facet so the loop cannot
            // repeat it.
            ++forced_saturations_;
            table_.mark_saturated(choice->id);
          }
        }
        report.geometry_seconds += seconds_since(t1);
        return Outcome::kContinue;
      }
    }
  }
}

bool ConvexLearner::certified_by(const FacetTable::Choice& choice) const {
  const double t = best_distance();
  const double perp = frame_.residual(mu_expert());
  const double t_frame = std::sqrt(std::max(t * t - perp * perp, 0.0));
  return certifies_best(choice.outside, choice.beyond, choice.distance, t_frame,
                        options().saturation_tolerance * scale());
}

bool ConvexLearner::proves_answer() const {
  return forced_saturations_ == 0 && problem().horizon() == HorizonMode::kInfinite;
}

void ConvexLearner::on_examples_added() {
  certifying_claim_ = 0;
  const int k = problem().num_features();
  frame_ = AffineFrame(k, options().span_tolerance * scale());
  points_.clear();
  coords_.clear();
  hull_.reset();
  table_.clear();
  for (size_t j = 0; j < policies().size(); ++j) {
    Result<Insert> ignored = add_point(j);  // no hull yet: cannot fail
    (void)ignored;
  }
  mixture_.recompute(policies());
  if (policies().empty()) {
    phase_ = Phase::kInitial;
  } else if (frame_.dim() == k) {
    phase_ = Phase::kHull;
  } else if (phase_ == Phase::kInitial || phase_ == Phase::kAl) {
    phase_ = Phase::kAl;
  } else {
    phase_ = Phase::kProbe;
    reset_probes();
  }
}

std::vector<ConvexLearner::Facet> ConvexLearner::facets() const {
  std::vector<Facet> out;
  if (!hull_) return out;
  table_.for_each([&](const FacetTable::Entry& e) {
    Facet f;
    const Eigen::VectorXd n =
        frame_.basis() * Eigen::Map<const Eigen::VectorXd>(e.normal.data(), frame_.dim());
    f.offset = e.offset + n.dot(frame_.origin());
    f.normal.assign(n.data(), n.data() + n.size());
    f.saturated = e.saturated;
    for (int p : e.vertices) f.policies.push_back(points_[p].policy);
    out.push_back(std::move(f));
  });
  return out;
}

}  // namespace styleirl
