#pragma once
// Motion: one imported take in the editable authoring form. A skeleton, a frame rate, and for
// every frame each joint's local rotation and the root's translation. Everything downstream
// (root motion, contacts, segmentation, the motion graph) reads a Motion; import fills one
// in the file's own units and axes, and normalize_motion() brings it to metres, +Y up.
//
// ClipRange: a piece of a take, frames [first, last] inclusive. Adjacent clips cut from one
// take share their boundary frame, so the end pose of one is exactly the start of the next.

#include <span>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/motion/base/skeleton.h"
#include "core/util/result.h"

namespace styleirl {

struct Motion {
  std::string source;  // the file it came from; messages start with it
  Skeleton skeleton;
  double fps = 30;
  int num_frames = 0;
  // frames x joints, frame-major: rotations[f * J + j] is joint j's local rotation in frame f.
  std::vector<Eigen::Quaterniond> rotations;
  // The root joint's translation in each frame. After normalization this is the root's world
  // position and skeleton.offsets[0] is zero; straight from a file it is what the file's
  // position channels hold (see root_offset_ambiguous).
  std::vector<Eigen::Vector3d> root_translations;
  // Multiply lengths by this to get metres (1 once normalized).
  double metres_per_unit = 1;
  // True when the file gives the root both a nonzero OFFSET and position channels, which
  // tools read differently (OFFSET + channel, or channel alone); normalization decides.
  bool root_offset_ambiguous = false;
  // Problems that do not stop the motion from being used, each naming the file.
  std::vector<std::string> warnings;

  int num_joints() const { return skeleton.num_joints(); }
  // Time from the first to the last frame.
  double seconds() const { return num_frames > 1 ? (num_frames - 1) / fps : 0.0; }

  std::span<const Eigen::Quaterniond> frame_rotations(int frame) const {
    return {rotations.data() + static_cast<size_t>(frame) * num_joints(),
            static_cast<size_t>(num_joints())};
  }
  std::span<Eigen::Quaterniond> frame_rotations(int frame) {
    return {rotations.data() + static_cast<size_t>(frame) * num_joints(),
            static_cast<size_t>(num_joints())};
  }

  // Keeps frames [first, last] only.
  void keep_frames(int first, int last);

  // Checks the skeleton, array sizes, fps, and that every value is finite and every rotation
  // a unit quaternion. The error names the source, frame and joint.
  Status validate() const;
};

struct ClipRange {
  int motion = 0;  // index into the list of takes it was cut from
  int first = 0;
  int last = 0;  // inclusive
  int num_frames() const { return last - first + 1; }
};

}  // namespace styleirl
