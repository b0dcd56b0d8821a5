#pragma once
// TakeAnalysis: what the clip tags, the segmentation and the motion graph read from a
// normalized take, computed once per take: joint roles, root motion, foot contacts, and per
// frame the pelvis height and the head's heading.
//
// The head's heading is the heading of the head's "forward" axis: the body's facing in the
// rest pose (the legs' right-to-left axis crossed with the feet-to-hips direction, so it
// holds for a lying rest pose too) expressed in the head joint's frame, assuming the head
// faces forward in the rest pose. When the rest pose is not a standing one (no legs or feet,
// or the head not above the hips) it is the body's facing in the head's frame averaged over
// the take instead (a head turned for the whole take then reads as straight).
// NaN when there is no head joint.

#include <vector>

#include "core/motion/base/clip.h"
#include "core/motion/base/foot_contacts.h"
#include "core/motion/base/joint_roles.h"
#include "core/motion/base/root_motion.h"

namespace styleirl {

struct AnalysisParams {
  RootMotionParams root;
  ContactParams contacts;
};

struct TakeAnalysis {
  JointRoles roles;
  RootMotion root;
  FootContacts contacts;
  std::vector<double> pelvis_height;  // metres, the legs' tops (the root without legs)
  std::vector<double> head_heading;   // radians, unwrapped; NaN without a head
};

TakeAnalysis analyze_take(const Motion& motion, const AnalysisParams& params = {});

}  // namespace styleirl
