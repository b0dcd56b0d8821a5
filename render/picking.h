#pragma once
// CPU picking: what of a Scene a ray from the camera hits first. Limbs are capsules, boxes are
// axis-aligned boxes, and the ground is the plane y = 0 within the grid. The viewport turns a
// mouse position into a ray with OrbitCamera::ray_through (the same in logical and device
// pixels, so high-DPI screens pick what they show).

#include <optional>

#include "render/camera.h"
#include "render/scene.h"

namespace styleirl::render {

enum class HitKind { limb, box, ground };

struct Hit {
  HitKind kind = HitKind::ground;
  int index = -1;  // into scene.limbs or scene.boxes; -1 for the ground
  float distance = 0;
  Eigen::Vector3f point = Eigen::Vector3f::Zero();
};

// The nearest hit in front of the ray's origin, or nothing.
std::optional<Hit> pick(const Scene& scene, const Ray& ray);

// Distance along the ray to a capsule / box, or a negative number when it misses.
float ray_capsule(const Ray& ray, const Eigen::Vector3f& a, const Eigen::Vector3f& b, float r);
float ray_box(const Ray& ray, const Eigen::Vector3f& min, const Eigen::Vector3f& max);

}  // namespace styleirl::render
