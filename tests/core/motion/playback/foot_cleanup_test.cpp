// Foot-skate cleanup: on clips warped to the warp bounds and across every cross-take
// transition of the starter graph, planted feet slide measurably before cleanup and less than
// 1 cm after; an unedited clip is left as it is; pins hold exactly on a sliding synthetic
// biped, with the correction fading out around each stance; bad inputs give one clear error.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "core/motion/base/forward_kinematics.h"
#include "core/motion/playback/clip_path.h"
#include "core/motion/playback/foot_cleanup.h"
#include "tests/core/motion/motion_test_util.h"
#include "tests/core/motion/path_test_util.h"

using namespace styleirl;

namespace {

struct Slides {
  FootSlide before, after;
  FootCleanupReport report;
  double step_before = 0, step_after = 0;  // largest per-frame joint motion
};

Slides slides(std::span<const Motion> takes, const std::vector<PathClip>& path) {
  const testing::RawAndCleaned p = testing::build_raw_and_cleaned(takes, path);
  return {testing::path_foot_slide(p.raw), testing::path_foot_slide(p.cleaned), p.cleaned.cleanup(),
          testing::max_joint_step(p.raw.motion(), 0, p.raw.num_frames()),
          testing::max_joint_step(p.cleaned.motion(), 0, p.cleaned.num_frames())};
}

double median(std::vector<double> x) {
  std::sort(x.begin(), x.end());
  return x[x.size() / 2];
}

// The ankle's world positions of a foot over all frames.
std::vector<Eigen::Vector3d> ankle_track(const Motion& m, int foot) {
  const std::vector<Eigen::Vector3d> p = world_positions(m);
  std::vector<Eigen::Vector3d> out;
  for (int f = 0; f < m.num_frames; ++f) out.push_back(p[f * m.num_joints() + foot]);
  return out;
}

}  // namespace

TEST_CASE("warped starter clips: feet slide before cleanup, under 1 cm after",
          "[motion][cleanup]") {
  const testing::LoadedLibrary& l = testing::starter();
  const WarpBounds bounds;
  std::vector<double> before;
  double after = 0, step = 0;
  int clips = 0;
  for (int c = 0; c < static_cast<int>(l.ranges.size()); ++c) {
    if (l.lib.clips[c].tags.label() == "stand") continue;  // no travel to warp
    for (const double sign : {1.0, -1.0}) {
      // At the bounds: the end moved 0.15 m sideways and turned 15 degrees.
      PathClip p;
      p.range = l.ranges[c];
      p.warp =
          ClipWarp{Eigen::Vector2d(sign * bounds.translation_m, 0), sign * bounds.rotation_rad};
      const Slides s = slides(l.lib.motions, {p});
      before.push_back(s.before.max_m);
      after = std::max(after, s.after.max_m);
      step = std::max(step, s.step_after / std::max(s.step_before, testing::kStillStep));
      CHECK(s.report.unreached == 0);
      ++clips;
    }
  }
  INFO(clips << " warped clips: foot slide before cleanup median " << median(before) << " m, worst "
             << *std::max_element(before.begin(), before.end()) << " m; after, worst " << after
             << " m; joint step after / before cleanup, worst " << step);
  CHECK(clips > 150);
  CHECK(step < 2.5);
  CHECK(median(before) > 0.01);
  CHECK(after < 0.01);
}

TEST_CASE("starter transitions: feet slide before cleanup, under 1 cm after", "[motion][cleanup]") {
  const testing::LoadedLibrary& l = testing::starter();
  std::vector<double> before;
  double after = 0, drop = 0;
  int unreached = 0;
  for (const auto& [i, j] : testing::cross_take_edges(l)) {
    const std::vector<int> pair = {i, j};
    const Slides s = slides(l.lib.motions, *path_of_clips(l.ranges, pair));
    before.push_back(s.before.max_m);
    after = std::max(after, s.after.max_m);
    drop = std::max(drop, s.report.max_root_drop_m);
    unreached += s.report.unreached;
  }
  INFO(before.size() << " transitions: foot slide before cleanup median " << median(before)
                     << " m, worst " << *std::max_element(before.begin(), before.end())
                     << " m; after, worst " << after << " m; largest root drop " << drop
                     << " m; pins out of reach " << unreached);
  CHECK(median(before) > 0.05);
  CHECK(after < 0.01);
  CHECK(unreached == 0);
}

TEST_CASE("cleanup leaves a clip that does not slide as it is", "[motion][cleanup]") {
  const testing::LoadedLibrary& l = testing::starter();
  for (const int c : {0, 30, 70, 100}) {
    const testing::RawAndCleaned p =
        testing::build_raw_and_cleaned(l.lib.motions, {PathClip{l.ranges[c], std::nullopt}});
    const std::vector<Eigen::Vector3d> pa = world_positions(p.raw.motion()),
                                       pb = world_positions(p.cleaned.motion());
    double moved = 0;
    for (size_t k = 0; k < pa.size(); ++k) moved = std::max(moved, (pa[k] - pb[k]).norm());
    CHECK(moved < 1e-5);
  }
}

TEST_CASE("a sliding biped's planted feet are pinned, the pin fading out around the stance",
          "[motion][cleanup]") {
  // Standing, but the whole body glides 1 cm a frame along +Z; the left foot is planted in
  // frames 10-19, the right in 0-29.
  Motion m = testing::make_biped(30);
  for (int f = 0; f < 30; ++f) {
    m.root_translations[f] = Eigen::Vector3d(0, 0.85, 0.01 * f);  // knees a little bent
  }
  const JointRoles roles = find_joint_roles(m.skeleton);
  FootContacts contacts;
  contacts.left.assign(30, 0);
  contacts.right.assign(30, 1);
  for (int f = 10; f < 20; ++f) contacts.left[f] = 1;
  const std::vector<Eigen::Vector3d> left_before = ankle_track(m, roles.left_foot);
  Motion cleaned = m;
  Result<FootCleanupReport> r = clean_foot_skate(cleaned, roles, contacts);
  REQUIRE(r.ok());
  CHECK(r->runs == 2);
  CHECK(r->warnings.empty());
  const std::vector<Eigen::Vector3d> left = ankle_track(cleaned, roles.left_foot);
  const std::vector<Eigen::Vector3d> right = ankle_track(cleaned, roles.right_foot);
  // Pinned at the middle frame of each run (14 for both), heights as animated.
  for (int f = 10; f < 20; ++f) CHECK((left[f] - left_before[14]).norm() < 1e-9);
  for (int f = 0; f < 30; ++f) CHECK(std::abs(right[f].z() - 0.14) < 1e-9);
  CHECK(measure_foot_slide(cleaned, roles, contacts).max_m < 1e-9);
  CHECK(measure_foot_slide(m, roles, contacts).max_m == Approx(0.29));
  // Outside its run the left foot's correction fades over 0.1 s (3 frames) and is gone after.
  CHECK((left[9] - left_before[9]).norm() > 0.001);
  CHECK((left[9] - left_before[9]).norm() < (left[10] - left_before[10]).norm());
  CHECK((left[6] - left_before[6]).norm() < 1e-9);
  CHECK((left[23] - left_before[23]).norm() < 1e-9);
  // The right foot's pin is 15 cm from where the glide takes the hip by frame 29: out of the
  // leg's reach at the ends, so the root comes down, and the pin still holds.
  CHECK(r->max_root_drop_m > 0);
  CHECK(r->unreached == 0);
  CHECK(cleaned.root_translations[29].y() < 0.85);
}

TEST_CASE("bad cleanup input gives one clear error, feetless skeletons a warning",
          "[motion][cleanup]") {
  Motion m = testing::make_biped(10);
  const JointRoles roles = find_joint_roles(m.skeleton);
  FootContacts contacts;
  contacts.left.assign(10, 1);
  contacts.right.assign(10, 1);
  FootContacts short_contacts;
  short_contacts.left.assign(9, 1);
  short_contacts.right.assign(9, 1);
  Result<FootCleanupReport> a = clean_foot_skate(m, roles, short_contacts);
  REQUIRE_FALSE(a.ok());
  CHECK(a.error() == "biped: foot contacts for 9 frames, the take has 10");
  FootReference reference;
  reference.left.assign(4, Eigen::Vector3d::Zero());
  reference.right.assign(4, Eigen::Vector3d::Zero());
  Result<FootCleanupReport> b = clean_foot_skate(m, roles, contacts, {}, &reference);
  REQUIRE_FALSE(b.ok());
  CHECK(b.error() == "biped: a foot reference for 4 frames, the take has 10");
  FootCleanupParams negative;
  negative.blend_s = -1;
  CHECK(negative.validate().error() ==
        "the foot cleanup blend time must be 0 s or more, not "
        "-1.000000");
  FootCleanupParams reach;
  reach.reach_fraction = 0.3;
  CHECK(reach.validate().error().rfind("the foot cleanup reach fraction must be in", 0) == 0);
  Result<FootCleanupReport> c = clean_foot_skate(m, JointRoles{}, contacts);
  REQUIRE(c.ok());
  REQUIRE(c->warnings.size() == 1);
  CHECK(c->warnings[0] == "biped: no feet or no contacts; feet not cleaned");
  // A foot whose leg top is not above it: that foot is left, with a warning.
  JointRoles crossed = roles;
  crossed.left_leg_top = roles.right_leg_top;
  Result<FootCleanupReport> d = clean_foot_skate(m, crossed, contacts);
  REQUIRE(d.ok());
  REQUIRE(d->warnings.size() == 1);
  CHECK(d->warnings[0] == "biped: no hip-knee-ankle chain for the left foot; not cleaned");
}
