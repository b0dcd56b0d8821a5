#include "core/motion/base/root_motion.h"

#include <cmath>
#include <numbers>

#include "core/motion/base/forward_kinematics.h"

namespace styleirl {

double wrap_angle(double a) {
  constexpr double kPi = std::numbers::pi;
  a = std::fmod(a + kPi, 2 * kPi);
  if (a <= 0) a += 2 * kPi;
  return a - kPi;
}

Eigen::Vector2d to_facing_frame(const Eigen::Vector2d& v, double theta) {
  // Facing f = (sin t, cos t) in (x, z); left l = (cos t, -sin t).
  const double s = std::sin(theta), c = std::cos(theta);
  return {v.x() * c - v.y() * s, v.x() * s + v.y() * c};
}

Eigen::Vector3d body_forward(const Motion& m, const JointRoles& roles,
                             std::span<const Eigen::Vector3d> pos,
                             std::span<const Eigen::Quaterniond> rot) {
  if (!roles.has_legs()) {
    return rot[0] * (m.skeleton.rest_rotations[0].conjugate() * Eigen::Vector3d::UnitZ());
  }
  Eigen::Vector3d across = (pos[roles.left_leg_top] - pos[roles.right_leg_top]).normalized();
  if (roles.has_arms()) {
    // Pelvis and shoulders counter-rotate in a stride: their mean axis swings much less.
    across += (pos[roles.left_arm_top] - pos[roles.right_arm_top]).normalized();
  }
  return across.cross(Eigen::Vector3d::UnitY());
}

RootMotion extract_root_motion(const Motion& m, const JointRoles& roles,
                               const RootMotionParams& params) {
  RootMotion r;
  r.fps = m.fps;
  const int n = m.num_frames;
  const size_t J = static_cast<size_t>(m.num_joints());
  r.ground.resize(n);
  r.raw_heading.resize(n);
  std::vector<Eigen::Vector3d> pos(J);
  std::vector<Eigen::Quaterniond> rot(J);
  double previous = 0;
  for (int f = 0; f < n; ++f) {
    frame_pose(m, f, pos, rot);
    r.ground[f] = {pos[0].x(), pos[0].z()};
    const Eigen::Vector3d forward = body_forward(m, roles, pos, rot);
    double theta = std::hypot(forward.x(), forward.z()) > 1e-12
                       ? std::atan2(forward.x(), forward.z())
                       : previous;
    if (f > 0) theta = previous + wrap_angle(theta - previous);
    r.raw_heading[f] = theta;
    previous = theta;
  }
  // Centred moving average of the unwrapped heading, the window shrinking at the ends so it
  // stays centred (a turn at the very end of a take is kept whole).
  const int half = static_cast<int>(std::lround(0.5 * params.heading_window_s * m.fps));
  r.heading.resize(n);
  std::vector<double> prefix(n + 1, 0.0);
  for (int f = 0; f < n; ++f) prefix[f + 1] = prefix[f] + r.raw_heading[f];
  for (int f = 0; f < n; ++f) {
    const int h = std::min({half, f, n - 1 - f});
    r.heading[f] = (prefix[f + h + 1] - prefix[f - h]) / (2 * h + 1);
  }
  return r;
}

Displacement displacement(const RootMotion& root, int first, int last) {
  Displacement d;
  const Eigen::Vector2d local =
      to_facing_frame(root.ground[last] - root.ground[first], root.heading[first]);
  d.dx = local.x();
  d.dz = local.y();
  d.dtheta = root.heading[last] - root.heading[first];
  return d;
}

double ground_distance(const RootMotion& root, int first, int last) {
  return (root.ground[last] - root.ground[first]).norm();
}

}  // namespace styleirl
