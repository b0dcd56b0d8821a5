#pragma once
// Mirroring a take left for right: the reflection across the world plane x = 0, which for a
// normalized Motion (normalize.h: +Y up, the first frame facing +Z) is the character's own
// left-right plane at the start. A left sidestep becomes a right one, a left turn a right turn,
// and the left foot does what the right foot did, reflected. Mirroring doubles a library's
// coverage of asymmetric moves (real takes often turn one way only).
//
// Joints are paired by name: a name whose words (name_words in joint_roles.h) include a side,
// left/l or right/r, pairs with the joint whose words are the same with the other side
// (LeftUpLeg/RightUpLeg, lFoot/rFoot, CC_Base_L_Foot/CC_Base_R_Foot, foot.L/foot.R); a name
// that starts with l/L or r/R glued to the rest (CMU's lhand/rhand) pairs with the name that
// starts with the other letter if there is one; any other name pairs with itself; an end site
// without a partner by name pairs with the end site of its parent's partner. Pairs must have
// paired parents.
//
// With M = diag(-1, 1, 1) and p(j) the partner of j, the mirrored take has joint j's offset
// M * offset(p(j)), its rest and local rotations M * R(p(j)) * M (a quaternion (w, x, y, z)
// becomes (w, x, -y, -z)) and the root translation M * t, so by forward kinematics every joint
// j of the mirror sits at M times where p(j) was, in every frame, exactly. For a symmetric
// skeleton the offsets come out unchanged, so mirrored clips share the original's skeleton and
// link into the same motion graph; an asymmetric one gets its mirror image.
//
// Errors, each naming the take and the joint: a side joint with no partner, two joints
// claiming one partner, paired joints whose parents are not paired.

#include <vector>

#include "core/motion/base/clip.h"
#include "core/util/result.h"

namespace styleirl {

// partner[j] for every joint of the skeleton, or the first pairing problem.
Result<std::vector<int>> mirror_partners(const Skeleton& skeleton, const std::string& source);

// The take reflected left for right (its source gets " (mirrored)").
Result<Motion> mirror_motion(const Motion& motion);

}  // namespace styleirl
