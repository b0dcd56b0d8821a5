#pragma once
// SceneBuilder: the validated way from core's data to a Scene. Characters come as a skeleton
// and its world joint positions (ClipPath::world_pose, forward_kinematics.h); each bone from a
// parent to a child becomes a limb whose thickness follows its role (the head and torso
// thicker than fingers), coloured by side so left and right are told apart without relying
// on red and green (blue for the left, orange for the right, grey for the trunk).
//
// Every add_* call checks its input and fails with a message (sizes that do not match, values
// that are not finite, a box whose min is not below its max) without changing the scene.

#include <span>

#include <Eigen/Core>

#include "core/motion/base/skeleton.h"
#include "core/util/result.h"
#include "render/scene.h"

namespace styleirl::render {

class SceneBuilder {
 public:
  SceneBuilder& set_grid(const Grid& grid);
  SceneBuilder& set_shadows(bool on);

  // One limb per bone; positions has one entry per skeleton joint.
  Status add_character(const Skeleton& skeleton, std::span<const Eigen::Vector3d> positions,
                       int character = 0);
  Status add_obstacle(const Eigen::Vector3f& min, const Eigen::Vector3f& max, int item);
  // A goal region on the ground, from (min_x, min_z) to (max_x, max_z).
  Status add_goal(const Eigen::Vector2f& min, const Eigen::Vector2f& max, int item);

  const Scene& scene() const { return scene_; }
  Scene take() { return std::move(scene_); }

 private:
  Scene scene_;
};

// The colours SceneBuilder uses (Okabe-Ito, which colour-blind viewers can tell apart).
inline constexpr Rgb kLeftColor{0.00f, 0.45f, 0.70f};
inline constexpr Rgb kRightColor{0.90f, 0.62f, 0.00f};
inline constexpr Rgb kTrunkColor{0.55f, 0.55f, 0.58f};
inline constexpr Rgb kObstacleColor{0.60f, 0.42f, 0.36f};
inline constexpr Rgb kGoalColor{0.00f, 0.62f, 0.45f};

}  // namespace styleirl::render
