#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <limits>

#include "core/learn/min_norm_point.h"
#include "core/mdp/random_mdp.h"

using namespace styleirl;

namespace {

// Brute force: the min-norm point of Co(P) is the affine minimizer of some affinely independent
// subset whose affine weights are all >= 0. Try every subset of at most d + 1 points, solving
// the KKT system of min ||P_S a||^2 s.t. sum a = 1 directly, and keep the best feasible one.
double brute_force_min_norm(const Eigen::MatrixXd& p) {
  const int d = static_cast<int>(p.rows());
  const int m = static_cast<int>(p.cols());
  double best = std::numeric_limits<double>::infinity();
  for (uint32_t mask = 1; mask < (1u << m); ++mask) {
    std::vector<int> s;
    for (int i = 0; i < m; ++i) {
      if (mask & (1u << i)) s.push_back(i);
    }
    const int r = static_cast<int>(s.size());
    if (r > d + 1) continue;
    Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(r + 1, r + 1);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(r + 1);
    for (int i = 0; i < r; ++i) {
      for (int j = 0; j < r; ++j) kkt(i, j) = 2.0 * p.col(s[i]).dot(p.col(s[j]));
      kkt(i, r) = 1.0;
      kkt(r, i) = 1.0;
    }
    rhs(r) = 1.0;
    Eigen::FullPivLU<Eigen::MatrixXd> lu(kkt);
    if (!lu.isInvertible()) continue;  // affinely dependent: covered by a smaller subset
    const Eigen::VectorXd a = lu.solve(rhs).head(r);
    if (a.minCoeff() < -1e-12) continue;
    Eigen::VectorXd x = Eigen::VectorXd::Zero(d);
    for (int i = 0; i < r; ++i) x += a(i) * p.col(s[i]);
    best = std::min(best, x.norm());
  }
  return best;
}

Eigen::MatrixXd random_points(SplitMix64& rng, int d, int m, double shift) {
  Eigen::MatrixXd p(d, m);
  for (int j = 0; j < m; ++j) {
    for (int i = 0; i < d; ++i) p(i, j) = 2.0 * rng.uniform() - 1.0 + shift;
  }
  return p;
}

// Checks the result's contract: convex weights that reproduce the point, and optimality by
// the certificate min_j p_j . x >= x . x (no point of the hull is on the origin's side).
void check_contract(const Eigen::MatrixXd& p, const MinNormPointResult& r) {
  CHECK(r.converged);
  CHECK(r.weights.minCoeff() >= 0.0);
  CHECK(r.weights.sum() == Approx(1.0).margin(1e-12));
  CHECK((p * r.weights - r.point).norm() < 1e-10);
  const double scale = p.colwise().squaredNorm().maxCoeff();
  CHECK((p.transpose() * r.point).minCoeff() >= r.point.squaredNorm() - 1e-9 * scale);
}

}  // namespace

TEST_CASE("min_norm_point equals brute force over all faces", "[learn][min_norm_point]") {
  SplitMix64 rng(42);
  for (int trial = 0; trial < 300; ++trial) {
    const int d = 1 + trial % 5;
    const int m = 1 + static_cast<int>(rng.below(9));
    // Shifted clouds usually miss the origin; centered ones often contain it.
    const double shift = trial % 3 == 0 ? 0.0 : 1.5 * rng.uniform();
    const Eigen::MatrixXd p = random_points(rng, d, m, shift);
    INFO("trial " << trial << " d " << d << " m " << m);
    const MinNormPointResult r = min_norm_point(p);
    check_contract(p, r);
    CHECK(r.point.norm() == Approx(brute_force_min_norm(p)).margin(1e-9));
  }
}

TEST_CASE("min_norm_point handles degenerate point sets", "[learn][min_norm_point]") {
  SECTION("a single point") {
    Eigen::MatrixXd p(3, 1);
    p << 1, 2, 3;
    const MinNormPointResult r = min_norm_point(p);
    CHECK(r.point.isApprox(p.col(0)));
    CHECK(r.weights(0) == 1.0);
  }
  SECTION("duplicates and collinear points") {
    Eigen::MatrixXd p(2, 5);
    p << 1, 1, 2, 3, 3,  //
        1, 1, 2, 3, 3;
    const MinNormPointResult r = min_norm_point(p);
    check_contract(p, r);
    CHECK(r.point.norm() == Approx(std::sqrt(2.0)));
  }
  SECTION("the origin inside the hull") {
    Eigen::MatrixXd p(2, 4);
    p << -1, 1, 1, -1,  //
        -1, -1, 1, 1;
    const MinNormPointResult r = min_norm_point(p);
    check_contract(p, r);
    CHECK(r.point.norm() < 1e-9);
  }
  SECTION("the origin on an edge") {
    Eigen::MatrixXd p(2, 3);
    p << -1, 1, 0,  //
        0, 0, 1;
    const MinNormPointResult r = min_norm_point(p);
    check_contract(p, r);
    CHECK(r.point.norm() < 1e-9);
  }
  SECTION("coplanar points in 3-D, nearest point inside a face") {
    Eigen::MatrixXd p(3, 6);
    p << 0, 1, 0, 1, 0.5, 0.2,  //
        0, 0, 1, 1, 0.5, 0.7,   //
        2, 2, 2, 2, 2, 2;
    const MinNormPointResult r = min_norm_point(p.colwise() - Eigen::Vector3d(0.3, 0.4, 0.0));
    CHECK(r.point.norm() == Approx(2.0));
  }
  SECTION("nearly affinely dependent points") {
    Eigen::MatrixXd p(3, 4);
    p << 1, 1, 1, 1,  //
        -1, 1, 0, 0,  //
        0, 0, 1e-9, -1e-9;
    const MinNormPointResult r = min_norm_point(p);
    check_contract(p, r);
    CHECK(r.point.norm() == Approx(1.0).margin(1e-12));
  }
}

TEST_CASE("nearest_point_in_hull is the min-norm point of the shifted points",
          "[learn][min_norm_point]") {
  Eigen::MatrixXd simplex(3, 3);  // a triangle in the z = 0 plane
  simplex << 0, 1, 0,             //
      0, 0, 1,                    //
      0, 0, 0;
  const MinNormPointResult above = nearest_point_in_hull(simplex, Eigen::Vector3d(0.2, 0.2, 1.0));
  CHECK((above.point - Eigen::Vector3d(0.2, 0.2, 0.0)).norm() < 1e-12);
  const MinNormPointResult beyond = nearest_point_in_hull(simplex, Eigen::Vector3d(1.0, 1.0, 0.0));
  CHECK((beyond.point - Eigen::Vector3d(0.5, 0.5, 0.0)).norm() < 1e-12);
  const MinNormPointResult corner = nearest_point_in_hull(simplex, Eigen::Vector3d(-1, -2, 3));
  CHECK(corner.point.norm() < 1e-12);
}
