#include "core/motion/graph/take_analysis.h"

#include <cmath>
#include <limits>

#include "core/motion/base/forward_kinematics.h"

namespace styleirl {

TakeAnalysis analyze_take(const Motion& m, const AnalysisParams& params) {
  TakeAnalysis a;
  a.roles = find_joint_roles(m.skeleton);
  a.root = extract_root_motion(m, a.roles, params.root);
  a.contacts = detect_foot_contacts(m, a.roles, params.contacts);
  const int n = m.num_frames;
  const size_t J = static_cast<size_t>(m.num_joints());
  std::vector<Eigen::Vector3d> pos(J);
  std::vector<Eigen::Quaterniond> rot(J);
  std::vector<Eigen::Quaterniond> head_rot;
  a.pelvis_height.resize(n);
  const int head = a.roles.head;
  Eigen::Vector3d head_forward = Eigen::Vector3d::Zero();
  for (int f = 0; f < n; ++f) {
    frame_pose(m, f, pos, rot);
    a.pelvis_height[f] =
        a.roles.has_legs() ? 0.5 * (pos[a.roles.left_leg_top].y() + pos[a.roles.right_leg_top].y())
                           : pos[0].y();
    if (head >= 0) {
      head_rot.push_back(rot[head]);
      const double t = a.root.raw_heading[f];
      head_forward += rot[head].conjugate() * Eigen::Vector3d(std::sin(t), 0, std::cos(t));
    }
  }
  // In the rest pose (a T-pose or bind pose) the head faces where the body faces: that gives
  // the head's forward axis directly, a held head turn included. The take's average stands
  // in when the rest pose lacks legs or feet.
  if (head >= 0 && a.roles.has_legs() && a.roles.has_feet()) {
    std::vector<Eigen::Vector3d> rest(J);
    std::vector<Eigen::Quaterniond> rest_rot(J);
    ForwardKinematicsJob job;
    job.skeleton = &m.skeleton;
    job.local_rotations = m.skeleton.rest_rotations;
    job.root_position = Eigen::Vector3d::Zero();
    job.positions = rest;
    job.world_rotations = rest_rot;
    job.run();
    const Eigen::Vector3d across = rest[a.roles.left_leg_top] - rest[a.roles.right_leg_top];
    const Eigen::Vector3d up = 0.5 * (rest[a.roles.left_leg_top] + rest[a.roles.right_leg_top]) -
                               0.5 * (rest[a.roles.left_foot] + rest[a.roles.right_foot]);
    const Eigen::Vector3d forward = across.cross(up);
    // Only a standing rest pose will do: legs across, head above the hips, feet below (some
    // rigs' zero pose folds the legs up, cmu_iclone's CC skeleton for one).
    const Eigen::Vector3d hips = 0.5 * (rest[a.roles.left_leg_top] + rest[a.roles.right_leg_top]);
    const bool standing = std::abs(across.normalized().dot(up.normalized())) < 0.5 &&
                          (rest[head] - hips).normalized().dot(up.normalized()) > 0.8;
    if (forward.norm() > 1e-9 && standing) {
      head_forward = rest_rot[head].conjugate() * forward.normalized();
    }
  }
  a.head_heading.assign(n, std::numeric_limits<double>::quiet_NaN());
  if (head >= 0 && head_forward.norm() > 1e-9) {
    head_forward.normalize();
    double previous = 0;
    for (int f = 0; f < n; ++f) {
      const Eigen::Vector3d d = head_rot[f] * head_forward;
      double t = std::hypot(d.x(), d.z()) > 1e-9 ? std::atan2(d.x(), d.z()) : previous;
      if (f > 0) t = previous + wrap_angle(t - previous);
      a.head_heading[f] = t;
      previous = t;
    }
  }
  return a;
}

}  // namespace styleirl
