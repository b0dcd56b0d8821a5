#include "core/motion/base/two_bone_ik.h"

#include <algorithm>
#include <cmath>

namespace styleirl {

TwoBoneSolution solve_two_bone(const Eigen::Vector3d& hip, const Eigen::Vector3d& target, double l1,
                               double l2, const Eigen::Vector3d& pole) {
  TwoBoneSolution s;
  Eigen::Vector3d d = target - hip;
  const double distance = d.norm();
  const double reach =
      std::clamp(distance, std::abs(l1 - l2) + 1e-6, kMaxReachFraction * (l1 + l2));
  s.reached = std::abs(distance - reach) <= 1e-9;
  if (distance < 1e-12) d = -Eigen::Vector3d::UnitY();  // on the hip: any direction will do
  d = d.normalized() * reach;
  const Eigen::Vector3d u = d.normalized();
  Eigen::Vector3d w = pole - pole.dot(u) * u;
  if (w.norm() < 1e-9) w = Eigen::Vector3d::UnitZ() - u.z() * u;
  if (w.norm() < 1e-9) w = u.unitOrthogonal();
  w.normalize();
  const double cos_a =
      std::clamp((l1 * l1 + reach * reach - l2 * l2) / (2 * l1 * reach), -1.0, 1.0);
  const double a = std::acos(cos_a);
  s.axis = u;
  s.pole = w;
  s.upper_dir = std::cos(a) * u + std::sin(a) * w;
  s.knee = hip + l1 * s.upper_dir;
  s.end = hip + d;
  return s;
}

LegChain leg_chain(const Skeleton& skeleton, int foot, int leg_top) {
  LegChain c;
  if (foot <= 0 || leg_top < 0 || foot >= skeleton.num_joints()) return c;
  const int knee = skeleton.parents[foot];
  if (knee <= 0 || knee == leg_top) return c;
  for (int j = skeleton.parents[knee]; j >= 0; j = skeleton.parents[j]) {
    if (j == leg_top) {
      c.hip = leg_top;
      c.knee = knee;
      c.ankle = foot;
      return c;
    }
  }
  return c;
}

namespace {

// An orthonormal frame (columns) from a first direction and a second one in its plane; the
// second falls back to `fallback` when the two are parallel.
Eigen::Matrix3d triangle_frame(const Eigen::Vector3d& first, const Eigen::Vector3d& second,
                               const Eigen::Vector3d& fallback) {
  const Eigen::Vector3d e1 = first.normalized();
  Eigen::Vector3d e2 = second - second.dot(e1) * e1;
  if (e2.norm() < 1e-9 * std::max(1.0, second.norm())) e2 = fallback - fallback.dot(e1) * e1;
  if (e2.norm() < 1e-12) e2 = e1.unitOrthogonal();
  e2.normalize();
  Eigen::Matrix3d m;
  m.col(0) = e1;
  m.col(1) = e2;
  m.col(2) = e1.cross(e2);
  return m;
}

}  // namespace

bool apply_leg_ik(const Skeleton& skeleton, const LegChain& chain,
                  std::span<Eigen::Quaterniond> local, std::span<const Eigen::Vector3d> pos,
                  std::span<const Eigen::Quaterniond> world, const Eigen::Vector3d& target,
                  const Eigen::Vector3d& fallback_pole) {
  assert(chain.hip > 0 && chain.knee > 0 && chain.ankle > 0);
  const Eigen::Vector3d& h = pos[chain.hip];
  const Eigen::Vector3d& k = pos[chain.knee];
  const Eigen::Vector3d& a = pos[chain.ankle];
  const double l1 = (k - h).norm(), l2 = (a - k).norm();
  if (l1 < 1e-9 || l2 < 1e-9) return false;
  // Where the knee points now, off its own hip-ankle line (the knee's plane is kept), leaning a
  // little toward the character's forward so a straight leg bends the right way. Measured off
  // the hip-target line instead, a pin ahead of a nearly straight leg would flip the knee back.
  const Eigen::Vector3d line = (a - h).normalized();
  const Eigen::Vector3d pole =
      (k - h) - (k - h).dot(line) * line + 0.05 * l1 * fallback_pole.normalized();
  const TwoBoneSolution s = solve_two_bone(h, target, l1, l2, pole);
  // Hip: the rigid turn taking the current triangle (hip->knee, hip->ankle) onto the solved one.
  const Eigen::Matrix3d from = triangle_frame(k - h, a - h, fallback_pole);
  const Eigen::Matrix3d to = triangle_frame(s.knee - h, s.end - h, fallback_pole);
  const Eigen::Quaterniond r1 =
      Eigen::Quaterniond(Eigen::Matrix3d(to * from.transpose())).normalized();
  // Knee: the hinge turn, in the solved plane, taking the turned shin onto the target.
  const Eigen::Quaterniond r2 =
      Eigen::Quaterniond::FromTwoVectors(r1 * (a - k), s.end - s.knee).normalized();
  const std::vector<int>& parents = skeleton.parents;
  const Eigen::Quaterniond& hip_parent = world[parents[chain.hip]];
  const Eigen::Quaterniond& knee_parent = world[parents[chain.knee]];
  local[chain.hip] = (hip_parent.conjugate() * r1 * world[chain.hip]).normalized();
  // The knee's parent turns with r1, so its local rotation takes r1^-1 r2 r1.
  const Eigen::Quaterniond knee_world = r2 * r1 * world[chain.knee];
  local[chain.knee] = (knee_parent.conjugate() * r1.conjugate() * knee_world).normalized();
  local[chain.ankle] = (knee_world.conjugate() * world[chain.ankle]).normalized();
  return s.reached;
}

}  // namespace styleirl
