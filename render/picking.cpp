#include "render/picking.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace styleirl::render {

namespace {

float ray_sphere(const Ray& ray, const Eigen::Vector3f& c, float r) {
  const Eigen::Vector3f oc = ray.origin - c;
  const float b = oc.dot(ray.direction);
  const float q = oc.squaredNorm() - r * r;
  const float disc = b * b - q;
  if (disc < 0) return -1;
  const float s = std::sqrt(disc);
  const float t = -b - s;
  return t >= 0 ? t : (-b + s >= 0 ? 0.0f : -1.0f);
}

// The infinite cylinder's hit clipped to the segment's slab, or -1.
float ray_cylinder(const Ray& ray, const Eigen::Vector3f& a, const Eigen::Vector3f& b, float r) {
  const Eigen::Vector3f axis = b - a;
  const float len2 = axis.squaredNorm();
  const Eigen::Vector3f oa = ray.origin - a;
  const float dd = axis.dot(ray.direction), od = axis.dot(oa);
  const float qa = len2 - dd * dd;
  const float qb = len2 * oa.dot(ray.direction) - od * dd;
  const float qc = len2 * oa.squaredNorm() - od * od - r * r * len2;
  if (std::abs(qa) < 1e-12f) return -1;  // parallel to the axis: the end spheres decide
  const float disc = qb * qb - qa * qc;
  if (disc < 0) return -1;
  const float t = (-qb - std::sqrt(disc)) / qa;
  const float along = od + t * dd;
  return (t >= 0 && along > 0 && along < len2) ? t : -1;
}

void keep_nearest(std::optional<Hit>& best, float t, HitKind kind, int index, const Ray& ray) {
  if (t < 0 || (best && best->distance <= t)) return;
  best = Hit{kind, index, t, ray.origin + t * ray.direction};
}

}  // namespace

float ray_capsule(const Ray& ray, const Eigen::Vector3f& a, const Eigen::Vector3f& b, float r) {
  float best = std::numeric_limits<float>::infinity();
  for (float t : {ray_cylinder(ray, a, b, r), ray_sphere(ray, a, r), ray_sphere(ray, b, r)}) {
    if (t >= 0) best = std::min(best, t);
  }
  return std::isfinite(best) ? best : -1.0f;
}

float ray_box(const Ray& ray, const Eigen::Vector3f& min, const Eigen::Vector3f& max) {
  float t0 = 0, t1 = std::numeric_limits<float>::infinity();
  for (int k = 0; k < 3; ++k) {
    const float d = ray.direction[k], o = ray.origin[k];
    if (std::abs(d) < 1e-12f) {
      if (o < min[k] || o > max[k]) return -1;
      continue;
    }
    float near_t = (min[k] - o) / d, far_t = (max[k] - o) / d;
    if (near_t > far_t) std::swap(near_t, far_t);
    t0 = std::max(t0, near_t);
    t1 = std::min(t1, far_t);
    if (t0 > t1) return -1;
  }
  return t0;
}

std::optional<Hit> pick(const Scene& scene, const Ray& ray) {
  std::optional<Hit> best;
  for (size_t i = 0; i < scene.limbs.size(); ++i) {
    const Limb& l = scene.limbs[i];
    keep_nearest(best, ray_capsule(ray, l.a, l.b, l.radius), HitKind::limb, static_cast<int>(i),
                 ray);
  }
  for (size_t i = 0; i < scene.boxes.size(); ++i) {
    const Box& b = scene.boxes[i];
    keep_nearest(best, ray_box(ray, b.min, b.max), HitKind::box, static_cast<int>(i), ray);
  }
  if (std::abs(ray.direction.y()) > 1e-9f) {
    const float t = -ray.origin.y() / ray.direction.y();
    const Eigen::Vector3f p = ray.origin + t * ray.direction;
    const float e = scene.grid.extent();
    const bool inside = std::abs(p.x() - scene.grid.centre.x()) <= e &&
                        std::abs(p.z() - scene.grid.centre.y()) <= e;
    if (inside) keep_nearest(best, t, HitKind::ground, -1, ray);
  }
  return best;
}

}  // namespace styleirl::render
