// CPU picking and the orbit camera: rays through the viewport hit what is drawn there, the
// nearest thing wins, misses give nothing, and the camera's matrices agree with its rays.

#include <catch2/catch.hpp>

#include <cmath>

#include <Eigen/Geometry>

#include "render/camera.h"
#include "render/picking.h"

using namespace styleirl::render;

namespace {

Ray ray(Eigen::Vector3f origin, Eigen::Vector3f direction) {
  return Ray{origin, direction.normalized()};
}

Scene one_limb_and_box() {
  Scene s;
  s.limbs.push_back(Limb{{0, 0.5f, 0}, {0, 1.5f, 0}, 0.1f, {}, 0, 4});
  s.boxes.push_back(Box{{2, 0, -0.5f}, {3, 1, 0.5f}, {}, BoxKind::obstacle, 9});
  return s;
}

}  // namespace

TEST_CASE("a ray through a limb hits its surface") {
  const Scene s = one_limb_and_box();
  const std::optional<Hit> hit = pick(s, ray({0, 1, 5}, {0, 0, -1}));
  REQUIRE(hit);
  CHECK(hit->kind == HitKind::limb);
  CHECK(hit->index == 0);
  CHECK(hit->distance == Approx(4.9f).margin(1e-4));
  CHECK(hit->point.z() == Approx(0.1f).margin(1e-4));
}

TEST_CASE("a limb's rounded end is hit past the segment") {
  const Scene s = one_limb_and_box();
  const std::optional<Hit> top = pick(s, ray({0, 10, 0}, {0, -1, 0}));
  REQUIRE(top);
  CHECK(top->kind == HitKind::limb);
  CHECK(top->point.y() == Approx(1.6f).margin(1e-4));
}

TEST_CASE("a ray through a box hits its near face") {
  const Scene s = one_limb_and_box();
  const std::optional<Hit> hit = pick(s, ray({2.5f, 0.5f, 5}, {0, 0, -1}));
  REQUIRE(hit);
  CHECK(hit->kind == HitKind::box);
  CHECK(hit->index == 0);
  CHECK(hit->point.z() == Approx(0.5f).margin(1e-4));
}

TEST_CASE("the nearest hit wins") {
  Scene s = one_limb_and_box();
  // Looking along +X from the left: the limb at x = 0 is in front of the box at x = 2.
  std::optional<Hit> hit = pick(s, ray({-5, 0.8f, 0}, {1, 0, 0}));
  REQUIRE(hit);
  CHECK(hit->kind == HitKind::limb);
  // From the right the box comes first.
  hit = pick(s, ray({8, 0.8f, 0}, {-1, 0, 0}));
  REQUIRE(hit);
  CHECK(hit->kind == HitKind::box);
  CHECK(hit->point.x() == Approx(3.0f).margin(1e-4));
}

TEST_CASE("the ground is hit inside the grid only, and misses give nothing") {
  Scene s;
  s.grid.cell = 0.5f;
  s.grid.half_cells = 4;  // 2 m each side
  const std::optional<Hit> inside = pick(s, ray({1, 3, 1}, {0.2f, -1, 0.1f}));
  REQUIRE(inside);
  CHECK(inside->kind == HitKind::ground);
  CHECK(inside->point.y() == Approx(0).margin(1e-5));
  CHECK(inside->point.x() == Approx(1.6f).margin(1e-4));
  CHECK_FALSE(pick(s, ray({5, 3, 0}, {0, -1, 0})));  // beyond the grid
  CHECK_FALSE(pick(s, ray({0, 3, 0}, {0, 1, 0})));   // looking up
  CHECK_FALSE(pick(s, ray({0, 3, 0}, {1, 0, 0})));   // parallel to the ground
}

TEST_CASE("things behind the ray's origin are not hit") {
  const Scene s = one_limb_and_box();
  CHECK_FALSE(pick(s, ray({0, 1, 5}, {0, 0, 1})));
  CHECK(ray_box(ray({2.5f, 0.5f, 5}, {0, 0, 1}), {2, 0, -0.5f}, {3, 1, 0.5f}) < 0);
  CHECK(ray_capsule(ray({0, 1, 5}, {0, 0, 1}), {0, 0.5f, 0}, {0, 1.5f, 0}, 0.1f) < 0);
}

TEST_CASE("the camera's centre ray points at its target, and corners project back") {
  OrbitCamera cam;
  cam.target = {1, 0.9f, -2};
  cam.yaw = 0.7f;
  cam.pitch = 0.4f;
  cam.distance = 5;
  const Ray centre = cam.ray_through(640, 360, 1280, 720);
  CHECK((centre.origin - cam.eye()).norm() < 1e-5f);
  CHECK((centre.direction - (cam.target - cam.eye()).normalized()).norm() < 1e-5f);
  // A ray through a pixel, pushed through view and projection, lands on that pixel.
  const Ray r = cam.ray_through(100, 600, 1280, 720);
  const Eigen::Vector3f p = r.origin + 3.0f * r.direction;
  const Eigen::Vector4f clip = cam.projection(1280.0f / 720.0f) * cam.view() * p.homogeneous();
  const float x = (clip.x() / clip.w() + 1) * 0.5f * 1280,
              y = (1 - clip.y() / clip.w()) * 0.5f * 720;
  CHECK(x == Approx(100).margin(0.01));
  CHECK(y == Approx(600).margin(0.01));
  // The same point of a high-DPI viewport (twice the pixels) gives the same ray.
  const Ray hi = cam.ray_through(200, 1200, 2560, 1440);
  CHECK((hi.direction - r.direction).norm() < 1e-6f);
}

TEST_CASE("orbit keeps the camera above the ground, zoom stays in range, follow keeps height") {
  OrbitCamera cam;
  cam.orbit(0, 10);
  CHECK(cam.pitch <= 1.5f);
  cam.orbit(0, -10);
  CHECK(cam.pitch >= 0.02f);
  CHECK(cam.eye().y() > cam.target.y());
  cam.zoom(1e-6f);
  CHECK(cam.distance >= 0.5f);
  cam.zoom(-1);  // ignored
  CHECK(cam.distance >= 0.5f);
  const float height = cam.target.y();
  cam.follow({4, 0, 8}, 0.5f);
  CHECK(cam.target.x() == Approx(2));
  CHECK(cam.target.z() == Approx(4));
  CHECK(cam.target.y() == height);
}
