#pragma once
// JointRoles: which joints are the feet, toes, top of each leg and head, found from joint
// names across the naming schemes of real files (lFoot, LeftFoot, LeftAnkle, CC_Base_L_Foot,
// b_LeftFoot01_017, leg_joint_L_3, foot.L) and from the hierarchy:
// - A name is split into lowercase words at separators, case changes and digits; a side is
//   the word "left"/"l" or "right"/"r".
// - A foot is the joint nearest the root on its side named foot or ankle; without such a name,
//   the parent of the deepest joint of a leg chain (words leg, thigh, shin, knee, ...).
// - A toe is the point below the foot that lies farthest from it in the rest pose (often an
//   End Site); a leg top is the first joint on the path from the feet's common ancestor to
//   the foot that lies clear of that ancestor (CMU's LHipJoint sits on the root and is passed).
// - An arm top is the joint nearest the root on its side with the word arm, upperarm or shldr
//   (LeftArm, lShldr, CC_Base_L_Upperarm; a collar or clavicle above it is passed).
// - The head is the joint nearest the root with the word head.
// Any role may be missing (-1); callers fall back and warn.

#include <string>
#include <string_view>
#include <vector>

#include "core/motion/base/skeleton.h"

namespace styleirl {

struct JointRoles {
  int left_foot = -1, right_foot = -1;
  int left_toe = -1, right_toe = -1;
  int left_leg_top = -1, right_leg_top = -1;
  int left_arm_top = -1, right_arm_top = -1;  // the upper arm (shoulder joint), not the collar
  int head = -1;

  bool has_feet() const { return left_foot >= 0 && right_foot >= 0; }
  bool has_legs() const { return left_leg_top >= 0 && right_leg_top >= 0; }
  bool has_arms() const { return left_arm_top >= 0 && right_arm_top >= 0; }
};

JointRoles find_joint_roles(const Skeleton& skeleton);

// The lowercase words of a joint name ("CC_Base_L_ToeBase" -> cc, base, l, toe, base).
std::vector<std::string> name_words(std::string_view name);

}  // namespace styleirl
