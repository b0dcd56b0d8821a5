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

namespace styleirl::render {

namespace {

Rgb mix(const Rgb& a, const Rgb& b, float f) {
  if (!(f > 0)) return a;
  if (f >= 1) return b;
  return {a.r + (b.r - a.r) * f, a.g + (b.g - a.g) * f, a.b + (b.b - a.b) * f};
}

bool unit(float f) { return std::isfinite(f) && f >= 0 && f <= 1; }

}  // namespace

Status SceneBuilder::add_bomb(const Eigen::Vector2f& at, int countdown, int fuse, float drop) {
  if (!at.allFinite()) return Error{"bomb: a position that is not finite"};
  if (countdown < 1 || fuse < 1) return Error{"bomb: countdown and fuse must be at least 1"};
  if (!unit(drop)) return Error{"bomb: drop must be in [0, 1]"};
  constexpr float kRadius = 0.16f, kDropHeight = 3.0f;
  const float burnt =
      fuse > 1 ? static_cast<float>(fuse - countdown) / static_cast<float>(fuse - 1) : 1.0f;
  const float y = kRadius + (1 - drop) * (1 - drop) * kDropHeight;
  scene_.balls.push_back({{at.x(), y, at.y()}, kRadius, mix(kBombColor, kBombHotColor, burnt), 1});
  // The fuse's spark on top, and the countdown above it.
  scene_.balls.push_back({{at.x(), y + kRadius + 0.03f, at.y()}, 0.045f, kBlastColor, 1});
  scene_.labels.push_back({{at.x(), y + kRadius + 0.25f, at.y()},
                           std::to_string(countdown),
                           countdown == 1 ? kBombHotColor : Rgb{0.1f, 0.1f, 0.1f}});
  return {};
}

Status SceneBuilder::add_blast(const Eigen::Vector2f& at, float radius, float age) {
  if (!at.allFinite() || !std::isfinite(radius) || radius <= 0) {
    return Error{"blast: a position that is not finite or a radius not above 0"};
  }
  if (!unit(age)) return Error{"blast: age must be in [0, 1]"};
  if (age >= 1) return {};
  const float r = radius * (0.25f + 0.75f * std::sqrt(age));
  scene_.balls.push_back({{at.x(), 0.2f * r, at.y()}, r, kBlastColor, 0.75f * (1 - age)});
  return {};
}

Status SceneBuilder::add_floor_tile(const Eigen::Vector2f& min, const Eigen::Vector2f& max,
                                    int countdown, int warning, float fall) {
  if (!min.allFinite() || !max.allFinite() || !(min.array() < max.array()).all()) {
    return Error{"floor tile: min must be below max, both finite"};
  }
  if (!unit(fall)) return Error{"floor tile: fall must be in [0, 1]"};
  if (countdown <= 0) {
    scene_.tiles.push_back({min, max, kPitColor});
    if (fall < 1) {
      // The slab drops and shrinks into the pit.
      const float depth = 1.5f * fall * fall, shrink = 0.35f * fall;
      const Eigen::Vector2f inset = (max - min) * shrink * 0.5f;
      Box slab;
      slab.min = {min.x() + inset.x(), -depth - 0.06f, min.y() + inset.y()};
      slab.max = {max.x() - inset.x(), -depth, max.y() - inset.y()};
      slab.color = mix(kTileFallColor, kPitColor, fall);
      scene_.falling.push_back(slab);
    }
    return {};
  }
  if (warning < 1 || countdown > warning) {
    scene_.tiles.push_back({min, max, kTileColor});
    return {};
  }
  const float near = warning > 1
                         ? static_cast<float>(warning - countdown) / static_cast<float>(warning - 1)
                         : 1.0f;
  scene_.tiles.push_back({min, max, mix(kTileWarnColor, kTileFallColor, near)});
  const Eigen::Vector2f c = (min + max) * 0.5f;
  scene_.labels.push_back(
      {{c.x(), 0.05f, c.y()}, std::to_string(countdown), Rgb{0.1f, 0.1f, 0.1f}});
  return {};
}

}  // namespace styleirl::render
