#pragma once
// Forward kinematics: world joint positions and rotations from local rotations.
// A joint's world rotation is its parent's times its own local rotation; its position is its
// parent's position plus the parent's world rotation applied to its offset. The root sits at
// the given root position with its local rotation as its world rotation (skeleton.offsets[0]
// is not added: a normalized Motion's root translation is already the world position).
//
// ForwardKinematicsJob follows the job pattern: the caller owns the input and output spans,
// validate() checks their sizes, run() does no allocation.

#include <span>
#include <vector>

#include <Eigen/Geometry>

#include "core/motion/base/clip.h"
#include "core/motion/base/skeleton.h"

namespace styleirl {

struct ForwardKinematicsJob {
  const Skeleton* skeleton = nullptr;
  std::span<const Eigen::Quaterniond> local_rotations;  // one per joint
  Eigen::Vector3d root_position = Eigen::Vector3d::Zero();
  std::span<Eigen::Vector3d> positions;           // out, one per joint
  std::span<Eigen::Quaterniond> world_rotations;  // out, one per joint

  bool validate() const;
  // Returns false (and writes nothing) if validate() fails.
  bool run() const;
};

// World positions of every joint in every frame, frame-major (positions[f * J + j]).
std::vector<Eigen::Vector3d> world_positions(const Motion& motion);
// World positions and rotations of every joint in one frame (spans of num_joints()).
void frame_pose(const Motion& motion, int frame, std::span<Eigen::Vector3d> positions,
                std::span<Eigen::Quaterniond> world_rotations);
// The rest pose: rest rotations, root at skeleton.offsets[0].
std::vector<Eigen::Vector3d> rest_positions(const Skeleton& skeleton);

}  // namespace styleirl
