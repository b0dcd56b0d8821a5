#include "render/camera.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace styleirl::render {

void OrbitCamera::orbit(float dyaw, float dpitch) {
  yaw = std::remainder(yaw + dyaw, 6.2831853f);
  pitch = std::clamp(pitch + dpitch, 0.02f, 1.5f);
}

void OrbitCamera::pan(float right_m, float up_m) {
  const Eigen::Vector3f forward = (target - eye()).normalized();
  const Eigen::Vector3f right = forward.cross(Eigen::Vector3f::UnitY()).normalized();
  const Eigen::Vector3f up = right.cross(forward);
  target += right * right_m + up * up_m;
}

void OrbitCamera::zoom(float factor) {
  if (!(factor > 0) || !std::isfinite(factor)) return;
  distance = std::clamp(distance * factor, 0.5f, 100.0f);
}

void OrbitCamera::follow(const Eigen::Vector3f& point, float fraction) {
  const float f = std::clamp(fraction, 0.0f, 1.0f);
  target.x() += (point.x() - target.x()) * f;
  target.z() += (point.z() - target.z()) * f;
}

Eigen::Vector3f OrbitCamera::eye() const {
  const Eigen::Vector3f back(std::sin(yaw) * std::cos(pitch), std::sin(pitch),
                             std::cos(yaw) * std::cos(pitch));
  return target + distance * back;
}

Eigen::Matrix4f OrbitCamera::view() const {
  return look_at(eye(), target, Eigen::Vector3f::UnitY());
}

Eigen::Matrix4f OrbitCamera::projection(float aspect) const {
  return perspective(fov_y, aspect, near_plane, far_plane);
}

Ray OrbitCamera::ray_through(float x, float y, float width, float height) const {
  const float aspect = width / std::max(height, 1.0f);
  const float ndc_x = 2.0f * x / std::max(width, 1.0f) - 1.0f;
  const float ndc_y = 1.0f - 2.0f * y / std::max(height, 1.0f);
  const float t = std::tan(fov_y / 2);
  const Eigen::Vector3f forward = (target - eye()).normalized();
  const Eigen::Vector3f right = forward.cross(Eigen::Vector3f::UnitY()).normalized();
  const Eigen::Vector3f up = right.cross(forward);
  Ray ray;
  ray.origin = eye();
  ray.direction = (forward + right * (ndc_x * t * aspect) + up * (ndc_y * t)).normalized();
  return ray;
}

Eigen::Matrix4f look_at(const Eigen::Vector3f& eye, const Eigen::Vector3f& target,
                        const Eigen::Vector3f& up) {
  const Eigen::Vector3f f = (target - eye).normalized();
  const Eigen::Vector3f s = f.cross(up).normalized();
  const Eigen::Vector3f u = s.cross(f);
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4f perspective(float fov_y, float aspect, float near_plane, float far_plane) {
  const float f = 1.0f / std::tan(fov_y / 2);
  Eigen::Matrix4f m = Eigen::Matrix4f::Zero();
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = (far_plane + near_plane) / (near_plane - far_plane);
  m(2, 3) = 2 * far_plane * near_plane / (near_plane - far_plane);
  m(3, 2) = -1;
  return m;
}

std::optional<Eigen::Vector2f> OrbitCamera::project(const Eigen::Vector3f& point, float width,
                                                    float height) const {
  if (!(width > 0) || !(height > 0)) return std::nullopt;
  const Eigen::Vector4f clip = projection(width / height) * view() * point.homogeneous();
  if (clip.w() <= near_plane) return std::nullopt;
  const Eigen::Vector3f ndc = clip.head<3>() / clip.w();
  if ((ndc.head<2>().array().abs() > 1.0f).any()) return std::nullopt;
  return Eigen::Vector2f((ndc.x() + 1) * 0.5f * width, (1 - ndc.y()) * 0.5f * height);
}

}  // namespace styleirl::render
