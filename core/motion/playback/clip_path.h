#pragma once
// ClipPath: a walk over the motion graph made playable. A list of clips (ranges of takes,
// each optionally warped onto the grid, clip_warp.h) is baked into one take: the first clip
// stays where it is in its take, each next clip is placed and blended onto the one before
// (transition.h), and then the whole take's planted feet are pinned (foot_cleanup.h), so a
// stance across a transition has one pin. The foot contacts are carried from the source
// takes (detect_foot_contacts on each take, sliced to the clip), not detected again on the
// result, so a foot the warp or the blend made slide still counts as planted.
//
// render/ and the app read it through pose(t) (local rotations and root position at any time,
// between frames by slerp) and world_pose(t) (forward kinematics of that); the baked take
// itself is motion(), to save as BVH.

#include <optional>
#include <span>
#include <vector>

#include "core/motion/base/clip.h"
#include "core/motion/base/foot_contacts.h"
#include "core/motion/base/joint_roles.h"
#include "core/motion/playback/clip_warp.h"
#include "core/motion/playback/foot_cleanup.h"
#include "core/motion/playback/transition.h"
#include "core/util/result.h"

namespace styleirl {

struct PathClip {
  ClipRange range;               // range.motion indexes the takes given to build()
  std::optional<ClipWarp> warp;  // applied before placement
};

struct ClipPathParams {
  TransitionParams transition;
  bool clean_feet = true;
  FootCleanupParams cleanup;
  ContactParams contacts;  // for detecting contacts on the source takes
  Status validate() const;
};

class ClipPath {
 public:
  // Fails, with the clip's index in the message, on an empty path, a take index or frame
  // range outside its take, a warp that is not finite, takes of different skeletons or frame
  // rates, or bad params.
  static Result<ClipPath> build(std::span<const Motion> takes, std::span<const PathClip> clips,
                                const ClipPathParams& params = {});

  const Motion& motion() const { return motion_; }
  double seconds() const { return motion_.seconds(); }
  int num_frames() const { return motion_.num_frames; }
  int num_joints() const { return motion_.num_joints(); }
  int num_clips() const { return static_cast<int>(clip_start_.size()); }
  // The frame of motion() where clip k begins (its first frame is the previous clip's last).
  int clip_start(int k) const { return clip_start_[k]; }
  // Blend window of the transition into clip k (0 for clip 0), in frames.
  int blend_frames(int k) const { return blend_frames_[k]; }
  const JointRoles& roles() const { return roles_; }
  const FootContacts& contacts() const { return contacts_; }
  const FootCleanupReport& cleanup() const { return cleanup_; }
  // How each ankle moved in its source clip, per frame (foot_cleanup.h).
  const FootReference& foot_reference() const { return reference_; }

  // Local rotations (one per joint) and root position at t seconds, clamped to the path.
  void pose(double t, std::span<Eigen::Quaterniond> local_rotations, Eigen::Vector3d& root) const;
  // World joint positions and rotations at t seconds (allocates one scratch vector).
  void world_pose(double t, std::span<Eigen::Vector3d> positions,
                  std::span<Eigen::Quaterniond> world_rotations) const;

 private:
  ClipPath() = default;
  Motion motion_;
  std::vector<int> clip_start_, blend_frames_;
  JointRoles roles_;
  FootContacts contacts_;
  FootReference reference_;
  FootCleanupReport cleanup_;
};

// "0,3,5"-style clip paths: the clips of a library (ranges of takes) by index. Fails on an
// index outside clips.
Result<std::vector<PathClip>> path_of_clips(std::span<const ClipRange> clips,
                                            std::span<const int> indices);

}  // namespace styleirl
