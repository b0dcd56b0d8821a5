#include <catch2/catch.hpp>

#include <chrono>
#include <thread>

#include <atomic>
#include <cmath>
#include <limits>

#include "core/learn/make_learner.h"
#include "tests/core/learn/learn_test_util.h"

using namespace styleirl;
using namespace styleirl::testing;

// Behaviour every learner shares: the reports, the stops, the options' validation.

namespace {

struct Fixture {
  Mdp a = random_mdp(60, 4, 3, 21);
  Mdp b = random_mdp(30, 3, 3, 22);
  std::vector<Example> examples() const {
    return {{&a, random_walk(a, 0, 80, 1), "a"}, {&b, random_walk(b, 3, 60, 2), "b"}};
  }
};

}  // namespace

TEST_CASE("every learner reports consistent iterations", "[learn][learner]") {
  const Fixture f;
  for (Algorithm algo : kAllAlgorithms) {
    INFO(to_string(algo));
    LearnerOptions o;
    o.stop.max_iterations = 15;
    std::unique_ptr<Learner> l = learner_of(algo, problem_of(f.examples()), o);
    run(*l);
    REQUIRE(!l->history().empty());
    CHECK(l->stop_reason() != StopReason::kFailed);
    double best = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < l->history().size(); ++i) {
      const LearnerReport& r = l->history()[i];
      CHECK(r.iteration == static_cast<int>(i) + 1);
      double norm = 0.0;
      for (double x : r.w) norm += x * x;
      CHECK(std::sqrt(norm) == Approx(1.0).margin(1e-9));
      // mu(w) recomputed independently: solve in each MDP, Eq. 6 from each example's start.
      std::vector<double> mu(3, 0.0);
      for (const Example& e : f.examples()) {
        Result<Solution> s = solve(*e.mdp, r.w);
        REQUIRE(s.ok());
        const std::vector<double> m =
            policy_feature_expectations(*e.mdp, s->policy, e.trajectory.steps.front().state);
        for (int k = 0; k < 3; ++k) mu[k] += m[k] / 2.0;
      }
      for (int k = 0; k < 3; ++k) CHECK(r.mu[k] == Approx(mu[k]).margin(1e-9));
      CHECK(r.distance == Approx(norm_diff(r.mu, l->problem().mu_expert())).margin(1e-12));
      best = std::min(best, r.distance);
      CHECK(r.best_distance == best);
      CHECK(r.solve_seconds >= 0.0);
      CHECK(r.geometry_seconds >= 0.0);
    }
    const LearnerResult res = l->result();
    CHECK(res.distance == best);
    CHECK(res.iterations == static_cast<int>(l->history().size()));
    CHECK(l->history()[res.best_iteration - 1].distance == best);
    CHECK(res.w == l->history()[res.best_iteration - 1].w);
    CHECK(!l->step());  // stopped learners stay stopped
  }
}

TEST_CASE("the AL methods report a valid mixed policy", "[learn][learner]") {
  const Fixture f;
  for (Algorithm algo : {Algorithm::kProjection, Algorithm::kMaxMargin}) {
    INFO(to_string(algo));
    std::unique_ptr<Learner> l = learner_of(algo, problem_of(f.examples()));
    double previous = std::numeric_limits<double>::infinity();
    while (l->step()) {
      // The mixture only gets closer to mu_E (projection: a projection onto a segment that
      // contains the old point; max-margin: the nearest point of a growing hull).
      CHECK(l->last().mixture_distance <= previous + 1e-12);
      previous = l->last().mixture_distance;
    }
    const LearnerResult r = l->result();
    REQUIRE(r.mixture.size() == l->policies().size());
    double sum = 0.0;
    std::vector<double> mu(3, 0.0);
    for (size_t j = 0; j < r.mixture.size(); ++j) {
      CHECK(r.mixture[j] >= 0.0);
      sum += r.mixture[j];
      for (int k = 0; k < 3; ++k) mu[k] += r.mixture[j] * l->policies()[j].mu[k];
    }
    CHECK(sum == Approx(1.0));
    for (int k = 0; k < 3; ++k) CHECK(r.mixture_mu[k] == Approx(mu[k]).margin(1e-9));
    CHECK(r.mixture_distance == Approx(norm_diff(mu, l->problem().mu_expert())).margin(1e-9));
    // A mixture does at least as well as its best member.
    CHECK(r.mixture_distance <= r.distance + 1e-9);
  }
}

TEST_CASE("learners stop on each criterion", "[learn][learner]") {
  const Fixture f;
  for (Algorithm algo : kAllAlgorithms) {
    INFO(to_string(algo));
    {  // max iterations
      LearnerOptions o;
      o.stop.max_iterations = 3;
      std::unique_ptr<Learner> l = learner_of(algo, problem_of(f.examples()), o);
      run(*l);
      CHECK(l->result().iterations <= 3);
      if (l->result().iterations == 3) CHECK(l->stop_reason() == StopReason::kMaxIterations);
    }
    {  // cancellation, before and between iterations
      std::atomic<bool> cancel{true};
      LearnerOptions o;
      o.stop.cancel = &cancel;
      std::unique_ptr<Learner> l = learner_of(algo, problem_of(f.examples()), o);
      CHECK(!l->step());
      CHECK(l->stop_reason() == StopReason::kCancelled);
      CHECK(l->history().empty());
      cancel = false;
      std::unique_ptr<Learner> m = learner_of(algo, problem_of(f.examples()), o);
      REQUIRE(m->step());
      cancel = true;
      CHECK(!m->step());
      CHECK(m->stop_reason() == StopReason::kCancelled);
      CHECK(m->result().iterations == 1);
    }
    {  // time budget: spent by the first iteration
      LearnerOptions o;
      o.stop.time_budget_seconds = 1e-12;
      std::unique_ptr<Learner> l = learner_of(algo, problem_of(f.examples()), o);
      run(*l);
      CHECK(l->result().iterations == 1);
      CHECK(l->stop_reason() == StopReason::kTimeBudget);
    }
    {  // target distance: met by the first policy
      LearnerOptions o;
      o.stop.target_distance = 1e9;
      std::unique_ptr<Learner> l = learner_of(algo, problem_of(f.examples()), o);
      run(*l);
      CHECK(l->result().iterations == 1);
      CHECK(l->stop_reason() == StopReason::kTargetReached);
    }
    {  // patience: no better policy for 2 iterations
      LearnerOptions o;
      o.stop.patience = 2;
      o.stop.max_iterations = 1000;
      std::unique_ptr<Learner> l = learner_of(algo, problem_of(f.examples()), o);
      run(*l);
      const LearnerResult r = l->result();
      if (l->stop_reason() == StopReason::kPatience) {
        CHECK(r.iterations - r.best_iteration == 2);
      } else {
        CHECK(l->stop_reason() == StopReason::kConverged);
        CHECK(r.iterations - r.best_iteration < 2);
      }
    }
  }
}

TEST_CASE("invalid learner options are clear errors", "[learn][learner]") {
  const Fixture f;
  auto error_of = [&](LearnerOptions o) {
    Result<std::unique_ptr<Learner>> l =
        make_learner(Algorithm::kConvex, problem_of(f.examples()), o);
    REQUIRE(!l.ok());
    return l.error();
  };
  LearnerOptions o;
  o.initial_weights = {1.0, std::nan(""), 0.0};
  CHECK(error_of(o).find("initial_weights must be finite") != std::string::npos);
  o.initial_weights = {1.0, 2.0};
  CHECK(error_of(o).find("initial_weights has 2 entries, but the problem has 3") !=
        std::string::npos);
  o.initial_weights = {0.0, 0.0, 0.0};
  CHECK(error_of(o).find("must not be all zero") != std::string::npos);
  o = {};
  o.stop.max_iterations = 0;
  CHECK(error_of(o).find("max_iterations") != std::string::npos);
  o = {};
  o.stop.target_distance = std::nan("");
  CHECK(error_of(o).find("target_distance") != std::string::npos);
  o = {};
  o.stop.time_budget_seconds = -1.0;
  CHECK(error_of(o).find("time_budget_seconds") != std::string::npos);
  o = {};
  o.saturation_tolerance = std::numeric_limits<double>::infinity();
  CHECK(error_of(o).find("saturation_tolerance") != std::string::npos);
  o = {};
  o.oracle.solve.feature_priority = {7};
  CHECK(error_of(o).find("feature_priority") != std::string::npos);
  CHECK(parse_algorithm("gradient").error().find("choose convex, projection or maxmargin") !=
        std::string::npos);
  CHECK(*parse_algorithm("maxmargin") == Algorithm::kMaxMargin);
}

TEST_CASE("new stop criteria let a stopped learner go on", "[learn][learner]") {
  const Fixture f;
  LearnerOptions o;
  o.stop.max_iterations = 2;
  std::unique_ptr<Learner> l = learner_of(Algorithm::kConvex, problem_of(f.examples()), o);
  run(*l);
  REQUIRE(l->stop_reason() == StopReason::kMaxIterations);
  StopCriteria bad;
  bad.patience = -1;
  CHECK(!l->set_stop_criteria(bad).ok());
  CHECK(l->stop_reason() == StopReason::kMaxIterations);
  StopCriteria more;
  more.max_iterations = 3;  // counted from here
  REQUIRE(l->set_stop_criteria(more).ok());
  run(*l);
  CHECK(l->result().iterations >= 3);
  CHECK(l->result().iterations <= 5);
}

TEST_CASE("a cancel during a solve stops the learner with its best result intact",
          "[learn][learner]") {
  // 150,000 states: each solve takes long enough that a cancel from another thread lands in
  // it. The learner stops as cancelled (not failed), keeps what it had, and resumes to the
  // same answer as a learner never cancelled.
  const Mdp mdp = random_mdp(150000, 6, 4, 5, 0.95);
  const std::vector<Example> ex = {{&mdp, random_walk(mdp, 0, 200, 5), "walk"}};
  LearnerOptions o;
  o.stop.max_iterations = 8;
  std::unique_ptr<Learner> plain = learner_of(Algorithm::kConvex, problem_of(ex), o);
  run(*plain);
  std::atomic<bool> cancel{false};
  o.stop.cancel = &cancel;
  std::unique_ptr<Learner> l = learner_of(Algorithm::kConvex, problem_of(ex), o);
  for (int i = 0; i < 3; ++i) REQUIRE(l->step());
  const LearnerResult before = l->result();
  std::thread canceller([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(3));
    cancel = true;
  });
  const bool stepped = l->step();
  canceller.join();
  if (!stepped) {  // cancelled inside the solve (a loaded host may let the solve finish first)
    CHECK(l->stop_reason() == StopReason::kCancelled);
    CHECK(l->error().empty());
    CHECK(l->result().w == before.w);
    CHECK(l->result().distance == before.distance);
    CHECK(l->history().size() == 3);
  }
  cancel = false;
  StopCriteria again = o.stop;
  again.max_iterations = 8 - static_cast<int>(l->history().size());
  REQUIRE(l->set_stop_criteria(again).ok());
  run(*l);
  CHECK(l->result().iterations == plain->result().iterations);
  CHECK(l->result().distance == Approx(plain->result().distance).margin(1e-12));
}
