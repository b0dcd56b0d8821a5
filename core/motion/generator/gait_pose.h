#pragma once
// Private to the generator: the starter rig, the per-frame state a pose is made from and how it
// becomes local rotations (two-bone IK legs), shared by the locomotion (procedural_gait.cpp)
// and the standing and jumping clips (gait_pose.cpp).

#include <cmath>
#include <span>

#include "core/motion/base/motion_math.h"
#include "core/motion/base/skeleton.h"
#include "core/motion/generator/procedural_gait.h"

namespace styleirl::gait {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kStandHeight = 0.984;  // hips above the floor standing (knees at 5 deg)
inline constexpr double kAnkleHeight = 0.065;  // a planted ankle above the floor
inline constexpr double kStandElbow = 0.2;
inline constexpr double kStandLean = 0.04;

inline double lerp(double a, double b, double s) { return a + (b - a) * s; }
inline Eigen::Quaterniond pitch(double a) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()));
}
// Facing and left directions on the ground for heading theta (root_motion.h's convention).
inline Eigen::Vector3d facing(double theta) { return {std::sin(theta), 0, std::cos(theta)}; }
inline Eigen::Vector3d left_of(double theta) { return {std::cos(theta), 0, -std::sin(theta)}; }

// Joint indices of the starter skeleton; side 0 is left, 1 right.
struct Rig {
  int hips, spine, chest, neck, head;
  int up_leg[2], leg[2], foot[2], toe[2], collar[2], arm[2], forearm[2], hand[2];
  double thigh, shin;      // bone lengths
  Eigen::Vector3d hip[2];  // UpLeg offsets from the hips
};

Rig make_rig(const Skeleton& s);

// Everything a frame's pose is made from.
struct FrameState {
  Eigen::Vector3d hips = Eigen::Vector3d::Zero();
  double heading = 0;
  double pelvis_yaw = 0, lean = kStandLean, chest_yaw = 0;
  Eigen::Vector3d ankle[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  double foot_heading[2] = {0, 0};
  double toe_lift[2] = {0, 0};  // foot pitch, radians (toe up)
  double toe_bend[2] = {0, 0};  // the toes' pitch against the foot (negative: bent up)
  double arm_swing[2] = {0, 0};
  double elbow = kStandElbow;
  double head_yaw = 0, head_pitch = 0;
};

// Local rotations of all joints for a frame state.
void pose_frame(const Rig& rig, const Skeleton& s, const FrameState& st,
                std::span<Eigen::Quaterniond> q);
// The stand pose's state at ground position g facing theta, with the pelvis lowered by drop.
FrameState stand_state(const Rig& rig, const Eigen::Vector2d& g, double theta, double drop);
// Standing (GaitKind::kStand) and jumping (kJump) clips at time t.
FrameState standing_state(const GaitSpec& spec, const Rig& rig, double t);
FrameState jumping_state(const GaitSpec& spec, const Rig& rig, double t);

}  // namespace styleirl::gait
