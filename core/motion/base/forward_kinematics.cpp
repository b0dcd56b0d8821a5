#include "core/motion/base/forward_kinematics.h"

namespace styleirl {

bool ForwardKinematicsJob::validate() const {
  if (!skeleton) return false;
  const size_t n = static_cast<size_t>(skeleton->num_joints());
  return n > 0 && local_rotations.size() == n && positions.size() == n &&
         world_rotations.size() == n;
}

bool ForwardKinematicsJob::run() const {
  if (!validate()) return false;
  const int n = skeleton->num_joints();
  const std::vector<int>& parents = skeleton->parents;
  const std::vector<Eigen::Vector3d>& offsets = skeleton->offsets;
  world_rotations[0] = local_rotations[0];
  positions[0] = root_position;
  for (int j = 1; j < n; ++j) {
    const Eigen::Quaterniond& parent = world_rotations[parents[j]];
    positions[j] = positions[parents[j]] + parent * offsets[j];
    world_rotations[j] = parent * local_rotations[j];
  }
  return true;
}

void frame_pose(const Motion& motion, int frame, std::span<Eigen::Vector3d> positions,
                std::span<Eigen::Quaterniond> world_rotations) {
  ForwardKinematicsJob job;
  job.skeleton = &motion.skeleton;
  job.local_rotations = motion.frame_rotations(frame);
  job.root_position = motion.root_translations[frame];
  job.positions = positions;
  job.world_rotations = world_rotations;
  const bool ok = job.run();
  assert(ok);
  (void)ok;
}

std::vector<Eigen::Vector3d> world_positions(const Motion& motion) {
  const size_t J = static_cast<size_t>(motion.num_joints());
  std::vector<Eigen::Vector3d> out(J * static_cast<size_t>(motion.num_frames));
  std::vector<Eigen::Quaterniond> rotations(J);
  for (int f = 0; f < motion.num_frames; ++f) {
    frame_pose(motion, f, std::span<Eigen::Vector3d>(out.data() + f * J, J), rotations);
  }
  return out;
}

std::vector<Eigen::Vector3d> rest_positions(const Skeleton& skeleton) {
  std::vector<Eigen::Vector3d> out(skeleton.num_joints());
  std::vector<Eigen::Quaterniond> rotations(skeleton.num_joints());
  ForwardKinematicsJob job;
  job.skeleton = &skeleton;
  job.local_rotations = skeleton.rest_rotations;
  job.root_position = skeleton.offsets[0];
  job.positions = out;
  job.world_rotations = rotations;
  const bool ok = job.run();
  assert(ok);
  (void)ok;
  return out;
}

}  // namespace styleirl
