#include "core/motion/playback/transition.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/motion/base/forward_kinematics.h"
#include "core/motion/base/motion_math.h"
#include "core/motion/base/root_motion.h"

namespace styleirl {

namespace {}  // namespace

Status TransitionParams::validate() const {
  if (!std::isfinite(blend_s) || blend_s < 0) {
    return Error{"the transition blend time must be 0 s or more, not " + std::to_string(blend_s)};
  }
  return {};
}

GroundPlacement frame_placement(const Motion& m, const JointRoles& roles, int frame) {
  const size_t J = static_cast<size_t>(m.num_joints());
  std::vector<Eigen::Vector3d> pos(J);
  std::vector<Eigen::Quaterniond> rot(J);
  frame_pose(m, frame, pos, rot);
  GroundPlacement p;
  p.ground = {pos[0].x(), pos[0].z()};
  const Eigen::Vector3d forward = body_forward(m, roles, pos, rot);
  p.heading =
      std::hypot(forward.x(), forward.z()) > 1e-12 ? std::atan2(forward.x(), forward.z()) : 0.0;
  return p;
}

double place_clip(Motion& clip, const JointRoles& roles, const GroundPlacement& at) {
  const GroundPlacement from = frame_placement(clip, roles, 0);
  const double angle = wrap_angle(at.heading - from.heading);
  const Eigen::Quaterniond turn = yaw_rotation(angle);
  const Eigen::Vector3d pivot(from.ground.x(), 0, from.ground.y());
  const Eigen::Vector3d dest(at.ground.x(), 0, at.ground.y());
  for (int f = 0; f < clip.num_frames; ++f) {
    Eigen::Vector3d& r = clip.root_translations[f];
    r = dest + turn * (r - pivot);
    clip.frame_rotations(f)[0] = (turn * clip.frame_rotations(f)[0]).normalized();
  }
  return angle;
}

Status check_compatible(const Motion& a, const Motion& b) {
  const Skeleton &sa = a.skeleton, &sb = b.skeleton;
  if (sa.num_joints() != sb.num_joints()) {
    return Error{b.source + ": its skeleton has " + std::to_string(sb.num_joints()) + " joints, " +
                 a.source + "'s has " + std::to_string(sa.num_joints())};
  }
  for (int j = 0; j < sa.num_joints(); ++j) {
    if (sa.names[j] != sb.names[j] || sa.parents[j] != sb.parents[j]) {
      return Error{b.source + ": its skeleton differs from " + a.source + "'s at joint " +
                   std::to_string(j) + " (" + sb.names[j] + " vs " + sa.names[j] + ")"};
    }
  }
  if (std::abs(a.fps - b.fps) > 1e-9 * a.fps) {
    return Error{b.source + ": " + std::to_string(b.fps) + " fps, " + a.source + " has " +
                 std::to_string(a.fps) + " fps"};
  }
  return {};
}

Result<TransitionInfo> append_transition(Motion& path, const Motion& next_in,
                                         const JointRoles& roles, const TransitionParams& params) {
  if (Status s = params.validate(); !s.ok()) return Error{s.error()};
  if (Status s = check_compatible(path, next_in); !s.ok()) return Error{s.error()};
  if (path.num_frames < 1) return Error{"the path to append to has no frames"};
  if (next_in.num_frames < 2) {
    return Error{next_in.source + ": a clip needs at least 2 frames to follow another, it has " +
                 std::to_string(next_in.num_frames)};
  }
  Motion next = next_in;
  const int end = path.num_frames - 1;
  TransitionInfo info;
  info.turn = place_clip(next, roles, frame_placement(path, roles, end));

  const int J = path.num_joints();
  const int window =
      std::min(static_cast<int>(std::lround(params.blend_s * path.fps)), next.num_frames - 1);
  std::vector<Eigen::Quaterniond> offset(static_cast<size_t>(J));
  for (int j = 0; j < J; ++j) {
    Eigen::Quaterniond q = path.frame_rotations(end)[j] * next.frame_rotations(0)[j].conjugate();
    if (q.w() < 0) q.coeffs() = -q.coeffs();  // the short way round
    offset[j] = q.normalized();
  }
  const Eigen::Vector3d root_offset = path.root_translations[end] - next.root_translations[0];
  for (int k = 1; k < window; ++k) {
    const double weight = 1 - smoothstep(static_cast<double>(k) / window);
    for (int j = 0; j < J; ++j) {
      Eigen::Quaterniond& q = next.frame_rotations(k)[j];
      q = (Eigen::Quaterniond::Identity().slerp(weight, offset[j]) * q).normalized();
    }
    next.root_translations[k] += weight * root_offset;
  }
  path.rotations.insert(path.rotations.end(), next.rotations.begin() + J, next.rotations.end());
  path.root_translations.insert(path.root_translations.end(), next.root_translations.begin() + 1,
                                next.root_translations.end());
  path.num_frames += next.num_frames - 1;
  info.blend_frames = window;
  return info;
}

}  // namespace styleirl
