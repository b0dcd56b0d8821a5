#include <catch2/catch.hpp>

#include "core/learn/learning_problem.h"
#include "core/solve/feature_expectations.h"
#include "core/solve/optimal_policy.h"
#include "tests/core/learn/learn_test_util.h"

using namespace styleirl;
using namespace styleirl::testing;

namespace {

// A 3-state chain 0 -> 1 -> 2 -> 2 with one extra self-loop action in state 0.
Mdp chain(std::vector<std::string> names = {"a", "b"}) {
  MdpBuilder b(std::move(names));
  b.set_gamma(0.5);
  b.add_start_state(0);
  b.add_state();
  b.add_action(1, std::vector<float>{1, 0});
  b.add_action(0, std::vector<float>{0, 1});
  b.add_state();
  b.add_action(2, std::vector<float>{0, 2});
  b.add_state();
  b.add_action(2, std::vector<float>{1, 1});
  Result<Mdp> m = b.build();
  REQUIRE(m.ok());
  return std::move(*m);
}

Trajectory steps(std::vector<Step> s) { return Trajectory{std::move(s)}; }

std::string error_of(std::vector<Example> examples) {
  Result<LearningProblem> p = LearningProblem::create(std::move(examples));
  REQUIRE(!p.ok());
  return p.error();
}

}  // namespace

TEST_CASE("mu_E is the mean of the examples' discounted sums (Eq. 7)", "[learn][problem]") {
  const Mdp m1 = chain({"f0", "f1"});  // the random MDP's default names
  const Mdp m2 = random_mdp(20, 3, 2, 5);
  std::vector<Example> ex = {{&m1, steps({{0, 0}, {1, 0}, {2, 0}}), "one"},
                             {&m2, random_walk(m2, 0, 30, 1), "two"},
                             {&m1, steps({{0, 1}}), "three"}};
  Result<LearningProblem> p = LearningProblem::create(ex);
  REQUIRE(p.ok());
  CHECK(p->num_examples() == 3);
  CHECK(p->mdps().size() == 2);
  CHECK(p->mdp_of(0) == 0);
  CHECK(p->mdp_of(1) == 1);
  CHECK(p->mdp_of(2) == 0);
  // Example 0: (1,0) + 0.5 (0,2) + 0.25 (1,1) = (1.25, 1.25).
  CHECK(p->example_mu(0)[0] == Approx(1.25));
  CHECK(p->example_mu(0)[1] == Approx(1.25));
  const std::vector<double> two = trajectory_feature_sum(m2, ex[1].trajectory.steps);
  for (int k = 0; k < 2; ++k) {
    CHECK(p->mu_expert()[k] == Approx((p->example_mu(0)[k] + two[k] + p->example_mu(2)[k]) / 3));
  }
  // max |Phi| / (1 - gamma) over the MDPs: the chain's is 2 / 0.5.
  double m2_max = 0.0;
  for (float x : m2.features()) m2_max = std::max(m2_max, static_cast<double>(x));
  CHECK(p->mu_scale() == Approx(std::max(4.0, m2_max / (1.0 - m2.gamma()))));
}

TEST_CASE("a policy's mu is Eq. 6 from the first state, or truncated to the example's length",
          "[learn][problem]") {
  const Mdp m = random_mdp(40, 3, 3, 11);
  Result<Solution> sol = solve(m, std::vector<double>{0.3, -0.5, 0.8});
  REQUIRE(sol.ok());
  const Trajectory t = random_walk(m, 7, 12, 3);
  Result<LearningProblem> inf = LearningProblem::create({{&m, t, "x"}});
  Result<LearningProblem> fin =
      LearningProblem::create({{&m, t, "x"}}, HorizonMode::kExampleLength);
  REQUIRE(inf.ok());
  REQUIRE(fin.ok());
  const std::vector<double> exact = policy_feature_expectations(m, sol->policy, 7);
  const std::vector<double> followed =
      trajectory_feature_sum(m, follow(m, sol->policy, 7, 12).steps);
  const std::vector<double> a = inf->policy_mu(0, sol->policy);
  const std::vector<double> b = fin->policy_mu(0, sol->policy);
  for (int k = 0; k < 3; ++k) {
    CHECK(a[k] == Approx(exact[k]).margin(1e-12));
    CHECK(b[k] == Approx(followed[k]).margin(1e-12));
  }
}

TEST_CASE("make_examples turns each trajectory into an example with a source", "[learn][problem]") {
  const Mdp m = chain();
  Demonstrations d{{steps({{0, 1}}), steps({{1, 0}, {2, 0}})}};
  const std::vector<Example> ex = make_examples(m, d, "walk.json");
  REQUIRE(ex.size() == 2);
  CHECK(ex[1].source == "walk.json, trajectory 1");
  CHECK(ex[1].mdp == &m);
  CHECK(ex[1].trajectory == d.trajectories[1]);
}

TEST_CASE("invalid examples are clear errors", "[learn][problem]") {
  const Mdp m = chain();
  SECTION("no examples") { CHECK(error_of({}).find("no examples") != std::string::npos); }
  SECTION("no MDP") {
    CHECK(error_of({{nullptr, steps({{0, 0}}), "src"}}) == "example 0 (src): no MDP");
  }
  SECTION("an empty trajectory") {
    CHECK(error_of({{&m, steps({}), "src"}}) == "example 0 (src): the trajectory has no steps");
  }
  SECTION("a state that does not exist") {
    CHECK(error_of({{&m, steps({{0, 0}}), ""}, {&m, steps({{5, 0}}), "b.json"}}) ==
          "example 1 (b.json): step 0: state 5 does not exist (the MDP has 3 states)");
  }
  SECTION("an action that does not exist") {
    CHECK(error_of({{&m, steps({{1, 1}}), "s"}}) ==
          "example 0 (s): step 0: action 1 does not exist in state 1 (it has 1 actions)");
    CHECK(error_of({{&m, steps({{1, -1}}), "s"}}).find("action -1 does not exist") !=
          std::string::npos);
  }
  SECTION("a step that does not follow") {
    CHECK(error_of({{&m, steps({{0, 0}, {2, 0}}), "s"}}) ==
          "example 0 (s): step 1: state 2 does not follow from step 0 (state 0, action 0 leads "
          "to state 1)");
  }
  SECTION("a different number of features") {
    const Mdp three = random_mdp(5, 2, 3, 1);
    const std::string e = error_of({{&m, steps({{0, 0}}), "a"}, {&three, steps({{0, 0}}), "b"}});
    CHECK(e.find("example 1 (b): its MDP has 3 features, but the first example's has 2") == 0);
  }
  SECTION("differently named features") {
    const Mdp other = chain({"a", "speed"});
    const std::string e = error_of({{&m, steps({{0, 0}}), "a"}, {&other, steps({{0, 0}}), "b"}});
    CHECK(e.find("example 1 (b): feature 1 is named 'speed' in its MDP, but 'b'") == 0);
  }
}

TEST_CASE("a rejected add_examples leaves the problem unchanged", "[learn][problem]") {
  const Mdp m = chain();
  Result<LearningProblem> p = LearningProblem::create({{&m, steps({{0, 1}}), "a"}});
  REQUIRE(p.ok());
  const std::vector<double> before = p->mu_expert();
  Status s = p->add_examples({{&m, steps({{0, 0}}), "ok"}, {&m, steps({{9, 0}}), "bad"}});
  REQUIRE(!s.ok());
  CHECK(s.error().find("example 2 (bad)") == 0);
  CHECK(p->num_examples() == 1);
  CHECK(p->mu_expert() == before);
  REQUIRE(p->add_examples({{&m, steps({{0, 0}}), "ok"}}).ok());
  CHECK(p->num_examples() == 2);
  CHECK(p->mu_expert()[0] == Approx(0.5));  // mean of (0, 1) and (1, 0)
}
