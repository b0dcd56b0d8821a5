// Clip paths: bad paths are refused with a clear error; pose(t) and world_pose(t) read the
// baked take; long walks over the starter graph stay continuous with their feet planted; and
// the real motion capture's transitions too.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/motion/base/forward_kinematics.h"
#include "core/motion/playback/clip_path.h"
#include "tests/core/motion/motion_test_util.h"
#include "tests/core/motion/path_test_util.h"

using namespace styleirl;

namespace {

std::string build_error(std::span<const Motion> takes, const std::vector<PathClip>& clips,
                        const ClipPathParams& params = {}) {
  Result<ClipPath> p = ClipPath::build(takes, clips, params);
  REQUIRE_FALSE(p.ok());
  return p.error();
}

PathClip clip(int motion, int first, int last) {
  PathClip c;
  c.range = {motion, first, last};
  return c;
}

// A random walk of n clips over the graph's largest component.
std::vector<int> random_walk(const MotionGraph& g, int n, unsigned seed) {
  std::mt19937 rng(seed);
  int at = 0;
  while (g.component(at) != 0) ++at;
  std::vector<int> walk{at};
  while (static_cast<int>(walk.size()) < n) {
    std::vector<int> next;
    for (const int32_t j : g.successors(at)) {
      if (g.component(j) == 0) next.push_back(j);
    }
    at = next[std::uniform_int_distribution<size_t>(0, next.size() - 1)(rng)];
    walk.push_back(at);
  }
  return walk;
}

}  // namespace

TEST_CASE("bad clip paths give one clear error", "[motion][path]") {
  const std::vector<Motion> takes = {testing::make_biped(10), testing::make_biped(10, 60)};
  const std::vector<Motion> one = {takes[0]};
  CHECK(build_error(one, {}) == "the clip path is empty");
  CHECK(build_error(one, {clip(1, 0, 5)}) == "clip 0 of the path names take 1, there are 1");
  CHECK(build_error(one, {clip(0, 0, 5), clip(-1, 0, 5)}) ==
        "clip 1 of the path names take -1, there are 1");
  const std::string range = "clip 0 of the path has frames ";
  CHECK(build_error(one, {clip(0, 0, 10)}) ==
        range + "0-10, but biped has frames 0-9 and a clip needs 2 or more");
  CHECK(build_error(one, {clip(0, -1, 5)}).rfind(range + "-1-5, but", 0) == 0);
  CHECK(build_error(one, {clip(0, 4, 4)}).rfind(range + "4-4, but", 0) == 0);
  CHECK(build_error(one, {clip(0, 6, 3)}).rfind(range + "6-3, but", 0) == 0);
  CHECK(build_error(takes, {clip(0, 0, 5), clip(1, 0, 5)}) ==
        "clip 1 of the path: biped: 60.000000 fps, biped has 30.000000 fps");
  PathClip warped = clip(0, 0, 5);
  warped.warp = ClipWarp{Eigen::Vector2d(0, std::nan("")), 0};
  CHECK(build_error(one, {warped}) == "clip 0 of the path has a warp that is not finite");
  ClipPathParams negative;
  negative.transition.blend_s = -1;
  CHECK(build_error(one, {clip(0, 0, 5)}, negative) ==
        "the transition blend time must be 0 s or more, not -1.000000");
  ClipPathParams bad_fade;
  bad_fade.cleanup.blend_s = -0.5;
  CHECK(build_error(one, {clip(0, 0, 5)}, bad_fade) ==
        "the foot cleanup blend time must be 0 s or more, not -0.500000");
  ClipPathParams bad_reach;
  bad_reach.cleanup.reach_fraction = 1.2;
  CHECK(build_error(one, {clip(0, 0, 5)}, bad_reach)
            .rfind("the foot cleanup reach fraction must be in (0.5, 0.999500], not 1.2", 0) == 0);
  // Picking clips by index.
  const std::vector<ClipRange> ranges = {{0, 0, 4}, {0, 4, 9}};
  CHECK(path_of_clips(ranges, std::vector<int>{0, 1, 1})->size() == 3);
  Result<std::vector<PathClip>> missing = path_of_clips(ranges, std::vector<int>{0, 2});
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.error() == "clip 2 does not exist; there are 2 clips (0-1)");
}

TEST_CASE("pose(t) reads the baked take between frames", "[motion][path]") {
  const testing::LoadedLibrary& l = testing::starter();
  const std::vector<int> walk = random_walk(l.graph, 4, 1);
  Result<ClipPath> p = ClipPath::build(l.lib.motions, *path_of_clips(l.ranges, walk));
  REQUIRE(p.ok());
  const Motion& m = p->motion();
  CHECK(p->num_clips() == 4);
  int frames = 1;
  for (const int c : walk) frames += l.ranges[c].num_frames() - 1;
  CHECK(p->num_frames() == frames);
  CHECK(p->seconds() == Approx((frames - 1) / 30.0));
  CHECK(p->clip_start(0) == 0);
  CHECK(p->clip_start(1) == l.ranges[walk[0]].num_frames() - 1);
  CHECK(p->blend_frames(0) == 0);
  const size_t J = static_cast<size_t>(p->num_joints());
  std::vector<Eigen::Quaterniond> q(J), world(J), fk_world(J);
  std::vector<Eigen::Vector3d> pos(J), fk_pos(J);
  Eigen::Vector3d root;
  for (const int f : {0, 7, frames - 1}) {
    p->pose(f / 30.0, q, root);
    CHECK((root - m.root_translations[f]).norm() < 1e-12);
    for (size_t j = 0; j < J; ++j) CHECK(q[j].angularDistance(m.frame_rotations(f)[j]) < 1e-9);
    p->world_pose(f / 30.0, pos, world);
    frame_pose(m, f, fk_pos, fk_world);
    for (size_t j = 0; j < J; ++j) CHECK((pos[j] - fk_pos[j]).norm() < 1e-9);
  }
  // Halfway between frames 7 and 8 the root is halfway; before the start, the first frame.
  p->pose(7.5 / 30.0, q, root);
  CHECK((root - 0.5 * (m.root_translations[7] + m.root_translations[8])).norm() < 1e-12);
  p->pose(-1, q, root);
  CHECK((root - m.root_translations[0]).norm() < 1e-12);
}

TEST_CASE("long walks over the starter graph are continuous with their feet planted",
          "[motion][path]") {
  const testing::LoadedLibrary& l = testing::starter();
  for (const unsigned seed : {1u, 2u, 3u, 4u}) {
    const std::vector<int> walk = random_walk(l.graph, 20, seed);
    Result<ClipPath> p = ClipPath::build(l.lib.motions, *path_of_clips(l.ranges, walk));
    REQUIRE(p.ok());
    // Each clip's stretch of the path moves no joint much more per frame than the clip itself
    // and the one before it do (or than 5 mm, for clips that stand nearly still).
    double step = 0;
    for (int k = 0; k < p->num_clips(); ++k) {
      const ClipRange& r = l.ranges[walk[k]];
      double own = testing::max_joint_step(l.lib.motions[r.motion], r);
      if (k > 0) {
        const ClipRange& q = l.ranges[walk[k - 1]];
        own = std::max(own, testing::max_joint_step(l.lib.motions[q.motion], q));
      }
      const int end = k + 1 < p->num_clips() ? p->clip_start(k + 1) : p->num_frames() - 1;
      step = std::max(step, testing::max_joint_step(p->motion(), p->clip_start(k), end) /
                                std::max(own, testing::kStillStep));
    }
    const FootSlide slide = testing::path_foot_slide(*p);
    INFO("seed " << seed << ": joint step / the clips' own, worst " << step << "; foot slide "
                 << slide.max_m << " m over " << slide.runs << " stances");
    CHECK(step <= 2.5);
    CHECK(slide.runs >= 10);
    CHECK(slide.max_m < 0.01);
    CHECK(p->cleanup().unreached == 0);
    for (const Eigen::Quaterniond& q : p->motion().rotations) REQUIRE(q.coeffs().allFinite());
  }
}

TEST_CASE("real motion capture: transitions between takes are continuous and do not slide",
          "[motion][path][mocap]") {
  STYLEIRL_REQUIRE_MOCAP();
  const testing::LoadedLibrary l = testing::load_library({testing::mocap("cmu_daz")});
  int edges = 0;
  double worst_step = 0, before = 0, after = 0, worst_before = 0;
  std::vector<double> before_all;
  for (const auto& [i, j] : testing::cross_take_edges(l)) {
    const std::vector<int> pair = {i, j};
    const std::vector<PathClip> path = *path_of_clips(l.ranges, pair);
    const testing::RawAndCleaned p = testing::build_raw_and_cleaned(l.lib.motions, path);
    const double own =
        std::max(testing::max_joint_step(l.lib.motions[l.ranges[i].motion], l.ranges[i]),
                 testing::max_joint_step(l.lib.motions[l.ranges[j].motion], l.ranges[j]));
    const int s = p.raw.clip_start(1);
    worst_step = std::max(worst_step, testing::max_joint_step(p.raw.motion(), s - 1, s + 7) / own);
    before = testing::path_foot_slide(p.raw).max_m;
    before_all.push_back(before);
    worst_before = std::max(worst_before, before);
    after = std::max(after, testing::path_foot_slide(p.cleaned).max_m);
    ++edges;
  }
  std::sort(before_all.begin(), before_all.end());
  INFO(edges << " edges: joint step across / own, worst " << worst_step
             << "; foot slide before cleanup: median " << before_all[before_all.size() / 2]
             << " m, worst " << worst_before << " m; after: worst " << after << " m");
  CHECK(edges > 100);
  CHECK(worst_step <= 1.5);
  CHECK(before_all[before_all.size() / 2] > 0.02);
  CHECK(after < 0.01);
}
