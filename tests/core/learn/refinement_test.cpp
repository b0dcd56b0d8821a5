#include <catch2/catch.hpp>

#include "core/learn/convex_learner.h"
#include "tests/core/learn/learn_test_util.h"

using namespace styleirl;
using namespace styleirl::testing;

// Section 4.4: adding examples keeps the discovered policies; only the new examples' feature
// expectations of each are computed, then learning resumes.

namespace {

std::vector<double> mean_mu(const std::vector<Example>& examples, const std::vector<double>& w) {
  std::vector<double> mu(w.size(), 0.0);
  for (const Example& e : examples) {
    Result<Solution> s = solve(*e.mdp, w);
    REQUIRE(s.ok());
    const std::vector<double> m =
        policy_feature_expectations(*e.mdp, s->policy, e.trajectory.steps.front().state);
    for (size_t k = 0; k < mu.size(); ++k) mu[k] += m[k] / static_cast<double>(examples.size());
  }
  return mu;
}

}  // namespace

TEST_CASE("refinement extends every known policy to the new examples only", "[learn][refine]") {
  const Mdp a = random_mdp(60, 4, 3, 31);
  const Mdp b = random_mdp(40, 3, 3, 32);
  const std::vector<Example> first = {{&a, random_walk(a, 0, 60, 1), "a"}};
  const std::vector<Example> more = {{&b, random_walk(b, 0, 60, 2), "b"},
                                     {&a, random_walk(a, 9, 60, 3), "a, elsewhere"}};
  for (Algorithm algo : kAllAlgorithms) {
    INFO(to_string(algo));
    LearnerOptions o;
    o.stop.max_iterations = 12;
    std::unique_ptr<Learner> l = learner_of(algo, problem_of(first), o);
    run(*l);
    const size_t known = l->policies().size();
    const int solves = l->oracle().solves();
    REQUIRE(l->add_examples(more).ok());
    CHECK(l->problem().num_examples() == 3);
    // One solve per known policy, in the new MDP b only: MDP a's policies were kept, so the
    // new example in a needs no solve.
    CHECK(l->oracle().solves() - solves == static_cast<int>(known));
    std::vector<Example> all = first;
    all.insert(all.end(), more.begin(), more.end());
    for (const DiscoveredPolicy& p : l->policies()) {
      const std::vector<double> mu = mean_mu(all, p.w);
      for (int k = 0; k < 3; ++k) CHECK(p.mu[k] == Approx(mu[k]).margin(1e-9));
      CHECK(p.distance == Approx(norm_diff(mu, l->problem().mu_expert())).margin(1e-9));
    }
    // Learning resumes, with fresh limits (max-margin may find mu_E already inside the hull of
    // the known policies' new mu, which ends it at once).
    if (l->step()) {
      CHECK(l->policies().size() == known + 1);
    } else {
      CHECK(algo == Algorithm::kMaxMargin);
      CHECK(l->stop_reason() == StopReason::kConverged);
    }
  }
}

TEST_CASE("without kept policies, refinement re-solves and gets the same numbers",
          "[learn][refine]") {
  const Mdp a = random_mdp(50, 4, 3, 41);
  const std::vector<Example> first = {{&a, random_walk(a, 0, 50, 1), "a"}};
  const std::vector<Example> more = {{&a, random_walk(a, 5, 50, 2), "a2"}};
  LearnerOptions keep, none;
  keep.stop.max_iterations = none.stop.max_iterations = 10;
  none.oracle.policy_store_bytes = 0;
  std::unique_ptr<Learner> x = learner_of(Algorithm::kConvex, problem_of(first), keep);
  std::unique_ptr<Learner> y = learner_of(Algorithm::kConvex, problem_of(first), none);
  run(*x);
  run(*y);
  const int xs = x->oracle().solves(), ys = y->oracle().solves();
  REQUIRE(x->add_examples(more).ok());
  REQUIRE(y->add_examples(more).ok());
  CHECK(x->oracle().solves() == xs);
  CHECK(y->oracle().solves() == ys + static_cast<int>(y->policies().size()));
  REQUIRE(x->policies().size() == y->policies().size());
  for (size_t j = 0; j < x->policies().size(); ++j) {
    for (int k = 0; k < 3; ++k) CHECK(x->policies()[j].mu[k] == Approx(y->policies()[j].mu[k]));
  }
}

TEST_CASE("refined Convex AL ends where learning from scratch ends", "[learn][refine]") {
  // Tiny MDPs run to the exact end: both must answer the closest policy of the combined problem.
  for (uint64_t seed = 1; seed <= 8; ++seed) {
    const Mdp a = random_mdp(4, 3, 3, seed, 0.8);
    const Mdp b = random_mdp(3, 2, 3, seed + 50, 0.8);
    const std::vector<Example> first = {{&a, random_walk(a, 0, 40, seed), "a"}};
    const std::vector<Example> more = {{&b, random_walk(b, 0, 40, seed + 1), "b"}};
    LearnerOptions o;
    o.stop.max_iterations = 5000;
    std::unique_ptr<Learner> refined = learner_of(Algorithm::kConvex, problem_of(first), o);
    run(*refined);
    REQUIRE(refined->result().certified);
    const int before = refined->result().iterations;
    REQUIRE(refined->add_examples(more).ok());
    run(*refined);
    REQUIRE(refined->result().certified);
    std::vector<Example> all = first;
    all.insert(all.end(), more.begin(), more.end());
    std::unique_ptr<Learner> scratch = learner_of(Algorithm::kConvex, problem_of(all), o);
    run(*scratch);
    REQUIRE(scratch->result().certified);
    INFO("seed " << seed << ": first run " << before << ", resumed for "
                 << refined->result().iterations - before << ", scratch "
                 << scratch->result().iterations);
    CHECK(refined->result().distance == Approx(scratch->result().distance).margin(1e-9));
  }
}

TEST_CASE("a rejected refinement changes nothing", "[learn][refine]") {
  const Mdp a = random_mdp(30, 3, 2, 51);
  const Mdp other = random_mdp(30, 3, 4, 52);
  std::unique_ptr<Learner> l =
      learner_of(Algorithm::kConvex, problem_of({{&a, random_walk(a, 0, 30, 1), "a"}}));
  REQUIRE(l->step());
  REQUIRE(l->step());
  const std::vector<double> mu = l->policies()[0].mu;
  Status s = l->add_examples({{&other, random_walk(other, 0, 10, 2), "wrong features"}});
  REQUIRE(!s.ok());
  CHECK(s.error().find("wrong features") != std::string::npos);
  CHECK(l->problem().num_examples() == 1);
  CHECK(l->policies()[0].mu == mu);
  CHECK(l->step());
}
