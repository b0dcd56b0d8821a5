#pragma once
// Foot contacts: in which frames each foot is planted. A foot is the foot joint and its toe
// point (JointRoles); a point is planted when it is low and slow:
//   height <= its own planted height + height_tolerance_m, and
//   speed  <= max(speed_limit_mps, relative_speed_limit * the body's ground speed),
// where the planted height is the point's 5th-percentile height within floor_window_s either
// side (the ankle stands several centimetres above the floor, the toe tip almost on it, and
// the floor of a capture volume is often a few centimetres off level over a take) and the
// speed is a central difference over about 1/30 s. (A running foot rolls over the ground at
// a metre a second while the swing foot moves at several.) A foot is planted when either of
// its points is.
// Runs shorter than min_run_s (planted or lifted) are then absorbed by their neighbours, so
// mocap jitter does not split one step into two.

#include <cstdint>
#include <vector>

#include "core/motion/base/clip.h"
#include "core/motion/base/joint_roles.h"

namespace styleirl {

struct ContactParams {
  double height_tolerance_m = 0.05;
  double speed_limit_mps = 0.6;
  double relative_speed_limit = 0.5;
  double floor_window_s = 1.0;
  double min_run_s = 0.05;
};

struct FootContacts {
  std::vector<uint8_t> left, right;  // per frame, 1 = planted; empty when there are no feet

  bool empty() const { return left.empty(); }
  int num_frames() const { return static_cast<int>(left.size()); }
};

FootContacts detect_foot_contacts(const Motion& motion, const JointRoles& roles,
                                  const ContactParams& params = {});

}  // namespace styleirl
