#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "core/learn/convex_learner.h"
#include "core/learn/min_norm_point.h"
#include "tests/core/learn/learn_test_util.h"
#include "tests/core/solve/solver_test_util.h"

using namespace styleirl;
using namespace styleirl::testing;

namespace {

// Every deterministic policy's mu, averaged over the examples (policies enumerated jointly
// over the examples' MDPs when there are several).
std::vector<std::vector<double>> all_policy_mus(const LearningProblem& p) {
  std::vector<std::vector<std::vector<double>>> per_mdp;  // [mdp][policy] -> sum over its examples
  for (size_t m = 0; m < p.mdps().size(); ++m) {
    std::vector<std::vector<double>> mus;
    for_each_policy(*p.mdps()[m], [&](const Policy& policy) {
      std::vector<double> sum(p.num_features(), 0.0);
      for (size_t i = 0; i < p.num_examples(); ++i) {
        if (static_cast<size_t>(p.mdp_of(i)) != m) continue;
        const std::vector<double> mu = p.policy_mu(i, policy);
        for (int k = 0; k < p.num_features(); ++k) sum[k] += mu[k];
      }
      mus.push_back(sum);
    });
    per_mdp.push_back(std::move(mus));
  }
  std::vector<std::vector<double>> out = {std::vector<double>(p.num_features(), 0.0)};
  for (const auto& mus : per_mdp) {
    std::vector<std::vector<double>> next;
    for (const auto& base : out) {
      for (const auto& mu : mus) {
        std::vector<double> s = base;
        for (size_t k = 0; k < s.size(); ++k) s[k] += mu[k];
        next.push_back(s);
      }
    }
    out = std::move(next);
  }
  for (auto& mu : out) {
    for (double& x : mu) x /= static_cast<double>(p.num_examples());
  }
  return out;
}

// The extreme points of Co(points): a point is one when it is not in the hull of the others.
std::vector<std::vector<double>> extreme_points(std::vector<std::vector<double>> points) {
  std::sort(points.begin(), points.end());
  std::vector<std::vector<double>> distinct;
  for (const auto& p : points) {
    if (distinct.empty() || norm_diff(distinct.back(), p) > 1e-12) distinct.push_back(p);
  }
  std::vector<std::vector<double>> out;
  const int k = static_cast<int>(distinct.front().size());
  for (size_t i = 0; i < distinct.size(); ++i) {
    if (distinct.size() == 1) return distinct;
    Eigen::MatrixXd others(k, static_cast<Eigen::Index>(distinct.size() - 1));
    for (size_t j = 0, c = 0; j < distinct.size(); ++j) {
      if (j == i) continue;
      for (int r = 0; r < k; ++r) others(r, static_cast<Eigen::Index>(c)) = distinct[j][r];
      ++c;
    }
    const Eigen::Map<const Eigen::VectorXd> p(distinct[i].data(), k);
    if ((nearest_point_in_hull(others, p).point - p).norm() > 1e-9) out.push_back(distinct[i]);
  }
  return out;
}

double min_distance(const std::vector<std::vector<double>>& points, const std::vector<double>& to) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& p : points) best = std::min(best, norm_diff(p, to));
  return best;
}

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

// One start state whose actions each lead to their own zero-feature absorbing state, so a
// policy's mu is exactly its first action's Phi.
Mdp one_step(const std::vector<std::vector<float>>& phis) {
  const int k = static_cast<int>(phis.front().size());
  MdpBuilder b(k);
  b.set_gamma(0.9);
  b.add_start_state(0);
  b.add_state();
  for (size_t a = 0; a < phis.size(); ++a) b.add_action(static_cast<int64_t>(a) + 1, phis[a]);
  const std::vector<float> zero(k, 0.0f);
  for (size_t a = 0; a < phis.size(); ++a) {
    b.add_state();
    b.add_action(static_cast<int64_t>(a) + 1, zero);
  }
  Result<Mdp> m = b.build();
  REQUIRE(m.ok());
  return std::move(*m);
}

Trajectory take(int action) {
  return Trajectory{{{0, action}, {static_cast<StateId>(action + 1), 0}}};
}

ConvexLearner& as_convex(Learner& l) { return dynamic_cast<ConvexLearner&>(l); }

// Soundness of saturation (Claims 3-4): a saturated facet's plane supports every policy's mu.
void check_saturated_facets_support(const ConvexLearner& l,
                                    const std::vector<std::vector<double>>& all, double tol) {
  for (const ConvexLearner::Facet& f : l.facets()) {
    if (!f.saturated) continue;
    double highest = -std::numeric_limits<double>::infinity();
    for (const auto& mu : all) highest = std::max(highest, dot(f.normal, mu));
    CHECK(highest <= f.offset + tol);
  }
}

}  // namespace

TEST_CASE("Convex AL recovers planted rewards on random MDPs", "[learn][convex]") {
  // The expert follows the optimal policy of a hidden w* for T steps, with T chosen so the
  // truncation (the unrecorded tail of Eq. 6) is below 1e-7 in norm: then mu(w*) is within
  // `bound` of mu_E and Convex AL must find a policy at least that close.
  int al_miss[2] = {0, 0};
  double al_worst[2] = {0.0, 0.0};
  int cases = 0;
  std::ostringstream iterations;
  for (int c = 0; c < 24; ++c) {
    SplitMix64 rng(1000 + static_cast<uint64_t>(c));
    const int64_t states = 50 + static_cast<int64_t>(rng.below(451));
    const int k = 2 + c % 7;
    const Mdp mdp = random_mdp(states, 4 + c % 3, k, 77 + static_cast<uint64_t>(c), 0.9);
    const std::vector<double> w_star = random_unit(rng, k);
    Result<Solution> sol = solve(mdp, w_star);
    REQUIRE(sol.ok());
    const double tail = std::sqrt(static_cast<double>(k)) / (1.0 - 0.9);  // max |Phi| < 1
    const int t = steps_for(0.9, tail, 1e-7);
    const Trajectory expert = follow(mdp, sol->policy, mdp.start_states()[0], t);
    const double bound = 1e-7;
    LearnerOptions o;
    o.initial_weights = random_unit(rng, k);  // not mu_E's direction: the learner must search
    o.stop.max_iterations = 300;
    o.stop.target_distance = bound;
    std::unique_ptr<Learner> convex =
        learner_of(Algorithm::kConvex, problem_of({{&mdp, expert, "planted"}}), o);
    run(*convex);
    INFO("case " << c << ": " << states << " states, K = " << k << ", stop "
                 << to_string(convex->stop_reason()) << " after " << convex->result().iterations);
    CHECK(convex->result().distance <= bound);
    iterations << convex->result().iterations << " ";
    // The AL methods, stopped the way the paper stopped them (20 iterations without progress).
    for (int a = 0; a < 2; ++a) {
      LearnerOptions al = o;
      al.stop.patience = 20;
      std::unique_ptr<Learner> l =
          learner_of(a == 0 ? Algorithm::kProjection : Algorithm::kMaxMargin,
                     problem_of({{&mdp, expert, "planted"}}), al);
      run(*l);
      if (l->result().distance > bound) {
        ++al_miss[a];
        al_worst[a] = std::max(al_worst[a], l->result().distance);
      }
    }
    ++cases;
  }
  WARN("planted rewards, " << cases << " cases: Convex AL iterations " << iterations.str()
                           << "; projection missed " << al_miss[0] << " (worst distance "
                           << al_worst[0] << "), max-margin missed " << al_miss[1] << " (worst "
                           << al_worst[1] << ")");
}

TEST_CASE("Convex AL finds the closest optimal policy that brute force finds", "[learn][convex]") {
  // Tiny MDPs: every deterministic policy enumerated. U's extreme points are the vertices of
  // Co(all policies' mu) (each is the unique optimum of the w's in its normal cone). Run to
  // the algorithm's own end: it must stop by line 13, having found every vertex, and answer
  // the vertex nearest mu_E.
  for (uint64_t seed = 1; seed <= 30; ++seed) {
    const int64_t states = 3 + static_cast<int64_t>(seed % 4);
    const int actions = 2 + static_cast<int>(seed % 2);
    const int k = 2 + static_cast<int>(seed % 3);
    const Mdp mdp = random_mdp(states, actions, k, seed, 0.8);
    // Odd seeds: a random walk (mu_E anywhere); even: two walks from two starts.
    std::vector<Example> ex = {{&mdp, random_walk(mdp, 0, 40, seed), "walk"}};
    if (seed % 2 == 0) ex.push_back({&mdp, random_walk(mdp, 1, 40, seed + 100), "walk 2"});
    LearningProblem problem = problem_of(ex);
    const std::vector<std::vector<double>> all = all_policy_mus(problem);
    const std::vector<std::vector<double>> vertices = extreme_points(all);
    const double target = min_distance(vertices, problem.mu_expert());

    LearnerOptions o;
    o.stop.max_iterations = 10000;
    o.certified_stop = false;  // to the end: every vertex found
    std::unique_ptr<Learner> l = learner_of(Algorithm::kConvex, std::move(problem), o);
    const double tol = 1e-7;
    while (l->step()) check_saturated_facets_support(as_convex(*l), all, tol);
    INFO("seed " << seed << ": " << vertices.size() << " vertices, " << l->result().iterations
                 << " iterations");
    REQUIRE(l->stop_reason() == StopReason::kConverged);
    CHECK(l->result().distance == Approx(target).margin(1e-9));
    // At the end H = Co(U): every vertex of Co(U) was discovered and every facet saturated.
    std::vector<std::vector<double>> found;
    for (const DiscoveredPolicy& p : l->policies()) found.push_back(p.mu);
    for (const auto& v : vertices) CHECK(min_distance(found, v) < 1e-9);
    const ConvexLearner& cl = as_convex(*l);
    for (const ConvexLearner::Facet& f : cl.facets()) CHECK(f.saturated);
    // Termination (the Appendix's finiteness argument): each hull iteration adds a new point
    // of U or saturates a facet that then stays, so there are at most |U| + final facets.
    int hull_iterations = 0;
    for (const LearnerReport& r : l->history()) hull_iterations += r.facets > 0 ? 1 : 0;
    std::set<std::vector<double>> distinct(all.begin(), all.end());
    CHECK(hull_iterations <= static_cast<int>(distinct.size() + cl.facets().size()));
  }
}

TEST_CASE("Convex AL over examples from two MDPs matches brute force", "[learn][convex]") {
  const Mdp a = random_mdp(4, 2, 3, 901, 0.8);
  const Mdp b = random_mdp(3, 3, 3, 902, 0.8);
  LearningProblem problem = problem_of({{&a, random_walk(a, 0, 30, 1), "a"},
                                        {&b, random_walk(b, 0, 30, 2), "b"},
                                        {&a, random_walk(a, 2, 30, 3), "a2"}});
  const std::vector<std::vector<double>> all = all_policy_mus(problem);
  const double target = min_distance(extreme_points(all), problem.mu_expert());
  LearnerOptions o;
  o.stop.max_iterations = 10000;
  o.certified_stop = false;  // to the end: every vertex found
  std::unique_ptr<Learner> l = learner_of(Algorithm::kConvex, std::move(problem), o);
  run(*l);
  REQUIRE(l->stop_reason() == StopReason::kConverged);
  CHECK(l->result().distance == Approx(target).margin(1e-9));
}

TEST_CASE("Convex AL beats the AL methods' single policies when mu_E is not realizable",
          "[learn][convex]") {
  // A random-walk expert is optimal for no reward; on tiny MDPs Convex AL runs to its exact
  // end, so no discovered policy of AL can be closer than its answer.
  for (uint64_t seed = 40; seed < 50; ++seed) {
    const Mdp mdp = random_mdp(5, 3, 3, seed, 0.85);
    const std::vector<Example> ex = {{&mdp, random_walk(mdp, 0, 60, seed), "walk"}};
    LearnerOptions o;
    o.stop.max_iterations = 5000;
    std::unique_ptr<Learner> convex = learner_of(Algorithm::kConvex, problem_of(ex), o);
    run(*convex);
    REQUIRE(convex->result().certified);  // converged or certified
    for (Algorithm algo : {Algorithm::kProjection, Algorithm::kMaxMargin}) {
      std::unique_ptr<Learner> al = learner_of(algo, problem_of(ex), o);
      run(*al);
      CHECK(convex->result().distance <= al->result().distance + 1e-12);
    }
  }
}

TEST_CASE("Convex AL handles degenerate feature expectations", "[learn][convex]") {
  LearnerOptions o;
  o.stop.max_iterations = 200;
  auto learn = [&](const Mdp& mdp, std::vector<Trajectory> ts) {
    std::vector<Example> ex;
    for (Trajectory& t : ts) ex.push_back({&mdp, std::move(t), "x"});
    std::unique_ptr<Learner> l = learner_of(Algorithm::kConvex, problem_of(ex), o);
    run(*l);
    INFO("stop " << to_string(l->stop_reason()) << ": " << l->error());
    CHECK((l->stop_reason() == StopReason::kConverged ||
           l->stop_reason() == StopReason::kTargetReached));
    return l;
  };

  SECTION("K = 1") {
    const Mdp m = one_step({{0.2f}, {0.9f}, {0.5f}});
    // mu_E = (0.2 + 0.9 + 0.9) / 3. The point 0.5 is the optimum of neither w = +1 nor -1,
    // so U = {0.2, 0.9} and the answer is 0.9, though 0.5 is closer.
    auto mid = learn(m, {take(0), take(1), take(1)});
    CHECK(mid->result().mu[0] == Approx(0.9).epsilon(1e-6));
    CHECK(as_convex(*mid).span_dimension() == 1);
    auto low = learn(m, {take(0)});
    CHECK(low->result().distance == 0.0);
  }
  SECTION("K = 2, collinear points: learning on a line") {
    const Mdp m = one_step({{1, 0}, {0, 1}, {0.5f, 0.5f}});
    auto l = learn(m, {take(2), take(1), take(1)});  // mu_E = (1/6, 5/6)
    CHECK(as_convex(*l).span_dimension() == 1);
    CHECK(l->result().mu[1] == Approx(1.0));
  }
  SECTION("mu_E on the hull boundary, and a point only reachable under a tie") {
    // Triangle (0,0), (1,0), (0,1) with (0.5, 0.5) on its long edge; the expert takes that
    // action, so mu_E = (0.5, 0.5) is on the hull. The edge's normal (1,1)/sqrt 2 ties three
    // actions and the tie-break picks (1, 0): (0.5, 0.5) is in no solver's answer.
    const Mdp m = one_step({{0, 0}, {1, 0}, {0, 1}, {0.5f, 0.5f}});
    auto l = learn(m, {take(3)});
    CHECK(l->result().distance == Approx(std::sqrt(0.5)));
    CHECK(as_convex(*l).span_dimension() == 2);
  }
  SECTION("mu_E exactly at a vertex") {
    const Mdp m = one_step({{0, 0}, {1, 0}, {0, 1}});
    auto l = learn(m, {take(1)});
    CHECK(l->result().distance == 0.0);
  }
  SECTION("coplanar points: a cube with its face centers and duplicate corners") {
    std::vector<std::vector<float>> phis;
    for (int i = 0; i < 8; ++i) {
      phis.push_back({static_cast<float>(i & 1), static_cast<float>((i >> 1) & 1),
                      static_cast<float>((i >> 2) & 1)});
    }
    for (int axis = 0; axis < 3; ++axis) {
      for (float side : {0.0f, 1.0f}) {
        std::vector<float> c(3, 0.5f);
        c[axis] = side;
        phis.push_back(c);
      }
    }
    phis.push_back(phis[3]);
    phis.push_back(phis[5]);
    const Mdp m = one_step(phis);
    auto l = learn(m, {take(8), take(8), take(9)});  // mu_E = (1/3, 0.5, 0.5): inside
    CHECK(l->stop_reason() == StopReason::kConverged);
    const ConvexLearner& c = as_convex(*l);
    REQUIRE(c.hull() != nullptr);
    CHECK(c.hull()->num_facets() == 6);  // merged squares, not triangles
    // The nearest corner: (0, 0 or 1, 0 or 1) at distance sqrt(1/9 + 1/4 + 1/4).
    CHECK(l->result().distance == Approx(std::sqrt(1.0 / 9 + 0.5)));
  }
  SECTION("a constant feature: the policies span fewer than K dimensions") {
    Mdp base = random_mdp(5, 3, 3, 77, 0.8);
    MdpBuilder b(3);
    b.set_gamma(0.8);
    b.add_start_state(0);
    for (StateId s = 0; s < base.num_states(); ++s) {
      b.add_state();
      for (int a = 0; a < base.num_actions(s); ++a) {
        const EdgeId e = base.first_edge(s) + static_cast<EdgeId>(a);
        std::vector<float> phi(base.phi(e).begin(), base.phi(e).end());
        phi[1] = 0.25f;  // constant
        b.add_action(base.next(e), phi);
      }
    }
    Result<Mdp> m = b.build();
    REQUIRE(m.ok());
    LearningProblem p = problem_of({{&*m, random_walk(*m, 0, 40, 5), "walk"}});
    const double target = min_distance(extreme_points(all_policy_mus(p)), p.mu_expert());
    LearnerOptions big = o;
    big.stop.max_iterations = 5000;
    std::unique_ptr<Learner> l = learner_of(Algorithm::kConvex, std::move(p), big);
    run(*l);
    REQUIRE(l->result().certified);  // converged or certified
    CHECK(as_convex(*l).span_dimension() <= 2);
    CHECK(l->result().distance == Approx(target).margin(1e-9));
  }
  SECTION("linearly dependent features") {
    // Features in multiples of 1/8, so the third is exactly 0.5 x - y, also in float.
    Mdp base = random_mdp(4, 3, 3, 78, 0.8, /*quantize=*/8);
    MdpBuilder b(3);
    b.set_gamma(0.8);
    b.add_start_state(0);
    for (StateId s = 0; s < base.num_states(); ++s) {
      b.add_state();
      for (int a = 0; a < base.num_actions(s); ++a) {
        const EdgeId e = base.first_edge(s) + static_cast<EdgeId>(a);
        const float x = base.phi(e)[0], y = base.phi(e)[1];
        b.add_action(base.next(e), std::vector<float>{x, y, 0.5f * x - y});
      }
    }
    Result<Mdp> m = b.build();
    REQUIRE(m.ok());
    LearningProblem p = problem_of({{&*m, random_walk(*m, 0, 40, 6), "walk"}});
    const double target = min_distance(extreme_points(all_policy_mus(p)), p.mu_expert());
    LearnerOptions big = o;
    big.stop.max_iterations = 5000;
    std::unique_ptr<Learner> l = learner_of(Algorithm::kConvex, std::move(p), big);
    run(*l);
    REQUIRE(l->result().certified);  // converged or certified
    CHECK(as_convex(*l).span_dimension() == 2);
    CHECK(l->result().distance == Approx(target).margin(1e-9));
  }
  SECTION("a single-action MDP: one policy, one point") {
    const Mdp m = random_mdp(10, 1, 4, 3);
    auto l = learn(m, {random_walk(m, 0, 20, 1)});
    CHECK(as_convex(*l).span_dimension() == 0);
    // The first solve, one AL step (it repeats the point) and the 2K probes.
    CHECK(l->result().iterations <= 2 + 2 * 4);
  }
  SECTION("duplicate actions") {
    const Mdp m = one_step({{1, 0}, {1, 0}, {0, 1}, {0, 1}, {0.2f, 0.2f}});
    auto l = learn(m, {take(0), take(2)});  // mu_E = (0.5, 0.5); (0.2, 0.2) is nearest
    CHECK(l->result().distance == Approx(std::sqrt(0.18)).epsilon(1e-6));
  }
}

TEST_CASE("Convex AL reports hull sizes in its hull phase only", "[learn][convex]") {
  const Mdp m = random_mdp(80, 4, 4, 5);
  LearnerOptions o;
  o.stop.max_iterations = 40;
  std::unique_ptr<Learner> l =
      learner_of(Algorithm::kConvex, problem_of({{&m, random_walk(m, 0, 100, 9), "w"}}), o);
  run(*l);
  bool saw_hull = false;
  for (const LearnerReport& r : l->history()) {
    INFO("iteration " << r.iteration << " phase " << r.phase);
    if (r.phase == "initial" || r.phase == "al" || r.phase == "probe") {
      CHECK(r.facets == 0);
    } else {
      CHECK((r.phase == "outside" || r.phase == "inside"));
      CHECK(r.facets > 0);
      CHECK(r.open_facets >= 1);
      CHECK(r.open_facets <= r.facets);
      saw_hull = true;
    }
  }
  CHECK(saw_hull);
}

TEST_CASE("Convex AL's facet table follows the hull through every insertion", "[learn][convex]") {
  // The table is kept from the hull's change log, never by rescanning; after each iteration its
  // facets must be exactly the hull's (by vertex sets), and each saturated one must support all
  // the points found.
  for (int k : {3, 5, 7}) {
    const Mdp m = random_mdp(300, 5, k, 60 + static_cast<uint64_t>(k));
    LearnerOptions o;
    o.stop.max_iterations = 60;
    std::unique_ptr<Learner> l =
        learner_of(Algorithm::kConvex, problem_of({{&m, random_walk(m, 0, 150, 3), "w"}}), o);
    ConvexLearner& c = as_convex(*l);
    int checked = 0;
    while (l->step()) {
      if (!c.hull()) continue;
      std::multiset<std::vector<size_t>> table, scan;
      for (const ConvexLearner::Facet& f : c.facets()) {
        std::vector<size_t> v = f.policies;
        std::sort(v.begin(), v.end());
        table.insert(v);
        for (const DiscoveredPolicy& p : l->policies()) {
          if (f.saturated) CHECK(dot(f.normal, p.mu) <= f.offset + 1e-7);
        }
      }
      std::vector<int> labels;
      c.hull()->for_each_facet([&](const FeatureHull::FacetView& v) {
        c.hull()->vertex_labels(v, labels);
        std::vector<size_t> ps;
        for (int label : labels) ps.push_back(c.point_policy(label));
        std::sort(ps.begin(), ps.end());
        scan.insert(ps);
      });
      INFO("K = " << k << ", iteration " << l->last().iteration);
      REQUIRE(table == scan);
      CHECK(static_cast<int64_t>(table.size()) == c.hull()->num_facets());
      ++checked;
    }
    CHECK(checked > 10);
  }
}

TEST_CASE("the certificate's comparisons (Claims 3 and 4) go the way the proof needs",
          "[learn][convex]") {
  // Claim 4, inside: the nearest open facet farther than t proves the answer; nearer does not
  // (the printed line 13 has this comparison flipped).
  CHECK(certifies_best(false, -5.0, 2.0, 1.0, 0.0));
  CHECK_FALSE(certifies_best(false, -5.0, 0.5, 1.0, 0.0));
  CHECK_FALSE(certifies_best(false, -5.0, 1.0, 1.0, 1e-9));  // at the bound: not yet
  // Claim 3, outside: every open facet's plane at more than t below mu_E.
  CHECK(certifies_best(true, -2.0, -1.0, 1.0, 0.0));
  CHECK_FALSE(certifies_best(true, -0.5, -1.0, 1.0, 0.0));
  CHECK_FALSE(certifies_best(true, 0.3, -1.0, 1.0, 0.0));
}

TEST_CASE("Convex AL's certified stop answers what brute force does, in fewer iterations",
          "[learn][convex]") {
  // As the brute-force test above, but stopping at the certificate: the same answer, and
  // result().certified. Long random walks put mu_E inside the hull (Claim 4); walks of two
  // steps leave it near the origin, outside the hull of the infinite-horizon mu (Claim 3).
  int by_claim[5] = {0, 0, 0, 0, 0};
  int fewer = 0;
  for (uint64_t seed = 1; seed <= 40; ++seed) {
    const int64_t states = 3 + static_cast<int64_t>(seed % 4);
    const int actions = 2 + static_cast<int>(seed % 2);
    const int k = 2 + static_cast<int>(seed % 3);
    const Mdp mdp = random_mdp(states, actions, k, seed, 0.8);
    const int steps = seed % 4 == 0 ? 2 : 40;
    std::vector<Example> ex = {{&mdp, random_walk(mdp, 0, steps, seed), "walk"}};
    if (seed % 2 == 0) ex.push_back({&mdp, random_walk(mdp, 1, steps, seed + 100), "walk 2"});
    LearningProblem problem = problem_of(ex);
    const std::vector<std::vector<double>> all = all_policy_mus(problem);
    const double target = min_distance(extreme_points(all), problem.mu_expert());

    LearnerOptions o;
    o.stop.max_iterations = 10000;
    std::unique_ptr<Learner> certified = learner_of(Algorithm::kConvex, problem, o);
    run(*certified);
    o.certified_stop = false;
    std::unique_ptr<Learner> exhaustive = learner_of(Algorithm::kConvex, std::move(problem), o);
    run(*exhaustive);
    INFO("seed " << seed << ": " << certified->result().iterations << " against "
                 << exhaustive->result().iterations << " iterations");
    const StopReason stop = certified->stop_reason();
    REQUIRE((stop == StopReason::kCertified || stop == StopReason::kConverged));
    CHECK(certified->result().distance == Approx(target).margin(1e-9));
    CHECK(certified->result().certified);
    CHECK(exhaustive->result().certified);
    by_claim[as_convex(*certified).certifying_claim()]++;
    fewer += certified->result().iterations < exhaustive->result().iterations;
  }
  CHECK(by_claim[4] >= 5);  // mu_E inside: Claim 4 fired
  CHECK(by_claim[3] >= 2);  // mu_E outside: Claim 3 fired
  CHECK(fewer >= 10);
}

TEST_CASE("certified is false where the proof does not hold", "[learn][convex]") {
  const Mdp mdp = random_mdp(5, 3, 3, 77, 0.8);
  std::vector<Example> ex = {{&mdp, random_walk(mdp, 0, 40, 77), "walk"}};
  LearnerOptions o;
  o.stop.max_iterations = 10000;
  SECTION("--horizon example: mu(w) does not maximise w . mu") {
    std::unique_ptr<Learner> l =
        learner_of(Algorithm::kConvex, problem_of(ex, HorizonMode::kExampleLength), o);
    run(*l);
    CHECK_FALSE(l->result().certified);
  }
  SECTION("a limit") {
    o.stop.max_iterations = 2;
    std::unique_ptr<Learner> l = learner_of(Algorithm::kConvex, problem_of(ex), o);
    run(*l);
    CHECK(l->stop_reason() == StopReason::kMaxIterations);
    CHECK_FALSE(l->result().certified);
  }
  SECTION("the AL methods never certify") {
    std::unique_ptr<Learner> l = learner_of(Algorithm::kProjection, problem_of(ex), o);
    run(*l);
    CHECK_FALSE(l->result().certified);
  }
  SECTION("after refinement, until the bound holds again") {
    std::unique_ptr<Learner> l = learner_of(Algorithm::kConvex, problem_of(ex), o);
    run(*l);
    REQUIRE(l->result().certified);
    REQUIRE(l->add_examples({{&mdp, random_walk(mdp, 2, 40, 78), "more"}}).ok());
    CHECK_FALSE(l->result().certified);
    run(*l);
    CHECK(l->result().certified);
  }
}

TEST_CASE("Convex AL stops before a hull step past the facet limit, with its best answer",
          "[learn][convex]") {
  const Mdp mdp = random_mdp(400, 4, 5, 91, 0.9);
  const std::vector<Example> ex = {{&mdp, random_walk(mdp, 0, 200, 91), "walk"}};
  LearnerOptions o;
  o.stop.max_iterations = 5000;
  o.max_hull_facets = 60;
  std::unique_ptr<Learner> l = learner_of(Algorithm::kConvex, problem_of(ex), o);
  run(*l);
  REQUIRE(l->stop_reason() == StopReason::kHullLimit);
  CHECK(to_string(l->stop_reason()) == "hull_limit");
  CHECK_FALSE(l->result().certified);
  const ConvexLearner& c = as_convex(*l);
  // The step that crossed the limit was the last one started.
  CHECK(c.hull()->num_facets() > 60);
  int64_t before_last = 0;
  for (size_t i = 0; i + 1 < l->history().size(); ++i) before_last = l->history()[i].facets;
  CHECK(before_last <= 60);
  double best = std::numeric_limits<double>::infinity();
  for (const DiscoveredPolicy& p : l->policies()) best = std::min(best, p.distance);
  CHECK(l->result().distance == best);
}

TEST_CASE("the rule of --algo auto: Convex AL up to kConvexMaxFeatures, projection beyond",
          "[learn]") {
  CHECK(recommended_algorithm(3).algorithm == Algorithm::kConvex);
  CHECK(recommended_algorithm(kConvexMaxFeatures).algorithm == Algorithm::kConvex);
  const AlgorithmChoice big = recommended_algorithm(64);
  CHECK(big.algorithm == Algorithm::kProjection);
  CHECK(big.why.find("64 features") != std::string::npos);
}
