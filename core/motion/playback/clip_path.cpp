#include "core/motion/playback/clip_path.h"

#include <cmath>

#include "core/motion/base/forward_kinematics.h"

namespace styleirl {

Status ClipPathParams::validate() const {
  if (Status s = transition.validate(); !s.ok()) return s;
  return cleanup.validate();
}

namespace {

// Checks every clip's take index, frame range, warp and skeleton; the error names the clip.
Status check_path(std::span<const Motion> takes, std::span<const PathClip> clips) {
  if (clips.empty()) return Error{"the clip path is empty"};
  const int num_takes = static_cast<int>(takes.size());
  for (size_t k = 0; k < clips.size(); ++k) {
    const ClipRange& r = clips[k].range;
    const std::string name = "clip " + std::to_string(k) + " of the path";
    if (r.motion < 0 || r.motion >= num_takes) {
      return Error{name + " names take " + std::to_string(r.motion) + ", there are " +
                   std::to_string(num_takes)};
    }
    const Motion& take = takes[static_cast<size_t>(r.motion)];
    if (r.first < 0 || r.last >= take.num_frames || r.last - r.first < 1) {
      return Error{name + " has frames " + std::to_string(r.first) + "-" + std::to_string(r.last) +
                   ", but " + take.source + " has frames 0-" + std::to_string(take.num_frames - 1) +
                   " and a clip needs 2 or more"};
    }
    if (clips[k].warp &&
        !(clips[k].warp->delta.allFinite() && std::isfinite(clips[k].warp->dtheta))) {
      return Error{name + " has a warp that is not finite"};
    }
    if (Status s = check_compatible(takes[static_cast<size_t>(clips[0].range.motion)], take);
        !s.ok()) {
      return Error{name + ": " + s.error()};
    }
  }
  return {};
}

// What the cleanup needs from a source take: its foot contacts and, per frame, the left and
// right ankles' world positions (interleaved).
struct TakeFeet {
  FootContacts contacts;
  std::vector<Eigen::Vector3d> ankles;
};

TakeFeet take_feet(const Motion& take, const JointRoles& roles, const ContactParams& params) {
  TakeFeet t;
  t.contacts = detect_foot_contacts(take, roles, params);
  if (t.contacts.empty()) return t;
  const std::vector<Eigen::Vector3d> pos = world_positions(take);
  const size_t J = static_cast<size_t>(take.num_joints());
  for (int f = 0; f < take.num_frames; ++f) {
    const size_t row = static_cast<size_t>(f) * J;
    t.ankles.push_back(pos[row + static_cast<size_t>(roles.left_foot)]);
    t.ankles.push_back(pos[row + static_cast<size_t>(roles.right_foot)]);
  }
  return t;
}

}  // namespace

Result<ClipPath> ClipPath::build(std::span<const Motion> takes, std::span<const PathClip> clips,
                                 const ClipPathParams& params) {
  if (Status s = params.validate(); !s.ok()) return Error{s.error()};
  if (Status s = check_path(takes, clips); !s.ok()) return Error{s.error()};
  ClipPath p;
  p.roles_ = find_joint_roles(takes[static_cast<size_t>(clips[0].range.motion)].skeleton);
  std::vector<std::optional<TakeFeet>> feet(takes.size());  // of each take used, found once
  for (size_t k = 0; k < clips.size(); ++k) {
    const ClipRange& r = clips[k].range;
    const Motion& take = takes[static_cast<size_t>(r.motion)];
    std::optional<TakeFeet>& source = feet[static_cast<size_t>(r.motion)];
    if (!source) source = take_feet(take, p.roles_, params.contacts);
    Motion clip = clips[k].warp ? warp_clip(take, r, *clips[k].warp) : take;
    if (!clips[k].warp) clip.keep_frames(r.first, r.last);
    double turn = 0;
    if (k == 0) {
      p.motion_ = std::move(clip);
      p.blend_frames_.push_back(0);
      p.clip_start_.push_back(0);
    } else {
      p.clip_start_.push_back(p.motion_.num_frames - 1);
      Result<TransitionInfo> t = append_transition(p.motion_, clip, p.roles_, params.transition);
      if (!t.ok()) return Error{"clip " + std::to_string(k) + " of the path: " + t.error()};
      p.blend_frames_.push_back(t->blend_frames);
      turn = t->turn;
    }
    if (source->contacts.empty()) continue;
    // Contacts, and the ankles' own steps in the source clip turned as the clip was placed;
    // a clip's first frame is the previous clip's last.
    const Eigen::Quaterniond yaw(Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitY()));
    const std::vector<Eigen::Vector3d>& ankles = source->ankles;
    for (int f = r.first + (k == 0 ? 0 : 1); f <= r.last; ++f) {
      p.contacts_.left.push_back(source->contacts.left[f]);
      p.contacts_.right.push_back(source->contacts.right[f]);
      for (size_t side = 0; side < 2; ++side) {
        const size_t now = 2 * static_cast<size_t>(f) + side;
        const Eigen::Vector3d step = f == r.first
                                         ? Eigen::Vector3d::Zero()
                                         : Eigen::Vector3d(yaw * (ankles[now] - ankles[now - 2]));
        (side == 0 ? p.reference_.left : p.reference_.right).push_back(step);
      }
    }
  }
  if (p.contacts_.num_frames() != p.motion_.num_frames) {  // a take too short for contacts
    p.contacts_ = FootContacts{};
    p.reference_ = FootReference{};
  }
  p.motion_.warnings.clear();  // the first take's import warnings are not the path's
  if (params.clean_feet) {
    Result<FootCleanupReport> r =
        clean_foot_skate(p.motion_, p.roles_, p.contacts_, params.cleanup, &p.reference_);
    if (!r.ok()) return Error{r.error()};
    p.cleanup_ = std::move(*r);
  }
  return p;
}

void ClipPath::pose(double t, std::span<Eigen::Quaterniond> local, Eigen::Vector3d& root) const {
  sample_pose(motion_, t, local, root);
}

void ClipPath::world_pose(double t, std::span<Eigen::Vector3d> positions,
                          std::span<Eigen::Quaterniond> world_rotations) const {
  std::vector<Eigen::Quaterniond> local(static_cast<size_t>(num_joints()));
  ForwardKinematicsJob job;
  job.skeleton = &motion_.skeleton;
  pose(t, local, job.root_position);
  job.local_rotations = local;
  job.positions = positions;
  job.world_rotations = world_rotations;
  const bool ok = job.run();
  assert(ok);
  (void)ok;
}

Result<std::vector<PathClip>> path_of_clips(std::span<const ClipRange> clips,
                                            std::span<const int> indices) {
  std::vector<PathClip> path;
  for (const int i : indices) {
    if (i < 0 || i >= static_cast<int>(clips.size())) {
      return Error{"clip " + std::to_string(i) + " does not exist; there are " +
                   std::to_string(clips.size()) + " clips (0-" +
                   std::to_string(static_cast<int>(clips.size()) - 1) + ")"};
    }
    PathClip c;
    c.range = clips[static_cast<size_t>(i)];
    path.push_back(c);
  }
  return path;
}

}  // namespace styleirl
