#pragma once
// Analytic two-bone IK (a hip, a knee, an ankle): the law of cosines gives the angle between
// the hip-to-target line and the upper bone, and the knee is placed in the plane of that line
// and a pole direction (where the knee should point), on the pole's side.
//
// solve_two_bone() is the geometry alone, shared by the procedural gait and by the foot-skate
// cleanup. The reach is clamped to [|l1 - l2| + 1e-6, kMaxReachFraction * (l1 + l2)], so a
// target out of reach gives the nearest reachable point along the line to it (never NaN), and
// a target within reach is met exactly.
//
// apply_leg_ik() turns the geometry into local rotations of a posed skeleton: the leg's
// hip-knee-ankle triangle is moved rigidly at the hip onto the solved one (the knee's own plane
// kept, the pole being where the knee points now), the knee bends about its hinge, and the
// foot keeps its world rotation.

#include <span>

#include <Eigen/Geometry>

#include "core/motion/base/skeleton.h"

namespace styleirl {

inline constexpr double kMaxReachFraction = 0.9995;

struct TwoBoneSolution {
  Eigen::Vector3d axis;       // unit, hip toward the (clamped) target
  Eigen::Vector3d pole;       // unit, the pole's part perpendicular to axis
  Eigen::Vector3d upper_dir;  // unit, hip toward knee
  Eigen::Vector3d knee;
  Eigen::Vector3d end;   // the target, or the nearest reachable point toward it
  bool reached = false;  // end is the target (within 1e-9 m)
};

// l1: hip to knee, l2: knee to ankle (both > 0). A pole along the line falls back to +Z.
TwoBoneSolution solve_two_bone(const Eigen::Vector3d& hip, const Eigen::Vector3d& target, double l1,
                               double l2, const Eigen::Vector3d& pole);

struct LegChain {
  int hip = -1, knee = -1, ankle = -1;  // knee is the ankle's parent, hip an ancestor of it
};

// The leg chain of a foot joint: knee = the foot's parent, hip = leg_top (JointRoles); fails
// (all -1) when leg_top is not a proper ancestor of the knee.
LegChain leg_chain(const Skeleton& skeleton, int foot, int leg_top);

// Moves the ankle of `chain` to target by changing the local rotations of hip, knee and ankle.
// positions and world_rotations are the pose's forward kinematics (forward_kinematics.h) for
// local_rotations before the call; they are not updated. fallback_pole is used when the leg
// is straight (the knee's direction is unknown): the character's forward. Returns
// solve_two_bone()'s reached.
bool apply_leg_ik(const Skeleton& skeleton, const LegChain& chain,
                  std::span<Eigen::Quaterniond> local_rotations,
                  std::span<const Eigen::Vector3d> positions,
                  std::span<const Eigen::Quaterniond> world_rotations,
                  const Eigen::Vector3d& target, const Eigen::Vector3d& fallback_pole);

}  // namespace styleirl
