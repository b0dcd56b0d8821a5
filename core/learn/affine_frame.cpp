#include "core/learn/affine_frame.h"

#include <cassert>

namespace styleirl {

namespace {

Eigen::Map<const Eigen::VectorXd> as_vector(std::span<const double> p) {
  return {p.data(), static_cast<Eigen::Index>(p.size())};
}

}  // namespace

AffineFrame::AffineFrame(int ambient_dim, double tolerance)
    : ambient_dim_(ambient_dim),
      tolerance_(tolerance),
      origin_(Eigen::VectorXd::Zero(ambient_dim)),
      basis_(ambient_dim, 0) {
  assert(ambient_dim >= 1 && tolerance >= 0.0);
}

Eigen::VectorXd AffineFrame::offset(std::span<const double> p) const {
  assert(has_origin_ && static_cast<int>(p.size()) == ambient_dim_);
  Eigen::VectorXd r = as_vector(p) - origin_;
  // Twice: classical Gram-Schmidt loses orthogonality once; the second pass restores it.
  for (int pass = 0; pass < 2 && basis_.cols() > 0; ++pass) r -= basis_ * (basis_.transpose() * r);
  return r;
}

bool AffineFrame::add(std::span<const double> p) {
  assert(static_cast<int>(p.size()) == ambient_dim_);
  if (!has_origin_) {
    origin_ = as_vector(p);
    has_origin_ = true;
    return false;
  }
  if (dim() == ambient_dim_) return false;
  const Eigen::VectorXd r = offset(p);
  const double norm = r.norm();
  if (!(norm > tolerance_)) return false;
  basis_.conservativeResize(Eigen::NoChange, basis_.cols() + 1);
  basis_.col(basis_.cols() - 1) = r / norm;
  return true;
}

double AffineFrame::residual(std::span<const double> p) const { return offset(p).norm(); }

Eigen::VectorXd AffineFrame::coordinates(std::span<const double> p) const {
  assert(has_origin_ && static_cast<int>(p.size()) == ambient_dim_);
  return basis_.transpose() * (as_vector(p) - origin_);
}

Eigen::MatrixXd AffineFrame::complement() const {
  const int d = dim();
  if (d == 0) return Eigen::MatrixXd::Identity(ambient_dim_, ambient_dim_);
  // The last K - d columns of Q in B = QR are orthonormal and orthogonal to B's columns.
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(basis_);
  const Eigen::MatrixXd q =
      qr.householderQ() * Eigen::MatrixXd::Identity(ambient_dim_, ambient_dim_);
  return q.rightCols(ambient_dim_ - d);
}

}  // namespace styleirl
