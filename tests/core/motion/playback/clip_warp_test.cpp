// Clip warping: the warped end lands exactly on the grid cell centre and angle slot, the first
// frame and the pose's continuity are kept, bounds are enforced, and poses can be sampled at
// any time in the clip.

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "core/motion/base/forward_kinematics.h"
#include "core/motion/generator/starter_library.h"
#include "core/motion/graph/motion_library.h"
#include "core/motion/playback/clip_warp.h"
#include "tests/core/motion/motion_test_util.h"

using namespace styleirl;

namespace {

constexpr double kPi = std::numbers::pi;

RootMotion raw_root(const Motion& m) {
  RootMotionParams raw;
  raw.heading_window_s = 0;
  return extract_root_motion(m, find_joint_roles(m.skeleton), raw);
}

}  // namespace

TEST_CASE("snapping picks the nearest cell centre and slot", "[motion][warp]") {
  Displacement own;
  own.dx = 0.1;
  own.dz = 1.13;
  own.dtheta = 0.4;
  const Displacement t = snap_to_grid(own, 0, 0.5, kPi / 12);
  CHECK(t.dx == Approx(0).margin(1e-12));
  CHECK(t.dz == Approx(1.0));
  CHECK(t.dtheta == Approx(kPi / 6));  // 0.4 rad is nearest the 30 degree slot
  // Facing +X (slot 90 degrees), forward is world +X: 1.13 m forward lands on x = 1.0.
  const Displacement turned = snap_to_grid(own, kPi / 2, 0.5, kPi / 12);
  CHECK(turned.dz == Approx(1.0));
  CHECK(turned.dx == Approx(0).margin(1e-12));
}

TEST_CASE("warps beyond their bounds are refused", "[motion][warp]") {
  Displacement own, far, turned;
  own.dz = 1.0;
  far.dz = 1.4;
  turned.dz = 1.0;
  turned.dtheta = 0.5;
  Result<ClipWarp> a = make_warp(own, far, 0);
  REQUIRE_FALSE(a.ok());
  CHECK(a.error().rfind("the warp moves the clip's end by 0.4", 0) == 0);
  Result<ClipWarp> b = make_warp(own, turned, 0);
  REQUIRE_FALSE(b.ok());
  CHECK(b.error().find("turns the clip's end") != std::string::npos);
  WarpBounds loose;
  loose.translation_m = 0.5;
  loose.rotation_rad = 1;
  CHECK(make_warp(own, far, 0, loose).ok());
  CHECK(make_warp(own, turned, 0, loose).ok());
}

TEST_CASE("warped starter clips end exactly on the grid, their start and continuity kept",
          "[motion][warp]") {
  // 0.2 m cells and 15 degree slots: the nearest centre is at most 0.14 m and 7.5 degrees away,
  // within the default bounds.
  const double cell = 0.2, slot = kPi / 12;
  int warped_clips = 0;
  for (const GaitSpec& spec : starter_clip_specs()) {
    Motion m = make_gait_clip(spec, kStarterFps);
    REQUIRE(normalize_motion(m).ok());  // starts on the origin facing +Z: a cell centre, slot 0
    const RootMotion root = raw_root(m);
    const int n = m.num_frames;
    const Displacement own = displacement(root, 0, n - 1);
    const Displacement target = snap_to_grid(own, root.raw_heading[0], cell, slot);
    Result<ClipWarp> warp = make_warp(own, target, root.raw_heading[0]);
    INFO(spec.name);
    REQUIRE(warp.ok());
    const Motion w = warp_clip(m, {0, 0, n - 1}, *warp);
    REQUIRE(w.validate().ok());
    const RootMotion wr = raw_root(w);
    // The end on a cell centre and a slot.
    const Eigen::Vector2d end = wr.ground[n - 1] - wr.ground[0];
    CHECK(std::remainder(end.x(), cell) == Approx(0).margin(1e-9));
    CHECK(std::remainder(end.y(), cell) == Approx(0).margin(1e-9));
    CHECK(std::remainder(wr.raw_heading[n - 1], slot) == Approx(0).margin(1e-6));
    // The first frame untouched; the body is the same pose all along (only the root moves).
    const std::vector<Eigen::Vector3d> a = world_positions(m), b = world_positions(w);
    const size_t J = static_cast<size_t>(m.num_joints());
    for (size_t j = 0; j < J; ++j) CHECK((a[j] - b[j]).norm() < 1e-12);
    // Continuity: frame-to-frame steps change by at most the correction's share per frame.
    // (The turn moves a joint by its distance from the clip's starting root per radian.)
    double lever = 0;
    for (const Eigen::Vector3d& p : a) lever = std::max(lever, (p - a[0]).norm());
    const double share = 1.5 * (warp->delta.norm() + lever * std::abs(warp->dtheta)) / (n - 1);
    for (int f = 1; f < n; ++f) {
      for (size_t j = 0; j < J; ++j) {
        const Eigen::Vector3d step_a = a[f * J + j] - a[(f - 1) * J + j];
        const Eigen::Vector3d step_b = b[f * J + j] - b[(f - 1) * J + j];
        // (and the turned path turns each step by up to |dtheta|).
        REQUIRE((step_a - step_b).norm() <= share + std::abs(warp->dtheta) * step_a.norm() + 1e-9);
      }
    }
    ++warped_clips;
  }
  CHECK(warped_clips >= 40);
}

TEST_CASE("poses can be sampled between frames", "[motion][warp]") {
  Motion m = testing::make_biped(3, 10);
  m.root_translations[1] = Eigen::Vector3d(0, 0.9, 1);
  m.frame_rotations(1)[1] = Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitX());
  std::vector<Eigen::Quaterniond> q(m.num_joints());
  Eigen::Vector3d root;
  sample_pose(m, 0.1, q, root);  // exactly frame 1
  CHECK(root.isApprox(Eigen::Vector3d(0, 0.9, 1)));
  CHECK(q[1].angularDistance(m.frame_rotations(1)[1]) < 1e-12);
  sample_pose(m, 0.05, q, root);  // halfway between frames 0 and 1
  CHECK(root.isApprox(Eigen::Vector3d(0, 0.9, 0.5)));
  CHECK(q[1].angularDistance(Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitX()))) <
        1e-9);
  sample_pose(m, 99, q, root);  // clamped to the last frame
  CHECK(root.isApprox(m.root_translations[2]));
}
