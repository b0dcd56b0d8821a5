#pragma once
// Gait figures: what an animator checks in a take, measured with the project's own forward
// kinematics and foot contacts (take_analysis.h), so procedural clips and real capture are read
// the same way. The knee is the foot's parent joint and the hip the knee's parent; knee flexion
// is the angle between the thigh (hip to knee) and the shin (knee to ankle), 0 for a straight
// leg. A stance is a run of planted frames (foot_contacts.h) that neither starts nor ends the
// take; per-stance figures are medians over the take's stances, NaN without any.
//
// - Stance knee: the 5th and 95th percentiles of knee flexion over stance frames; at contact;
//   the peak over the first 40% of the stance (the loading response after heel strike); the
//   lowest over 30-70% (mid-stance extension).
// - Pelvis: standing height is the legs' tops with the legs straight
//   above a planted ankle (the thigh and shin bone lengths plus the planted ankle's height,
//   the 5th percentile over planted frames); the drop is standing height minus the take's mean
//   leg-top height.
// - Swing clearance: the ankle's (and the toe point's) highest point in a swing above its
//   height at the swing's start and end (the lower of the two).
// - Foot roll: foot pitch (the ankle-to-toe vector above the horizontal, toe up positive) at
//   contact and at lift-off, minus its median over the stance.
// - Speeds: the largest angular speed of the knee's and the hip's local rotation between
//   frames, leaving out frames within 0.1 s of a landing (a foot planting after at least 0.1 s
//   with both feet in the air).
// - Passing gap: the smallest sideways gap (left ankle minus right ankle along the character's
//   left, heading from root_motion.h) over frames where the ankles are within 0.1 m fore and
//   aft; negative when a leg passes through the other.
// - Legs: the largest difference between left and right knee flexion in a frame; the largest
//   knee flexion within 0.3 s after a landing.
// - Arms: the correlation, over frames, of each hand's and the same side's ankle's fore-aft
//   offset from the root (negative: the arms counter-swing the legs).

#include <vector>

#include "core/motion/base/clip.h"
#include "core/motion/graph/take_analysis.h"

namespace styleirl {

struct GaitFigures {
  int stances = 0;
  double stance_knee_low_deg = 0, stance_knee_high_deg = 0;
  double knee_at_contact_deg = 0, knee_loading_peak_deg = 0, knee_midstance_deg = 0;
  double standing_height_m = 0, pelvis_drop_m = 0;
  double swing_clearance_m = 0, toe_clearance_m = 0, planted_ankle_m = 0;
  double heel_strike_pitch_deg = 0, toe_off_pitch_deg = 0;
  double max_knee_speed_dps = 0, max_hip_speed_dps = 0;
  double min_passing_gap_m = 0;  // +inf when the ankles never pass
  double max_leg_difference_deg = 0;
  int landings = 0;
  double landing_knee_deg = 0;  // NaN without a landing
  double arm_leg_correlation = 0;
  std::vector<double> knee_deg[2];  // per frame, left and right knee flexion
};

// Requires feet with parents and grandparents (JointRoles::has_feet); else all zero.
GaitFigures measure_gait(const Motion& motion, const TakeAnalysis& analysis);

}  // namespace styleirl
