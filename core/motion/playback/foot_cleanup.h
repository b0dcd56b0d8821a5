#pragma once
// Foot-skate cleanup at the constraint frames (after Kovar, Schreiner and Gleicher 2002,
// "Footskate cleanup for motion capture editing"; a simpler analytic version): blending,
// placing and warping clips move the root without moving the feet with the ground, so a
// planted foot slides. For each planted run of a foot (FootContacts) the ankle is pinned at one
// point on the ground, its position at the run's middle frame, and two-bone IK (two_bone_ik.h)
// holds it there in every frame of the run. Only the ground-plane (x, z) part is pinned by
// default: the height follows the animation.
// A path of clips knows better (FootReference): how each ankle moved from frame to frame in
// the source clips, turned as the clip was placed. Then the ankle's target is the pin plus the
// source's own movement since the pin frame: the foot moves on the ground as it did in the
// clip it came from (a heel that rolls and lifts before toe-off still does, and a foot that
// stood still stands still), and only what placing, warping and blending added is removed.
// At the run's ends the correction fades out over blend_s (smoothstep) into the swing, before
// touch-down and after lift-off, so the foot does not pop; corrections of neighbouring runs of
// the same foot that meet in a short swing add. Where a pin is out of the leg's reach the root
// is lowered just enough (as Kovar et al. do), smoothly over the fade.
//
// The pin is the run's middle, so the correction is split between the run's ends; in a path
// of clips (clip_path.h) cleanup runs over the whole path, so a stance across a transition has
// one pin.

#include <string>
#include <vector>

#include "core/motion/base/clip.h"
#include "core/motion/base/foot_contacts.h"
#include "core/motion/base/joint_roles.h"
#include "core/util/result.h"

namespace styleirl {

struct FootCleanupParams {
  double blend_s = 0.1;     // fade of the correction outside each run
  bool pin_height = false;  // without a reference, pin the ankle's height too
  // A pin farther from the hip than this fraction of the leg's length lowers the root.
  double reach_fraction = 0.995;
  Status validate() const;  // blend_s finite and >= 0, reach_fraction in (0.5, kMaxReachFraction]
};

struct FootCleanupReport {
  int runs = 0;                       // planted runs pinned
  int ik_frames = 0;                  // (frame, foot) pairs corrected
  int unreached = 0;                  // of those, pins out of the leg's reach (clamped)
  double max_correction_m = 0;        // largest ankle movement asked for
  double max_root_drop_m = 0;         // largest lowering of the root to reach a pin
  std::vector<std::string> warnings;  // a foot that could not be cleaned, and why
};

// Per frame, each ankle's movement since the previous frame in its source clip (zero at a
// clip's first frame), in the take's world frame.
struct FootReference {
  std::vector<Eigen::Vector3d> left, right;
};

// Cleans motion in place. Fails if contacts (or reference, when given) do not have one entry per
// frame or params are bad; a skeleton without feet or leg chains is left as it is, with a warning.
Result<FootCleanupReport> clean_foot_skate(Motion& motion, const JointRoles& roles,
                                           const FootContacts& contacts,
                                           const FootCleanupParams& params = {},
                                           const FootReference* reference = nullptr);

// How far planted feet slide: over every planted run of either foot, the largest distance of
// the ankle from where it is in the run's first frame (ground plane only, or in 3D), less the
// reference's own movement since then when given.
struct FootSlide {
  double max_m = 0;
  int runs = 0;
};
FootSlide measure_foot_slide(const Motion& motion, const JointRoles& roles,
                             const FootContacts& contacts, bool ground_only = true,
                             const FootReference* reference = nullptr);

// The planted runs [first, last] (inclusive) of one foot's contact flags.
std::vector<std::pair<int, int>> planted_runs(const std::vector<uint8_t>& planted);

}  // namespace styleirl
