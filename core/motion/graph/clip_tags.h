#pragma once
// ClipTags: what a clip does, in the terms the scenarios' features need. Measures first, then
// tags derived from them by the thresholds in TagParams:
// - speed: ground distance of the root from first to last frame over the clip's duration.
// - travel angle: direction of travel relative to the mean heading (0 forward, +90 left,
//   +-180 backward); NaN when the clip does not move.
// - turn: the heading change dtheta of the clip (root_motion.h).
// - flight: frames with neither foot planted; pelvis rise: the pelvis's highest point over
//   its height in the clip's first frame.
// - root / head yaw to travel: mean heading of the body / head minus the travel direction;
//   head to body: mean head heading minus body heading (a watchful walk keeps it large).
//
// Tags: stand (slow, no turn, no jump), jump (a flight after both feet leave together, a
// flight with a high pelvis rise, or a very long flight; a running stride takes off from one
// foot), run (moving with flight, or very fast), walk (moving forward, not run or jump),
// sidestep (travel angle 45..135 degrees either side), backward (beyond 135), turn (|dtheta|
// >= turn_deg). A clip can carry several (turn and walk, sidestep and run).

#include <string>

#include "core/motion/base/clip.h"
#include "core/motion/graph/take_analysis.h"

namespace styleirl {

struct TagParams {
  double moving_mps = 0.25;
  double run_mps = 2.5;      // this fast is a run even without flight
  double run_min_mps = 1.0;  // flight below this speed is not a run
  double turn_deg = 30;
  double stand_turn_deg = 25;
  double run_flight_s = 0.05;  // shorter gaps between contacts are detection noise
  double hop_flight_s = 0.08;  // a flight this long is a jump after a two-foot takeoff,
  double takeoff_gap_s = 0.1;  //   (both feet leaving within this of each other)
  double jump_rise_m = 0.15;   //   or with the pelvis rising this much,
  double leap_flight_s = 0.4;  // and a flight this long is a jump anyway
};

struct ClipTags {
  bool stand = false, walk = false, run = false, jump = false;
  bool sidestep = false, backward = false, turn = false;

  double seconds = 0;
  double speed_mps = 0;
  double dx = 0, dz = 0, dtheta = 0;  // root_motion.h's displacement
  double travel_angle_deg = 0;        // NaN when not moving
  double flight_s = 0;                // longest run of frames with no foot planted
  double pelvis_rise_m = 0;
  double root_yaw_to_travel_deg = 0;  // NaN when not moving
  double head_yaw_to_travel_deg = 0;  // NaN when not moving or no head
  double head_yaw_to_body_deg = 0;    // NaN when no head

  // The main tag: jump, run, sidestep, backward, walk, turn or stand (in that priority).
  std::string label() const;
  // All tags that are set, comma-separated ("walk,turn").
  std::string tag_list() const;
};

ClipTags tag_clip(const Motion& motion, const TakeAnalysis& analysis, const ClipRange& clip,
                  const TagParams& params = {});

}  // namespace styleirl
