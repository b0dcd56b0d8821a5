#pragma once
// Small math the motion code shares: the smoothstep ease and rotations about the up axis (+Y,
// as normalize.h leaves every take).

#include <algorithm>

#include <Eigen/Geometry>

namespace styleirl {

// 3x^2 - 2x^3 on x clamped to [0, 1]: 0 and 1 at the ends with zero slope there (C1 blends).
inline double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3 - 2 * x);
}

// The rotation by angle radians about +Y (positive turns +Z toward +X, to the left).
inline Eigen::Quaterniond yaw_rotation(double angle) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY()));
}

}  // namespace styleirl
