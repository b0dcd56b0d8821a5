#pragma once
// What the environment editing tests share: where a world point shows in a viewport of w x h
// pixels, through the camera's own view and projection matrices (the way the renderer draws).

#include <Eigen/Core>
#include <QPointF>

#include "render/camera.h"

namespace styleirl::studio::testing {

inline QPointF screen_of(const render::OrbitCamera& camera, const Eigen::Vector3f& p, float w,
                         float h) {
  const Eigen::Vector4f clip =
      camera.projection(w / h) * camera.view() * Eigen::Vector4f(p.x(), p.y(), p.z(), 1.0f);
  const float x = clip.x() / clip.w(), y = clip.y() / clip.w();
  return {0.5 * (x + 1.0) * w, 0.5 * (1.0 - y) * h};
}

// A camera looking down at the middle of a map of size_x x size_z metres, from high above.
inline render::OrbitCamera top_camera(float size_x, float size_z) {
  render::OrbitCamera c;
  c.target = Eigen::Vector3f(0.5f * size_x, 0.0f, 0.5f * size_z);
  c.yaw = 0.0f;
  c.pitch = 1.2f;
  c.distance = 1.6f * std::max(size_x, size_z);
  return c;
}

}  // namespace styleirl::studio::testing
