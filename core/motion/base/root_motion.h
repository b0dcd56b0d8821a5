#pragma once
// Root motion on the ground plane: where the character is and which way it faces, per frame,
// and what a clip does to both in the frame it starts in.
//
// Conventions (a normalized Motion: metres, +Y up): the ground position is the root's (x, z).
// Heading theta is the rotation about +Y that turns +Z onto the facing direction, so theta = 0
// faces +Z and theta > 0 turns toward +X, the character's left. Facing is body_forward(): the
// mean of the right-to-left axes of the hips and of the shoulders, crossed with up (the
// pelvis and the shoulders counter-rotate in a stride, so their mean swings a few degrees
// where either alone swings up to 15). Without legs it is the root's rotation applied to +Z.
// Headings are unwrapped (continuous past +-pi), so a full turn in place reads 2 pi.
//
// heading is smoothed further with a moving average over heading_window_s (about one stride),
// centred, its window shrinking at the take's ends; raw_heading is kept too.
// A clip's displacement uses the smoothed heading: dz is forward and dx to the left in the
// facing of its first frame, dtheta the change of heading from its first to its last frame.

#include <span>
#include <vector>

#include <Eigen/Geometry>

#include "core/motion/base/clip.h"
#include "core/motion/base/joint_roles.h"

namespace styleirl {

struct RootMotionParams {
  double heading_window_s = 1.0;  // smoothing window for heading(); 0 disables it
};

struct RootMotion {
  double fps = 30;
  std::vector<Eigen::Vector2d> ground;  // (x, z) per frame
  std::vector<double> raw_heading;      // per frame, unwrapped
  std::vector<double> heading;          // per frame, unwrapped and smoothed

  int num_frames() const { return static_cast<int>(ground.size()); }
};

struct Displacement {
  double dx = 0;      // metres toward the start frame's left
  double dz = 0;      // metres forward
  double dtheta = 0;  // radians, positive turning left
};

// The facing direction (not normalized, horizontal part used) of a posed frame: positions and
// world rotations of every joint.
Eigen::Vector3d body_forward(const Motion& motion, const JointRoles& roles,
                             std::span<const Eigen::Vector3d> positions,
                             std::span<const Eigen::Quaterniond> world_rotations);

RootMotion extract_root_motion(const Motion& motion, const JointRoles& roles,
                               const RootMotionParams& params = {});

// Displacement from frame first to frame last.
Displacement displacement(const RootMotion& root, int first, int last);
// Horizontal distance between the root's ground positions at two frames, in metres.
double ground_distance(const RootMotion& root, int first, int last);
// Expresses a world ground vector (x, z) in the facing frame of heading theta: (left, forward).
Eigen::Vector2d to_facing_frame(const Eigen::Vector2d& v, double theta);
// Wraps an angle into (-pi, pi].
double wrap_angle(double a);

}  // namespace styleirl
