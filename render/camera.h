#pragma once
// OrbitCamera: a camera looking at a target from yaw/pitch/distance, as in a 3D editor.
// Orbit turns it about the target, pan moves the target in the view plane, zoom scales the
// distance; follow() moves the target smoothly towards a point (the character) so the view
// keeps it in frame. Matrices are OpenGL's conventions (right-handed, clip z in [-1, 1]).
// Plain C++: the viewport widget feeds it mouse deltas, tests drive it directly.

#include <optional>

#include <Eigen/Core>

namespace styleirl::render {

struct Ray {
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();
  Eigen::Vector3f direction = Eigen::Vector3f(0, 0, -1);  // unit length
};

class OrbitCamera {
 public:
  Eigen::Vector3f target = Eigen::Vector3f(0, 0.9f, 0);
  float yaw = 0.6f;     // radians about +Y; 0 looks along -Z
  float pitch = 0.35f;  // radians above the horizon, kept within (0.02, 1.5)
  float distance = 4.5f;
  float fov_y = 0.8f;  // radians
  float near_plane = 0.05f, far_plane = 200.0f;

  // Drags in radians; pan in metres along the view's right and up; zoom by a factor > 0.
  void orbit(float dyaw, float dpitch);
  void pan(float right_m, float up_m);
  void zoom(float factor);
  // Moves the target a fraction (0..1) of the way to point, keeping its height.
  void follow(const Eigen::Vector3f& point, float fraction);

  Eigen::Vector3f eye() const;
  Eigen::Matrix4f view() const;
  Eigen::Matrix4f projection(float aspect) const;
  // The ray through a point of the viewport: x, y in pixels from the top left of a
  // width x height viewport (any consistent unit, logical or device pixels).
  Ray ray_through(float x, float y, float width, float height) const;
  // Where a world point shows in a width x height viewport (pixels from the top left, as
  // ray_through takes them); nullopt when it is behind the eye or outside the view.
  std::optional<Eigen::Vector2f> project(const Eigen::Vector3f& point, float width,
                                         float height) const;
};

Eigen::Matrix4f look_at(const Eigen::Vector3f& eye, const Eigen::Vector3f& target,
                        const Eigen::Vector3f& up);
Eigen::Matrix4f perspective(float fov_y, float aspect, float near_plane, float far_plane);

}  // namespace styleirl::render
