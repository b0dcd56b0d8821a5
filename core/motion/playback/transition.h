#pragma once
// Transitions across a motion-graph edge i -> j (Lee & Popovic 2010, Section 3; the blend
// after Kovar et al. 2002, Section 4, done as a displacement that fades out, so no frames
// beyond the end of clip i are needed).
//
// Placement. Clip j is moved rigidly on the ground so that its first frame's root ground
// position and heading (raw_heading's convention in root_motion.h: the body's facing) equal
// those of the last frame of clip i; heights are kept. j's first frame then stands where i's
// last frame stands; it is the same instant and is dropped, as adjacent clips of one take
// share their boundary frame.
//
// Blend. What still differs at the boundary (each joint's local rotation, the root's rotation
// and height; the motion graph says it is small) is carried into j as an offset that fades
// out over the blend window: at j's frame k of a window of w frames,
//   q_k = slerp(identity, q_off, 1 - s(k / w)) * q_j,k,   q_off = q_i,end * q_j,0^-1,
//   root_k = root_j,k + (1 - s(k / w)) * (root_i,end - root_j,0),
// with s the smoothstep, so the pose is continuous at the boundary and the offset has zero
// rate at both ends of the window (C1). The window is blend_s (0.2 s) rounded to frames and
// clamped to j's length; 0 gives a cut (placed, not blended).

#include "core/motion/base/clip.h"
#include "core/motion/base/joint_roles.h"
#include "core/util/result.h"

namespace styleirl {

struct TransitionParams {
  double blend_s = 0.2;
  Status validate() const;  // blend_s finite and >= 0
};

// The body's heading (raw_heading's convention) and the root's ground (x, z) in one frame.
struct GroundPlacement {
  Eigen::Vector2d ground = Eigen::Vector2d::Zero();
  double heading = 0;
};
GroundPlacement frame_placement(const Motion& motion, const JointRoles& roles, int frame);

// Turns clip about +Y and moves it on the ground so its first frame has placement `at`;
// returns the turn, radians.
double place_clip(Motion& clip, const JointRoles& roles, const GroundPlacement& at);

// Whether two takes can follow each other: same joint names and parents, same fps; the error
// says what differs.
Status check_compatible(const Motion& a, const Motion& b);

// Appends clip `next` to `path`, placed and blended as above (next's first frame is dropped).
// Fails on takes that are not compatible, or fewer than 2 frames in next, or bad params.
// roles are the skeleton's (find_joint_roles).
struct TransitionInfo {
  int blend_frames = 0;  // the window used
  double turn = 0;       // how far next was turned about +Y to be placed, radians
};
Result<TransitionInfo> append_transition(Motion& path, const Motion& next, const JointRoles& roles,
                                         const TransitionParams& params = {});

}  // namespace styleirl
