// Transitions: the next clip is placed where the previous one ends, the pose is continuous
// across every cross-take edge of the starter graph (no joint jumps more than the clips
// themselves move in a frame, where a cut jumps up to several times that), the blend window
// is clamped, and bad inputs give one clear error.

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "core/motion/base/root_motion.h"
#include "core/motion/playback/transition.h"
#include "tests/core/motion/motion_test_util.h"
#include "tests/core/motion/path_test_util.h"

using namespace styleirl;

namespace {

Motion clip_of(const testing::LoadedLibrary& l, int clip) {
  Motion m = l.lib.motions[l.ranges[clip].motion];
  m.keep_frames(l.ranges[clip].first, l.ranges[clip].last);
  return m;
}

}  // namespace

TEST_CASE("the next clip starts where and as the previous one ends", "[motion][transition]") {
  const testing::LoadedLibrary& l = testing::starter();
  const JointRoles roles = find_joint_roles(l.lib.motions[0].skeleton);
  int checked = 0;
  for (const auto& [i, j] : testing::cross_take_edges(l)) {
    if (checked++ % 25) continue;  // a sample of ~40 edges
    Motion path = clip_of(l, i);
    const Motion next = clip_of(l, j);
    const int end = path.num_frames - 1;
    const GroundPlacement at = frame_placement(path, roles, end);
    Motion placed = next;
    place_clip(placed, roles, at);
    const GroundPlacement got = frame_placement(placed, roles, 0);
    CHECK((got.ground - at.ground).norm() < 1e-12);
    CHECK(std::abs(wrap_angle(got.heading - at.heading)) < 1e-9);
    // Heights are kept.
    CHECK(placed.root_translations[0].y() == Approx(next.root_translations[0].y()).epsilon(1e-12));
    Result<TransitionInfo> t = append_transition(path, next, roles);
    REQUIRE(t.ok());
    CHECK(path.num_frames == end + next.num_frames);
    CHECK(t->blend_frames == 6);  // 0.2 s at 30 fps
    // After the window the placed clip plays as it is.
    for (int k = t->blend_frames; k < next.num_frames; ++k) {
      CHECK((path.root_translations[end + k] - placed.root_translations[k]).norm() < 1e-12);
      CHECK(path.frame_rotations(end + k)[5].angularDistance(placed.frame_rotations(k)[5]) < 1e-12);
    }
  }
}

TEST_CASE("across every cross-take edge of the starter graph the pose is continuous",
          "[motion][transition]") {
  const testing::LoadedLibrary& l = testing::starter();
  const JointRoles roles = find_joint_roles(l.lib.motions[0].skeleton);
  TransitionParams cut;
  cut.blend_s = 0;
  int edges = 0, cut_jumps = 0;
  std::vector<double> ratios;
  double worst_root = 0;
  for (const auto& [i, j] : testing::cross_take_edges(l)) {
    const ClipRange &a = l.ranges[i], &b = l.ranges[j];
    const Motion &ta = l.lib.motions[a.motion], &tb = l.lib.motions[b.motion];
    // The clips' own largest per-frame joint and root motion.
    const double own = std::max(
        {testing::max_joint_step(ta, a), testing::max_joint_step(tb, b), testing::kStillStep});
    const double own_root = std::max(testing::max_root_step(ta, a.first, a.last),
                                     testing::max_root_step(tb, b.first, b.last));
    Motion blended = clip_of(l, i), hard = blended;
    const int end = blended.num_frames - 1;
    REQUIRE(append_transition(blended, clip_of(l, j), roles).ok());
    REQUIRE(append_transition(hard, clip_of(l, j), roles, cut).ok());
    // The boundary step and the whole window.
    const double across = testing::max_joint_step(blended, end - 1, end + 7);
    const double across_root = testing::max_root_step(blended, end - 1, end + 7);
    ratios.push_back(across / own);
    // In-place clips hardly move their root: allow a millimetre a frame on top.
    worst_root = std::max(worst_root, across_root / (own_root + 0.001));
    if (testing::max_joint_step(hard, end - 1, end + 1) > 2 * own) ++cut_jumps;
    ++edges;
  }
  std::sort(ratios.begin(), ratios.end());
  const double worst = ratios.back(), p90 = ratios[ratios.size() * 9 / 10];
  INFO(edges << " edges; joint step across / own: 90th percentile " << p90 << ", worst " << worst
             << "; root " << worst_root
             << "; cuts that jump more than twice the clips' own step: " << cut_jumps);
  CHECK(edges > 2000);
  CHECK(p90 <= 1.05);
  CHECK(worst <= 2.5);
  CHECK(worst_root <= 1.5);
  CHECK(cut_jumps > edges / 5);  // without the blend many transitions would pop
}

TEST_CASE("the blend window is clamped to the next clip", "[motion][transition]") {
  Motion a = testing::make_biped(10), b = testing::make_biped(4);
  const JointRoles roles = find_joint_roles(a.skeleton);
  for (int f = 0; f < 4; ++f) b.root_translations[f].y() = 0.8;  // 10 cm lower
  TransitionParams long_blend;
  long_blend.blend_s = 5;
  Result<TransitionInfo> t = append_transition(a, b, roles, long_blend);
  REQUIRE(t.ok());
  CHECK(t->blend_frames == 3);
  CHECK(a.num_frames == 13);
  // Offset weights 1 - smoothstep(k / 3): 0.741, 0.259, then none.
  CHECK(a.root_translations[10].y() == Approx(0.8 + 0.1 * (1 - 7.0 / 27)));
  CHECK(a.root_translations[11].y() == Approx(0.8 + 0.1 * (1 - 20.0 / 27)));
  CHECK(a.root_translations[12].y() == Approx(0.8));
}

TEST_CASE("bad transitions give one clear error", "[motion][transition]") {
  Motion a = testing::make_biped(10), b = testing::make_biped(10);
  const JointRoles roles = find_joint_roles(a.skeleton);
  auto error = [&](const Motion& next, const TransitionParams& p) {
    Motion path = a;
    Result<TransitionInfo> t = append_transition(path, next, roles, p);
    REQUIRE_FALSE(t.ok());
    CHECK(path.num_frames == a.num_frames);  // untouched
    return t.error();
  };
  TransitionParams negative;
  negative.blend_s = -0.1;
  CHECK(error(b, negative) == "the transition blend time must be 0 s or more, not -0.100000");
  TransitionParams nan;
  nan.blend_s = std::nan("");
  CHECK(error(b, nan).rfind("the transition blend time must be 0 s or more", 0) == 0);
  Motion one = testing::make_biped(1);
  CHECK(error(one, {}) == "biped: a clip needs at least 2 frames to follow another, it has 1");
  Motion other_fps = testing::make_biped(10, 60);
  CHECK(error(other_fps, {}) == "biped: 60.000000 fps, biped has 30.000000 fps");
  Motion renamed = b;
  renamed.skeleton.names[3] = "LeftAnkle";
  CHECK(error(renamed, {}) ==
        "biped: its skeleton differs from biped's at joint 3 (LeftAnkle vs "
        "LeftFoot)");
  Motion more = b;
  more.skeleton.add_joint("Extra", 0, {0, 0, 0});
  CHECK(error(more, {}) == "biped: its skeleton has 25 joints, biped's has 24");
}
