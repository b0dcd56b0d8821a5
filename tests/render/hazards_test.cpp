// SceneBuilder's scenario hazards (bombs, blasts, floor tiles) and OrbitCamera::project, with no
// display: what each adds, how it changes with its countdown and animation, and bad input
// refused with a message and no change to the scene.

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "render/camera.h"
#include "render/scene_builder.h"

using namespace styleirl;
using namespace styleirl::render;

namespace {

bool same(const Rgb& a, const Rgb& b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

}  // namespace

TEST_CASE("a bomb is a ball with its spark and its countdown, warming as the fuse burns",
          "[render][hazards]") {
  SceneBuilder b;
  REQUIRE(b.add_bomb({0.8f, 3.0f}, 6, 6));
  REQUIRE(b.add_bomb({0.8f, 5.0f}, 1, 6));
  const Scene& s = b.scene();
  REQUIRE(s.balls.size() == 4u);
  REQUIRE(s.labels.size() == 2u);
  CHECK(s.labels[0].text == "6");
  CHECK(s.labels[1].text == "1");
  CHECK(same(s.balls[0].color, kBombColor));                  // just dropped
  CHECK(same(s.balls[2].color, kBombHotColor));               // about to go off
  CHECK(s.balls[0].centre.y() == Approx(s.balls[0].radius));  // landed: on the ground
  CHECK(s.labels[0].at.y() > s.balls[1].centre.y());          // the label above the spark
  // Falling from the sky: high at the start of its drop, lower halfway.
  SceneBuilder d;
  REQUIRE(d.add_bomb({0, 0}, 3, 6, 0.0f));
  REQUIRE(d.add_bomb({0, 0}, 3, 6, 0.5f));
  CHECK(d.scene().balls[0].centre.y() > 2.5f);
  CHECK(d.scene().balls[2].centre.y() < d.scene().balls[0].centre.y());
}

TEST_CASE("a blast grows and fades, then is gone", "[render][hazards]") {
  SceneBuilder b;
  REQUIRE(b.add_blast({1, 1}, 1.0f, 0.1f));
  REQUIRE(b.add_blast({1, 1}, 1.0f, 0.9f));
  REQUIRE(b.add_blast({1, 1}, 1.0f, 1.0f));  // over: nothing
  const Scene& s = b.scene();
  REQUIRE(s.balls.size() == 2u);
  CHECK(s.balls[0].alpha < 1);
  CHECK(s.balls[1].radius > s.balls[0].radius);
  CHECK(s.balls[1].alpha < s.balls[0].alpha);
  CHECK(s.balls[1].radius <= 1.0f);
}

TEST_CASE("a floor tile is calm, warned with its countdown, or a pit with its slab falling",
          "[render][hazards]") {
  SceneBuilder b;
  REQUIRE(b.add_floor_tile({0, 0}, {1, 1}, 9, 3));         // calm
  REQUIRE(b.add_floor_tile({1, 0}, {2, 1}, 3, 3));         // warned
  REQUIRE(b.add_floor_tile({2, 0}, {3, 1}, 1, 3));         // falls next
  REQUIRE(b.add_floor_tile({3, 0}, {4, 1}, 0, 3, 0.3f));   // falling
  REQUIRE(b.add_floor_tile({4, 0}, {5, 1}, -4, 3, 1.0f));  // long gone
  const Scene& s = b.scene();
  REQUIRE(s.tiles.size() == 5u);
  CHECK(same(s.tiles[0].color, kTileColor));
  CHECK(same(s.tiles[1].color, kTileWarnColor));
  CHECK(same(s.tiles[2].color, kTileFallColor));
  CHECK(same(s.tiles[3].color, kPitColor));
  CHECK(same(s.tiles[4].color, kPitColor));
  REQUIRE(s.labels.size() == 2u);
  CHECK(s.labels[0].text == "3");
  CHECK(s.labels[1].text == "1");
  REQUIRE(s.falling.size() == 1u);
  CHECK(s.falling[0].max.y() < 0);  // below the floor
  CHECK(s.falling[0].min.x() > 3.0f);
  CHECK(s.falling[0].max.x() < 4.0f);  // shrinking into its pit
}

TEST_CASE("bad hazards are refused with a message and leave the scene alone", "[render][hazards]") {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  SceneBuilder b;
  CHECK_FALSE(b.add_bomb({nan, 0}, 1, 6));
  CHECK_FALSE(b.add_bomb({0, 0}, 0, 6));
  CHECK_FALSE(b.add_bomb({0, 0}, 1, 0));
  CHECK_FALSE(b.add_bomb({0, 0}, 1, 6, 1.5f));
  CHECK_FALSE(b.add_blast({0, 0}, 0.0f, 0.5f));
  CHECK_FALSE(b.add_blast({0, 0}, 1.0f, -0.1f));
  CHECK_FALSE(b.add_blast({0, nan}, 1.0f, 0.5f));
  CHECK_FALSE(b.add_floor_tile({1, 0}, {0, 1}, 3, 3));
  CHECK_FALSE(b.add_floor_tile({0, 0}, {1, 1}, 0, 3, nan));
  Status s = b.add_bomb({0, 0}, 0, 6);
  REQUIRE_FALSE(s);
  CHECK_THAT(s.error(), Catch::Contains("countdown"));
  CHECK(b.scene().balls.empty());
  CHECK(b.scene().tiles.empty());
  CHECK(b.scene().labels.empty());
  CHECK(b.scene().falling.empty());
}

TEST_CASE("the camera projects a point to the pixel whose ray passes through it",
          "[render][camera]") {
  OrbitCamera c;
  c.target = {1, 0.5f, 2};
  c.yaw = 0.9f;
  c.pitch = 0.5f;
  for (const Eigen::Vector2f& px :
       {Eigen::Vector2f(640, 360), Eigen::Vector2f(100, 600), Eigen::Vector2f(1200, 50)}) {
    const Ray r = c.ray_through(px.x(), px.y(), 1280, 720);
    const std::optional<Eigen::Vector2f> back = c.project(r.origin + 3.0f * r.direction, 1280, 720);
    REQUIRE(back);
    CHECK((*back - px).norm() < 0.05f);
  }
  // Behind the eye: nowhere on the screen.
  CHECK_FALSE(c.project(c.eye() + (c.eye() - c.target), 1280, 720));
  CHECK_FALSE(c.project(c.target, 0, 720));
}
