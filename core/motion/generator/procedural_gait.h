#pragma once
// Procedural clips on one humanoid skeleton, for the bundled starter library: locomotion built
// from footsteps, standing, and jumps. Deterministic: the same spec gives the same Motion.
//
// Locomotion (GaitKind::kCycle). The root follows a speed profile in its own frame (forward
// and sideways, ramped from start to end values, or a bell sin^2 that starts and ends at
// rest) and a heading profile. Each foot alternates stance and swing over the gait cycle
// (the left foot touches down at phase 0, the right at 1/2; duty is the stance fraction, below
// 1/2 for a run, which then has flight). A stance foot is planted at a fixed world point: the
// root's ground position at mid-stance plus the hip's sideways offset, so feet never slide. A
// swing foot travels between its plants on an eased arc of step_height. Legs reach their feet
// by analytic two-bone IK with the knee toward the facing direction. On top: the pelvis bobs
// twice a cycle (up at mid-stance for a walk, down for a run), sways toward the stance foot
// and turns with the stepping leg; the chest counter-turns; the arms counter-swing the legs;
// the head holds a yaw (a watchful walk) or sweeps.
//
// Standing (kStand): both feet planted, breathing, a small weight shift, an optional head
// sweep; it starts and ends in the stand pose. Jumping (kJump): crouch, take off, a ballistic
// flight of jump_flight_s over jump_distance with the feet tucked by `tuck`, land, absorb and
// stand up; it also starts and ends in the stand pose, as do bell-profile clips, so the stand
// pose joins them in the motion graph.

#include <string>

#include "core/motion/base/clip.h"

namespace styleirl {

enum class GaitKind { kCycle, kStand, kJump };

struct GaitSpec {
  std::string name;
  GaitKind kind = GaitKind::kCycle;
  // kCycle
  int cycles = 1;
  double cycle_s = 1.05;                          // one left-right stride
  double forward_start = 1.2, forward_end = 1.2;  // m/s in the character's frame
  double lateral_start = 0, lateral_end = 0;      // m/s toward the character's left
  bool bell = false;                              // speed sin^2: from rest to rest
  double turn_rad = 0;                            // total heading change (positive: left)
  double duty = 0.6;
  double step_height = 0.08;
  double bob = 0.02;
  bool run = false;  // bob down at mid-stance, more knee and elbow
  // all kinds
  double crouch = 0;   // metres the pelvis is lowered
  double lean = 0.05;  // forward lean of the trunk, radians
  double arm_swing = 0.3;
  double elbow = 0.25;
  double head_yaw = 0;    // held head turn, radians (positive: left)
  double head_sweep = 0;  // amplitude of a slow head sweep, radians
  // kStand and kJump
  double seconds = 2;
  // kJump
  double jump_distance = 0.8;
  double jump_flight_s = 0.4;
  double tuck = 0.15;
};

// The starter humanoid: 1.75 m, metres, T-pose facing +Z, +Y up, names a joint-role search
// recognizes (Hips, LeftUpLeg, LeftFoot, LeftToeBase, LeftArm, Head, ...).
Skeleton starter_skeleton();

// The clip for a spec, at fps frames per second. Locomotion lasts a whole number of cycles
// rounded to whole frames, so it ends where the next cycle begins.
Motion make_gait_clip(const GaitSpec& spec, double fps = 30);

}  // namespace styleirl
