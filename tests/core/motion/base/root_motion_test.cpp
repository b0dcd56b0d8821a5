// Root motion on the ground plane: per-frame position and heading, and a clip's (dx, dz,
// dtheta) in its start frame, on synthetic takes with known answers and on real takes
// against SOURCES.md.

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "core/motion/base/joint_roles.h"
#include "core/motion/base/root_motion.h"
#include "core/motion/graph/motion_library.h"
#include "tests/core/motion/motion_test_util.h"

using namespace styleirl;
using styleirl::testing::make_biped;
using styleirl::testing::yaw;

namespace {

constexpr double kPi = std::numbers::pi;

// A biped whose root follows position(t) and faces heading(t), t in seconds.
template <typename Position, typename Heading>
Motion moving_biped(int frames, double fps, Position position, Heading heading) {
  Motion m = make_biped(frames, fps);
  for (int f = 0; f < frames; ++f) {
    const double t = f / fps;
    m.root_translations[f] = position(t);
    m.frame_rotations(f)[0] = yaw(heading(t));
  }
  return m;
}

RootMotion root_of(const Motion& m, double window_s = 0) {
  RootMotionParams params;
  params.heading_window_s = window_s;
  return extract_root_motion(m, find_joint_roles(m.skeleton), params);
}

}  // namespace

TEST_CASE("angles wrap and vectors turn into the facing frame", "[motion][root_motion]") {
  CHECK(wrap_angle(0) == 0);
  CHECK(wrap_angle(kPi) == Approx(kPi));
  CHECK(wrap_angle(-kPi) == Approx(kPi));
  CHECK(wrap_angle(3 * kPi / 2) == Approx(-kPi / 2));
  CHECK(wrap_angle(-5 * kPi / 2) == Approx(-kPi / 2));
  // Facing +X (heading pi/2), a step along +X is forward, along -Z is to the left.
  const Eigen::Vector2d forward = to_facing_frame({1, 0}, kPi / 2);
  CHECK(forward.x() == Approx(0).margin(1e-12));
  CHECK(forward.y() == Approx(1));
  const Eigen::Vector2d left = to_facing_frame({0, -1}, kPi / 2);
  CHECK(left.x() == Approx(1));
  CHECK(left.y() == Approx(0).margin(1e-12));
}

TEST_CASE("a straight walk forward, backward and sideways", "[motion][root_motion]") {
  struct Case {
    double heading;  // facing
    double vx, vz;   // world velocity
    double dx, dz;   // expected in the start frame after 2 s
  };
  const std::vector<Case> cases = {{0, 0, 1.2, 0, 2.4},
                                   {kPi / 2, 1, 0, 0, 2},
                                   {0, 0, -0.8, 0, -1.6},
                                   {0, 0.5, 0, 1, 0},
                                   {kPi, 0.5, 0, -1, 0}};
  for (const Case& c : cases) {
    const Eigen::Vector3d v(c.vx, 0, c.vz);
    const Motion m = moving_biped(
        61, 30, [&](double t) -> Eigen::Vector3d { return Eigen::Vector3d(1, 0.9, 2) + t * v; },
        [&](double) { return c.heading; });
    const RootMotion r = root_of(m, 1.0);
    INFO("heading " << c.heading << " v " << v.transpose());
    CHECK(r.raw_heading[0] == Approx(c.heading).margin(1e-9));
    const Displacement d = displacement(r, 0, 60);
    CHECK(d.dx == Approx(c.dx).margin(1e-9));
    CHECK(d.dz == Approx(c.dz).margin(1e-9));
    CHECK(d.dtheta == Approx(0).margin(1e-9));
    CHECK(ground_distance(r, 0, 60) == Approx(2 * v.norm()));
  }
}

TEST_CASE("a quarter circle to the right", "[motion][root_motion]") {
  // Facing +Z, the character's left is +X. Radius 2 m around (-2, 0): from the origin facing
  // +Z to (-2, 2) facing -X, a right turn: dtheta = -pi/2, dx = -2 (right), dz = 2.
  const double radius = 2;
  const Motion m = moving_biped(
      91, 30,
      [&](double t) {
        const double a = t / 3 * kPi / 2;
        return Eigen::Vector3d(-radius + radius * std::cos(a), 0.9, radius * std::sin(a));
      },
      [&](double t) { return -t / 3 * kPi / 2; });
  const RootMotion r = root_of(m);
  const Displacement d = displacement(r, 0, 90);
  CHECK(d.dtheta == Approx(-kPi / 2).margin(1e-9));
  CHECK(d.dx == Approx(-radius).margin(1e-9));
  CHECK(d.dz == Approx(radius).margin(1e-9));
}

TEST_CASE("a full turn in place reads 2 pi, not 0", "[motion][root_motion]") {
  const Motion m = moving_biped(
      121, 30, [](double) { return Eigen::Vector3d(0, 0.9, 0); },
      [](double t) { return 2 * kPi * t / 4; });
  const RootMotion r = root_of(m);
  CHECK(displacement(r, 0, 120).dtheta == Approx(2 * kPi).margin(1e-9));
  CHECK(displacement(r, 0, 60).dtheta == Approx(kPi).margin(1e-9));
  CHECK(ground_distance(r, 0, 120) == Approx(0).margin(1e-12));
}

TEST_CASE("smoothing removes a pelvis swing but keeps a turn's total", "[motion][root_motion]") {
  // Heading swings +-8 degrees once a second on top of a steady 30 degrees per second turn.
  const Motion m = moving_biped(
      241, 60, [](double t) { return Eigen::Vector3d(0, 0.9, t); },
      [](double t) { return kPi / 6 * t + 0.14 * std::sin(2 * kPi * t); });
  const RootMotion smooth = root_of(m, 1.0);
  // Away from the ends, the window covers whole swings.
  for (int f = 60; f <= 180; f += 10) {
    CHECK(smooth.heading[f] == Approx(kPi / 6 * f / 60.0).margin(0.01));
  }
}

TEST_CASE("real takes: travel, speed and the 05_01 turn match SOURCES.md",
          "[motion][root_motion][mocap]") {
  STYLEIRL_REQUIRE_MOCAP();
  struct Case {
    const char* file;
    double speed_mps;  // SOURCES.md's "about" speed
  };
  for (const Case& c : {Case{"cmu_daz/16_15.bvh", 1.1}, Case{"cmu_daz/16_36.bvh", 2.65},
                        Case{"cmu_daz/07_03.bvh", 1.0}, Case{"cmu_daz/07_06.bvh", 1.2},
                        Case{"cmu_daz/08_08.bvh", 1.75}}) {
    Result<Motion> m = load_motion(testing::mocap(c.file));
    REQUIRE(m.ok());
    const RootMotion r = extract_root_motion(*m, find_joint_roles(m->skeleton));
    INFO(c.file);
    CHECK(ground_distance(r, 0, m->num_frames - 1) / m->seconds() ==
          Approx(c.speed_mps).epsilon(0.1));
    // A straight walk: forward, hardly sideways, hardly turning.
    const Displacement d = displacement(r, 0, m->num_frames - 1);
    CHECK(d.dz > 3.0);
    CHECK(std::abs(d.dx) < 0.15 * d.dz);
    CHECK(std::abs(d.dtheta) < 0.2);
  }
  Result<Motion> turn = load_motion(testing::mocap("cmu_daz/05_01.bvh"));
  REQUIRE(turn.ok());
  const RootMotion r = extract_root_motion(*turn, find_joint_roles(turn->skeleton));
  // "a gradual turn of about 50 degrees in heading, then slows down".
  const double dtheta = displacement(r, 0, turn->num_frames - 1).dtheta * 180 / kPi;
  CHECK(std::abs(dtheta) == Approx(50).margin(15));
  // The backward dribble travels backward, the sideways one to the side.
  Result<Motion> back = load_motion(testing::mocap("cmu_iclone/006_06.bvh"));
  REQUIRE(back.ok());
  const Displacement db = displacement(extract_root_motion(*back, find_joint_roles(back->skeleton)),
                                       0, back->num_frames - 1);
  CHECK(db.dz < -3.5);
  Result<Motion> side = load_motion(testing::mocap("cmu_iclone/006_08.bvh"));
  REQUIRE(side.ok());
  const Displacement ds = displacement(extract_root_motion(*side, find_joint_roles(side->skeleton)),
                                       0, side->num_frames - 1);
  CHECK(std::abs(ds.dx) > 2.5);
  CHECK(std::abs(ds.dx) > 2 * std::abs(ds.dz));
}
