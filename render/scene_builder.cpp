#include "render/scene_builder.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <string>

#include "core/motion/base/joint_roles.h"

namespace styleirl::render {

namespace {

bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }

// Which side of the body joint j is on: -1 left, +1 right, 0 the trunk and head.
int side_of(const Skeleton& s, const JointRoles& roles, int j) {
  auto under = [&](int top) { return top >= 0 && s.is_ancestor(top, j); };
  auto collar = [&](int arm) { return arm >= 0 ? s.parents[arm] : -1; };
  if (under(roles.left_leg_top) || under(roles.left_arm_top)) return -1;
  if (under(roles.right_leg_top) || under(roles.right_arm_top)) return 1;
  if (j == collar(roles.left_arm_top)) return -1;
  if (j == collar(roles.right_arm_top)) return 1;
  return 0;
}

// Limb radius for the bone ending at joint j, from its length and role.
float radius_of(const Skeleton& s, const JointRoles& roles, int j, float length) {
  const int parent = s.parents[j];
  if (roles.head >= 0 && (parent == roles.head || j == roles.head)) {
    return parent == roles.head ? 0.10f : 0.045f;
  }
  if (side_of(s, roles, j) == 0) return std::clamp(0.30f * length, 0.05f, 0.11f);
  return std::clamp(0.14f * length, 0.025f, 0.055f);
}

}  // namespace

SceneBuilder& SceneBuilder::set_grid(const Grid& grid) {
  scene_.grid = grid;
  return *this;
}

SceneBuilder& SceneBuilder::set_shadows(bool on) {
  scene_.shadows = on;
  return *this;
}

Status SceneBuilder::add_character(const Skeleton& skeleton,
                                   std::span<const Eigen::Vector3d> positions, int character) {
  if (static_cast<int>(positions.size()) != skeleton.num_joints()) {
    return Error{"character: " + std::to_string(positions.size()) + " joint positions for a " +
                 std::to_string(skeleton.num_joints()) + "-joint skeleton"};
  }
  for (int j = 0; j < skeleton.num_joints(); ++j) {
    if (!finite(positions[j])) {
      return Error{"character: joint " + skeleton.names[j] + " has a position that is not finite"};
    }
  }
  const JointRoles roles = find_joint_roles(skeleton);
  std::vector<Limb> limbs;
  for (int j = 1; j < skeleton.num_joints(); ++j) {
    const int p = skeleton.parents[j];
    Limb limb;
    limb.a = positions[p].cast<float>();
    limb.b = positions[j].cast<float>();
    const float length = (limb.b - limb.a).norm();
    if (length < 1e-4f) continue;  // a zero-length bone draws nothing
    limb.radius = radius_of(skeleton, roles, j, length);
    const int side = side_of(skeleton, roles, j);
    limb.color = side < 0 ? kLeftColor : side > 0 ? kRightColor : kTrunkColor;
    limb.character = character;
    limb.joint = j;
    limbs.push_back(limb);
  }
  scene_.limbs.insert(scene_.limbs.end(), limbs.begin(), limbs.end());
  return {};
}

Status SceneBuilder::add_obstacle(const Eigen::Vector3f& min, const Eigen::Vector3f& max,
                                  int item) {
  if (!min.allFinite() || !max.allFinite()) return Error{"obstacle: a corner is not finite"};
  if ((min.array() >= max.array()).any()) {
    return Error{"obstacle: its minimum corner must be below its maximum on every axis"};
  }
  scene_.boxes.push_back(Box{min, max, kObstacleColor, BoxKind::obstacle, item});
  return {};
}

Status SceneBuilder::add_goal(const Eigen::Vector2f& min, const Eigen::Vector2f& max, int item) {
  if (!min.allFinite() || !max.allFinite()) return Error{"goal: a corner is not finite"};
  if ((min.array() >= max.array()).any()) {
    return Error{"goal: its minimum corner must be below its maximum on x and z"};
  }
  const Eigen::Vector3f lo(min.x(), 0.0f, min.y()), hi(max.x(), 0.02f, max.y());
  scene_.boxes.push_back(Box{lo, hi, kGoalColor, BoxKind::goal, item});
  return {};
}

Status SceneBuilder::add_path(std::span<const Eigen::Vector2f> points, const Rgb& color,
                              float width) {
  if (points.size() < 2) return Error{"path: at least two points are needed"};
  if (!(width > 0) || !std::isfinite(width)) return Error{"path: the width must be above 0"};
  for (const Eigen::Vector2f& p : points) {
    if (!p.allFinite()) return Error{"path: a point is not finite"};
  }
  scene_.paths.push_back(FloorPath{{points.begin(), points.end()}, color, width});
  return {};
}

Status SceneBuilder::add_heat_map(std::span<const float> values, int nx, int nz, float cell,
                                  const Eigen::Vector2f& origin) {
  if (nx <= 0 || nz <= 0 || values.size() != static_cast<size_t>(nx) * static_cast<size_t>(nz)) {
    return Error{"heat map: " + std::to_string(values.size()) + " values for " +
                 std::to_string(nx) + " x " + std::to_string(nz) + " cells"};
  }
  if (!(cell > 0) || !std::isfinite(cell) || !origin.allFinite()) {
    return Error{"heat map: the cell size must be above 0 and the origin finite"};
  }
  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  for (float v : values) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  constexpr int kLevels = static_cast<int>(std::size(kHeatColors));
  for (int z = 0; z < nz; ++z) {
    for (int x = 0; x < nx; ++x) {
      const float v = values[static_cast<size_t>(z) * nx + x];
      if (!std::isfinite(v)) continue;
      const float t = hi > lo ? (v - lo) / (hi - lo) : 1.0f;
      const int level =
          std::clamp(static_cast<int>(t * static_cast<float>(kLevels)), 0, kLevels - 1);
      const Eigen::Vector2f a =
          origin + Eigen::Vector2f(static_cast<float>(x) * cell, static_cast<float>(z) * cell);
      scene_.tiles.push_back(FloorTile{a, a + Eigen::Vector2f(cell, cell), kHeatColors[level]});
    }
  }
  return {};
}

}  // namespace styleirl::render
