// Every real motion-capture file in ../shared/data/mocap imports and normalizes to what its
// SOURCES.md says: joint counts, frame counts and rates, units, the root-offset quirk, the
// leading T-pose, and the root's travel. These tests say they are skipped (a visible
// warning) when the data is absent; "mocap data is present" fails then if
// STYLEIRL_REQUIRE_MOCAP is set, as CI does.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>

#include "core/motion/base/forward_kinematics.h"
#include "core/motion/base/root_motion.h"
#include "core/motion/graph/motion_library.h"
#include "tests/core/motion/motion_test_util.h"

using namespace styleirl;

namespace {

struct Expected {
  const char* file;
  int joints;  // ROOT + JOINTs
  int frames;  // the header's Frames
  double fps;
  LengthUnit units;
  double travel_m;  // SOURCES.md's travel, in metres
  bool root_offset_added;
  bool drops_lead_in;
};

// SOURCES.md, tables 1 to 5 (travel converted to metres; cmu_mb/02_01's 63 units is 3.56 m).
const Expected kFiles[] = {
    {"cmu_daz/16_15.bvh", 43, 472, 120, LengthUnit::kCentimetres, 4.23, false, true},
    {"cmu_daz/16_31.bvh", 43, 425, 120, LengthUnit::kCentimetres, 3.34, false, true},
    {"cmu_daz/16_36.bvh", 43, 190, 120, LengthUnit::kCentimetres, 4.13, false, true},
    {"cmu_daz/07_03.bvh", 43, 416, 120, LengthUnit::kCentimetres, 3.47, false, true},
    {"cmu_daz/07_06.bvh", 43, 418, 120, LengthUnit::kCentimetres, 4.25, false, true},
    {"cmu_daz/08_08.bvh", 43, 284, 120, LengthUnit::kCentimetres, 4.15, false, true},
    {"cmu_daz/05_01.bvh", 43, 599, 120, LengthUnit::kCentimetres, 4.34, false, true},
    {"cmu_daz/13_32.bvh", 43, 337, 120, LengthUnit::kCentimetres, 1.24, false, true},
    {"cmu_daz/10_02.bvh", 43, 591, 120, LengthUnit::kCentimetres, 1.48, false, true},
    {"cmu_iclone/002_01.bvh", 101, 171, 60, LengthUnit::kCentimetres, 3.80, false, false},
    {"cmu_iclone/002_03.bvh", 101, 86, 60, LengthUnit::kCentimetres, 4.17, false, false},
    {"cmu_iclone/002_04.bvh", 100, 241, 60, LengthUnit::kCentimetres, 0.07, true, false},
    {"cmu_iclone/006_06.bvh", 100, 200, 60, LengthUnit::kCentimetres, 4.34, true, false},
    {"cmu_iclone/006_08.bvh", 100, 170, 60, LengthUnit::kCentimetres, 3.63, true, false},
    {"cmu_iclone/007_01.bvh", 101, 157, 60, LengthUnit::kCentimetres, 4.07, false, false},
    {"cmu_iclone/007_12.bvh", 100, 132, 60, LengthUnit::kCentimetres, 4.80, true, true},
    {"cmu_mb/01_01.bvh", 31, 2752, 120, LengthUnit::kCmu, -1, false, true},
    {"cmu_mb/02_01.bvh", 31, 343, 120, LengthUnit::kCmu, 3.56, false, false},
    {"cmu_max/131_01.bvh", 31, 994, 120, LengthUnit::kCmu, -1, false, false},
    {"cmu_max/scaled_131_01.bvh", 31, 995, 120, LengthUnit::kMetres, -1, false, false},
    {"edge_cases/Boxing_Toes.bvh", 21, 3069, 100, LengthUnit::kCentimetres, -1, false, false},
};

}  // namespace

TEST_CASE("mocap data is present", "[motion][mocap][presence]") {
  if (testing::have_mocap()) {
    SUCCEED("real motion-capture data found at " + testing::kMocapDir);
    return;
  }
  WARN("SKIPPED: every test tagged [mocap] is skipped: no data at " + testing::kMocapDir);
  if (std::getenv("STYLEIRL_REQUIRE_MOCAP") || std::getenv("CI")) {
    FAIL("the real motion-capture data is required here (STYLEIRL_REQUIRE_MOCAP or CI is set)");
  }
}

TEST_CASE("every real BVH file imports and normalizes as SOURCES.md describes", "[motion][mocap]") {
  STYLEIRL_REQUIRE_MOCAP();
  for (const Expected& e : kFiles) {
    const std::string path = testing::mocap(e.file);
    INFO(path);
    NormalizeReport report;
    Result<Motion> m = load_motion(path, {}, {}, &report);
    REQUIRE(m.ok());
    CHECK(m->skeleton.num_animated_joints() == e.joints);
    CHECK(m->num_frames + report.dropped_leading_frames == e.frames);
    CHECK(m->fps == e.fps);
    CHECK(report.units == e.units);
    CHECK(report.up == "+y");
    CHECK(report.root_offset_added == e.root_offset_added);
    CHECK((report.dropped_leading_frames > 0) == e.drops_lead_in);
    CHECK(report.dropped_leading_frames <= 8);
    // A person's size in metres, whatever the file's units.
    CHECK(report.size_m > 1.2);
    CHECK(report.size_m < 1.9);
    // Feet recognized, the floor near the feet and the hips about a metre up.
    const TakeAnalysis a = analyze_take(*m);
    CHECK(a.roles.has_feet());
    CHECK(a.roles.has_legs());
    const double hips = a.pelvis_height[0];
    CHECK(hips > 0.6);
    CHECK(hips < 1.2);
    if (e.travel_m >= 0) {
      // Dropped lead-in frames shorten the travel by up to 0.15 m (the jog 16_36).
      CHECK(ground_distance(a.root, 0, m->num_frames - 1) ==
            Approx(e.travel_m).margin(std::max(0.16, 0.03 * e.travel_m)));
    }
  }
}

TEST_CASE("Boxing_Toes: one extra row is reported, Assimp's frame count kept", "[motion][mocap]") {
  STYLEIRL_REQUIRE_MOCAP();
  const std::string path = testing::mocap("edge_cases/Boxing_Toes.bvh");
  Result<Motion> m = import_motion(path);
  REQUIRE(m.ok());
  CHECK(m->num_frames == 3069);
  REQUIRE(m->warnings.size() == 1);
  CHECK(m->warnings[0] == path +
                              ": the header declares 3069 frames but 3070 rows follow; the last "
                              "1 row is ignored (as Assimp does)");
}

TEST_CASE("the CMU-unit take and its metre-scaled twin give the same motion in metres",
          "[motion][mocap][units]") {
  STYLEIRL_REQUIRE_MOCAP();
  NormalizeReport ra, rb;
  Result<Motion> a = load_motion(testing::mocap("cmu_max/131_01.bvh"), {}, {}, &ra);
  Result<Motion> b = load_motion(testing::mocap("cmu_max/scaled_131_01.bvh"), {}, {}, &rb);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  CHECK(ra.units == LengthUnit::kCmu);
  CHECK(ra.metres_per_unit == Approx(0.0254 / 0.45));
  CHECK(rb.units == LengthUnit::kMetres);
  CHECK(ra.size_m == Approx(rb.size_m).epsilon(1e-4));
  // The scaled file repeats the last frame once more; the first 994 frames are the same take.
  REQUIRE(a->num_frames == 994);
  REQUIRE(b->num_frames == 995);
  REQUIRE(a->num_joints() == b->num_joints());
  const std::vector<Eigen::Vector3d> pa = world_positions(*a), pb = world_positions(*b);
  double worst = 0;
  for (size_t i = 0; i < pa.size(); ++i) worst = std::max(worst, (pa[i] - pb[i]).norm());
  CHECK(worst < 0.002);  // 2 mm: the files round differently (4 decimals of 5.6 cm, 6 of 1 m)
  // The same, when the user states the units instead.
  NormalizeOptions stated;
  stated.units = LengthUnit::kCmu;
  Result<Motion> c = load_motion(testing::mocap("cmu_max/131_01.bvh"), {}, stated);
  REQUIRE(c.ok());
  CHECK(world_positions(*c)[500].isApprox(pa[500]));
}

TEST_CASE("the glTF characters import and normalize", "[motion][mocap][gltf]") {
  STYLEIRL_REQUIRE_MOCAP();
  NormalizeReport man, fox;
  Result<Motion> a = load_motion(testing::mocap("character/CesiumMan.glb"), {}, {}, &man);
  REQUIRE(a.ok());
  CHECK(man.units == LengthUnit::kMetres);
  CHECK(man.up == "+y");  // the Z_UP node above the skeleton was folded into the root
  Result<Motion> b = load_motion(testing::mocap("character/Fox.glb"), {}, {}, &fox);
  REQUIRE(b.ok());
  CHECK(fox.units == LengthUnit::kCentimetres);
  CHECK(fox.up == "+y");  // a quadruped: found from the legs, not the head
}

TEST_CASE("every real file goes through the whole pipeline", "[motion][mocap][library]") {
  STYLEIRL_REQUIRE_MOCAP();
  Result<std::vector<std::string>> files = collect_motion_files({testing::kMocapDir});
  REQUIRE(files.ok());
  CHECK(files->size() == 23);  // 21 BVH and 2 GLB
  const MotionLibrary lib = build_library(*files);
  CHECK(lib.errors.empty());
  CHECK(lib.takes.size() == 23);
  CHECK(lib.num_skeleton_groups >= 6);
  CHECK(lib.clips.size() > 150);
  for (const LibraryClip& c : lib.clips) {
    CHECK(c.range.last > c.range.first);
    CHECK(std::isfinite(c.tags.speed_mps));
  }
}
