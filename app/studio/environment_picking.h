#pragma once
// Picking an environment's items with a ray from the camera, as plain functions (no display):
// obstacles are boxes from the ground to their height, the goal, the starts (a disc of the
// character's radius, at least 0.2 m) and the floor's tiles are flat on the ground. The nearest
// hit wins; at the same distance (flat items on the ground) a start is taken before the goal,
// the goal before a tile. The ray comes from OrbitCamera::ray_through with the mouse position
// and the widget's size in the same unit (logical or device pixels give the same ray, so a
// high-DPI screen picks what it shows).

#include <optional>

#include <Eigen/Core>

#include "app/studio/environment_edits.h"
#include "render/camera.h"

namespace styleirl::studio {

struct EnvPick {
  EnvItemRef ref;
  Eigen::Vector3f point = Eigen::Vector3f::Zero();  // where the ray meets the item
};

std::optional<EnvPick> pick_environment(const Environment& env, const render::Ray& ray);

// Where the ray meets the horizontal plane y = height (x, z), or nothing when it runs parallel
// to it or away from it.
std::optional<Eigen::Vector2f> ray_plane(const render::Ray& ray, float height);

}  // namespace styleirl::studio
