// SceneBuilder: characters become one limb per bone, coloured by side; bad input is refused
// with a message and leaves the scene as it was; obstacles and goals are checked.

#include <catch2/catch.hpp>

#include <cmath>
#include <iterator>
#include <limits>
#include <vector>

#include "core/motion/base/forward_kinematics.h"
#include "render/meshes.h"
#include "render/scene_builder.h"

using namespace styleirl;
using namespace styleirl::render;

namespace {

// Hips, a spine with a head, and a two-joint leg on each side.
Skeleton small_skeleton() {
  Skeleton s;
  s.add_joint("Hips", -1, {0, 0, 0});
  const int spine = s.add_joint("Spine", 0, {0, 0.3, 0});
  const int head = s.add_joint("Head", spine, {0, 0.4, 0});
  s.add_joint("Head_end", head, {0, 0.2, 0}, Eigen::Quaterniond::Identity(), true);
  const int lu = s.add_joint("LeftUpLeg", 0, {0.1, -0.05, 0});
  const int ll = s.add_joint("LeftLeg", lu, {0, -0.45, 0});
  s.add_joint("LeftFoot", ll, {0, -0.45, 0});
  const int ru = s.add_joint("RightUpLeg", 0, {-0.1, -0.05, 0});
  const int rl = s.add_joint("RightLeg", ru, {0, -0.45, 0});
  s.add_joint("RightFoot", rl, {0, -0.45, 0});
  return s;
}

bool same(const Rgb& a, const Rgb& b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

}  // namespace

TEST_CASE("a character gives one limb per bone, from parent to child") {
  const Skeleton s = small_skeleton();
  std::vector<Eigen::Vector3d> p = rest_positions(s);
  for (Eigen::Vector3d& v : p) v.y() += 1.0;
  SceneBuilder b;
  REQUIRE(b.add_character(s, p, 3).ok());
  const Scene& scene = b.scene();
  REQUIRE(scene.limbs.size() == static_cast<size_t>(s.num_joints() - 1));
  for (const Limb& l : scene.limbs) {
    CHECK(l.character == 3);
    CHECK((l.b - p[l.joint].cast<float>()).norm() < 1e-6f);
    CHECK((l.a - p[s.parents[l.joint]].cast<float>()).norm() < 1e-6f);
    CHECK(l.radius > 0.0f);
  }
}

TEST_CASE("limbs are coloured by side, the trunk grey, and the head is thickest") {
  const Skeleton s = small_skeleton();
  SceneBuilder b;
  REQUIRE(b.add_character(s, rest_positions(s)).ok());
  float head_radius = 0, max_other = 0;
  for (const Limb& l : b.scene().limbs) {
    const std::string& name = s.names[l.joint];
    if (name.rfind("Left", 0) == 0) CHECK(same(l.color, kLeftColor));
    if (name.rfind("Right", 0) == 0) CHECK(same(l.color, kRightColor));
    if (name == "Spine") CHECK(same(l.color, kTrunkColor));
    if (name == "Head_end") {
      head_radius = l.radius;
    } else {
      max_other = std::max(max_other, l.radius);
    }
  }
  CHECK(head_radius > max_other);
}

TEST_CASE("a zero-length bone draws nothing") {
  Skeleton s = small_skeleton();
  s.add_joint("Twist", 1, {0, 0, 0});
  SceneBuilder b;
  REQUIRE(b.add_character(s, rest_positions(s)).ok());
  CHECK(b.scene().limbs.size() == static_cast<size_t>(s.num_joints() - 2));
}

TEST_CASE("bad characters are refused and leave the scene alone") {
  const Skeleton s = small_skeleton();
  SceneBuilder b;
  std::vector<Eigen::Vector3d> p = rest_positions(s);
  p.pop_back();
  Status wrong_size = b.add_character(s, p);
  REQUIRE_FALSE(wrong_size.ok());
  CHECK(wrong_size.error().find("joint positions") != std::string::npos);
  p = rest_positions(s);
  p[4].x() = std::nan("");
  Status not_finite = b.add_character(s, p);
  REQUIRE_FALSE(not_finite.ok());
  CHECK(not_finite.error().find("LeftUpLeg") != std::string::npos);
  CHECK(b.scene().limbs.empty());
}

TEST_CASE("obstacles and goals are checked") {
  SceneBuilder b;
  CHECK(b.add_obstacle({0, 0, 0}, {1, 1, 1}, 7).ok());
  CHECK_FALSE(b.add_obstacle({0, 0, 0}, {1, 0, 1}, 8).ok());  // no height
  CHECK_FALSE(b.add_obstacle({0, 0, 0}, {1, 1, std::nanf("")}, 9).ok());
  CHECK(b.add_goal({2, 2}, {3, 4}, 1).ok());
  CHECK_FALSE(b.add_goal({2, 2}, {1, 4}, 2).ok());
  const Scene& scene = b.scene();
  REQUIRE(scene.boxes.size() == 2);
  CHECK(scene.boxes[0].item == 7);
  CHECK(scene.boxes[0].kind == BoxKind::obstacle);
  CHECK(scene.boxes[1].kind == BoxKind::goal);
  CHECK(scene.boxes[1].min.x() == 2.0f);
  CHECK(scene.boxes[1].max.z() == 4.0f);
}

TEST_CASE("unit meshes: whole triangles, unit normals, on the unit shapes") {
  for (const std::vector<float>& m : {sphere_mesh(8, 12), cylinder_mesh(14), cube_mesh()}) {
    REQUIRE(m.size() % 18 == 0);  // whole triangles of six floats a vertex
    for (size_t v = 0; v < m.size(); v += 6) {
      const Eigen::Vector3f n(m[v + 3], m[v + 4], m[v + 5]);
      CHECK(std::abs(n.norm() - 1.0f) < 1e-5f);
    }
  }
  const std::vector<float> sphere = sphere_mesh(8, 12);
  CHECK(sphere.size() == 8 * 12 * 6 * 6);
  for (size_t v = 0; v < sphere.size(); v += 6) {
    CHECK(std::abs(Eigen::Vector3f(sphere[v], sphere[v + 1], sphere[v + 2]).norm() - 1) < 1e-5f);
  }
  CHECK(cube_mesh().size() == 6 * 2 * 3 * 6);
}

TEST_CASE("grid lines: minor and major lines split the grid") {
  Grid g;
  g.cell = 0.5f;
  g.half_cells = 8;
  g.major_every = 4;
  // Each index gives two lines (along x and along z) of two vertices of six floats.
  const size_t major = grid_lines(g, true).size() / 24, minor = grid_lines(g, false).size() / 24;
  CHECK(major == 5);  // -8, -4, 0, 4, 8
  CHECK(major + minor == 17);
}

TEST_CASE("SceneBuilder adds floor paths and refuses bad ones", "[render]") {
  using styleirl::render::SceneBuilder;
  SceneBuilder b;
  const std::vector<Eigen::Vector2f> path = {{0, 0}, {1, 0}, {1, 1}};
  REQUIRE(b.add_path(path, styleirl::render::kControllerPathColor, 0.1f));
  REQUIRE(b.scene().paths.size() == 1);
  CHECK(b.scene().paths[0].points.size() == 3);
  const std::vector<Eigen::Vector2f> one = {{0, 0}};
  CHECK_THAT(b.add_path(one, {}, 0.1f).error(), Catch::Contains("two points"));
  CHECK_THAT(b.add_path(path, {}, 0.0f).error(), Catch::Contains("width"));
  const std::vector<Eigen::Vector2f> nan = {{0, 0}, {std::nanf(""), 1}};
  CHECK_THAT(b.add_path(nan, {}, 0.1f).error(), Catch::Contains("not finite"));
  CHECK(b.scene().paths.size() == 1);
}

TEST_CASE("SceneBuilder colours a heat map from low to high and skips cells without a value",
          "[render]") {
  using namespace styleirl::render;
  SceneBuilder b;
  const float inf = std::numeric_limits<float>::infinity();
  const std::vector<float> values = {0.0f, 1.0f, -inf, 10.0f, 5.0f, std::nanf("")};
  REQUIRE(b.add_heat_map(values, 3, 2, 0.5f, Eigen::Vector2f(1, 2)));
  const std::vector<FloorTile>& t = b.scene().tiles;
  REQUIRE(t.size() == 4);
  auto same = [](const Rgb& a, const Rgb& c) { return a.r == c.r && a.g == c.g && a.b == c.b; };
  CHECK(same(t[0].color, kHeatColors[0]));                           // the lowest
  CHECK(same(t[2].color, kHeatColors[std::size(kHeatColors) - 1]));  // the highest
  CHECK(t[2].min.isApprox(Eigen::Vector2f(1.0f, 2.5f)));             // cell (0, 1)
  CHECK(t[2].max.isApprox(Eigen::Vector2f(1.5f, 3.0f)));
  CHECK_THAT(b.add_heat_map(values, 2, 2, 0.5f, {}).error(), Catch::Contains("6 values for 2 x 2"));
  CHECK_FALSE(b.add_heat_map(values, 3, 2, 0.0f, {}));
}

TEST_CASE("A floor ribbon covers its path at its width", "[render]") {
  using namespace styleirl::render;
  std::vector<float> v;
  append_ribbon({{0, 0}, {1, 0}, {1, 0}, {1, 1}}, 0.2f, 0.01f, v);
  REQUIRE(v.size() == 2u * 6u * 6u);  // two segments (the repeated point skipped), two triangles
  for (size_t i = 0; i < v.size(); i += 6) {
    CHECK(v[i + 1] == 0.01f);
    CHECK(v[i + 4] == 1.0f);  // normal +Y
    // Every corner lies within the mitre's reach of the path's box.
    CHECK(v[i] >= -0.15f);
    CHECK(v[i] <= 1.15f);
    CHECK(v[i + 2] >= -0.15f);
    CHECK(v[i + 2] <= 1.15f);
  }
  // The first corners are 0.1 m to either side of the start.
  CHECK(std::abs(std::abs(v[2]) - 0.1f) < 1e-5f);
  v.clear();
  append_ribbon({{0, 0}}, 0.2f, 0, v);
  CHECK(v.empty());
}
