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

  // A root path on the floor: at least two points, all finite, width above 0.
  Status add_path(std::span<const Eigen::Vector2f> points, const Rgb& color, float width);
  // A heat map over a grid of nx x nz cells of `cell` metres from origin (x, z): values[z * nx
  // + x], NaN or -inf where there is none. Coloured from low to high along kHeatColors (the
  // range is the finite values' min to max); fails on sizes that do not match or cell <= 0.
  Status add_heat_map(std::span<const float> values, int nx, int nz, float cell,
                      const Eigen::Vector2f& origin);

  // Scenario hazards (bombardment and falling floor), labelled with their countdowns in steps.
  // A bomb on the ground at (x, z), countdown steps (>= 1) before it explodes; drop in [0, 1]
  // is how far it has fallen from the sky (1: landed). Its colour warms as the fuse burns
  // down (fuse: the steps from its drop to the blast).
  Status add_bomb(const Eigen::Vector2f& at, int countdown, int fuse, float drop = 1);
  // An explosion at (x, z) reaching radius metres; age in [0, 1] of its animation (it grows and
  // fades; 1: gone, nothing is added).
  Status add_blast(const Eigen::Vector2f& at, float radius, float age);
  // A floor tile from (min_x, min_z) to (max_x, max_z) that falls in countdown steps (<= 0:
  // fallen, a dark pit). Within warning steps of falling it is shaded from yellow to
  // vermillion and labelled; fall in [0, 1) is how far through its fall a tile that has just
  // fallen is (its slab sinking into the pit).
  Status add_floor_tile(const Eigen::Vector2f& min, const Eigen::Vector2f& max, int countdown,
                        int warning, float fall = 1);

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
// The overlays: the controller's path reddish purple, the examples' sky blue (Okabe-Ito), and
// the heat map along a viridis-like ramp (dark blue-purple to yellow), all told apart by
// lightness as well as hue.
inline constexpr Rgb kControllerPathColor{0.80f, 0.47f, 0.65f};
inline constexpr Rgb kExamplePathColor{0.34f, 0.71f, 0.91f};
// Hazards: bombs near black warming to vermillion as they near the blast, blasts orange, floor
// tiles pale blue-grey, warned yellow to vermillion, fallen a dark pit (Okabe-Ito hues, told
// apart by lightness too).
inline constexpr Rgb kBombColor{0.16f, 0.16f, 0.18f};
inline constexpr Rgb kBombHotColor{0.84f, 0.37f, 0.00f};
inline constexpr Rgb kBlastColor{0.95f, 0.62f, 0.10f};
inline constexpr Rgb kTileColor{0.74f, 0.78f, 0.84f};
inline constexpr Rgb kTileWarnColor{0.94f, 0.89f, 0.26f};
inline constexpr Rgb kTileFallColor{0.84f, 0.37f, 0.00f};
inline constexpr Rgb kPitColor{0.08f, 0.08f, 0.10f};
inline constexpr Rgb kHeatColors[] = {
    {0.27f, 0.00f, 0.33f}, {0.28f, 0.19f, 0.50f}, {0.21f, 0.36f, 0.55f}, {0.15f, 0.50f, 0.56f},
    {0.12f, 0.63f, 0.53f}, {0.29f, 0.76f, 0.43f}, {0.63f, 0.85f, 0.22f}, {0.99f, 0.91f, 0.15f}};

}  // namespace styleirl::render
