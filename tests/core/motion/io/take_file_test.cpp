// The take file (core/motion/io/take_file.h): a take and its report come back bit for bit, and
// every truncated, padded or hostile file is one error naming it, never a crash or a large
// allocation.

#include <catch2/catch.hpp>

#include <cstring>

#include "core/motion/graph/motion_library.h"
#include "core/motion/io/take_file.h"
#include "tests/core/motion/motion_test_util.h"

using namespace styleirl;

namespace {

const std::string kWalk = STYLEIRL_SOURCE_DIR "/assets/motions/walk.bvh";

void check_same(const Motion& a, const Motion& b) {
  CHECK(a.source == b.source);
  CHECK(a.skeleton.names == b.skeleton.names);
  CHECK(a.skeleton.parents == b.skeleton.parents);
  CHECK(a.skeleton.offsets == b.skeleton.offsets);
  CHECK(a.skeleton.end_site == b.skeleton.end_site);
  REQUIRE(a.skeleton.rest_rotations.size() == b.skeleton.rest_rotations.size());
  for (size_t j = 0; j < a.skeleton.rest_rotations.size(); ++j) {
    CHECK(a.skeleton.rest_rotations[j].coeffs() == b.skeleton.rest_rotations[j].coeffs());
  }
  CHECK(a.fps == b.fps);
  CHECK(a.num_frames == b.num_frames);
  REQUIRE(a.rotations.size() == b.rotations.size());
  CHECK(std::memcmp(a.rotations.data(), b.rotations.data(),
                    a.rotations.size() * sizeof(a.rotations[0])) == 0);
  CHECK(a.root_translations == b.root_translations);
  CHECK(a.metres_per_unit == b.metres_per_unit);
  CHECK(a.root_offset_ambiguous == b.root_offset_ambiguous);
  CHECK(a.warnings == b.warnings);
}

Motion small_take() {
  Motion m = testing::make_biped(3, 30);
  m.skeleton.rest_rotations[1] =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()));
  m.warnings = {"a warning", ""};
  return m;
}

// Overwrites the u32 at byte `at` of bytes.
std::string with_u32(std::string bytes, size_t at, uint32_t value) {
  std::memcpy(bytes.data() + at, &value, sizeof value);
  return bytes;
}

}  // namespace

TEST_CASE("a take and its report come back from a take file bit for bit", "[motion][take]") {
  testing::TempDir dir;
  NormalizeReport report;
  Result<Motion> m = load_motion(kWalk, {}, {}, &report);
  REQUIRE(m.ok());
  m->skeleton.rest_rotations[2] = Eigen::Quaterniond(0.6, 0.8, 0, 0);  // kept, unlike in BVH
  m->warnings.push_back("kept too");
  report.units = LengthUnit::kCmu;
  report.dropped_leading_frames = 3;
  report.up = "-z";
  const std::string path = dir.file("walk.take");
  REQUIRE(save_take(*m, report, path).ok());
  Result<TakeFile> back = load_take(path);
  REQUIRE(back.ok());
  check_same(back->motion, *m);
  CHECK(back->report.units == LengthUnit::kCmu);
  CHECK(back->report.units_detected == report.units_detected);
  CHECK(back->report.metres_per_unit == report.metres_per_unit);
  CHECK(back->report.size_m == report.size_m);
  CHECK(back->report.up == "-z");
  CHECK(back->report.dropped_leading_frames == 3);
  CHECK(back->report.facing_turn_rad == report.facing_turn_rad);
  CHECK(back->report.floor_shift_m == report.floor_shift_m);
  CHECK(write_take(back->motion, back->report) == write_take(*m, report));
  // A folder in place of the file: one error, and nothing left beside it.
  std::filesystem::create_directory(dir.file("here"));
  Status s = save_take(*m, report, dir.file("here"));
  REQUIRE_FALSE(s.ok());
  CHECK(s.error().rfind(dir.file("here") + ": cannot write the take: ", 0) == 0);
  CHECK_FALSE(std::filesystem::exists(dir.file("here.partial")));
}

TEST_CASE("every cut of a take file is one error naming it", "[motion][take]") {
  const Motion m = small_take();
  const std::string bytes = write_take(m, NormalizeReport{});
  Result<TakeFile> whole = read_take(bytes, "t.take");
  REQUIRE(whole.ok());
  check_same(whole->motion, m);
  for (size_t n = 0; n < bytes.size(); ++n) {
    Result<TakeFile> cut = read_take(std::string_view(bytes).substr(0, n), "t.take");
    REQUIRE_FALSE(cut.ok());
    INFO(n << ": " << cut.error());
    CHECK(cut.error().rfind("t.take: ", 0) == 0);
    CHECK(cut.error().find('\n') == std::string::npos);
    if (n >= 12) {
      CHECK((cut.error().find("the take file ends early") != std::string::npos ||
             cut.error().find("fit its size") != std::string::npos));
    }
  }
  Result<TakeFile> longer = read_take(bytes + "x", "t.take");
  REQUIRE_FALSE(longer.ok());
  CHECK(longer.error() == "t.take: 1 bytes follow the end of the take");
}

TEST_CASE("a hostile take file is refused before it allocates", "[motion][take]") {
  const std::string bytes = write_take(small_take(), NormalizeReport{});
  auto fails = [](const std::string& b, const std::string& part) {
    Result<TakeFile> r = read_take(b, "t.take");
    REQUIRE_FALSE(r.ok());
    INFO(r.error());
    CHECK(r.error().find(part) != std::string::npos);
  };
  fails("BVH text", "t.take: not a take file (styleirl-take/1)");
  fails(with_u32(bytes, 8, 2), "take file version 2 is not supported");
  const size_t source_length = 12, joints = 16 + small_take().source.size();
  fails(with_u32(bytes, source_length, 0xFFFFFFFF), "the take file ends early");
  fails(with_u32(bytes, joints, 0xFFFFFFFF), "joint count 4294967295 does not fit its size");
  fails(with_u32(bytes, joints, 0), "joint count 0 does not fit its size");
  // The frame count sits after the joints and the frame rate.
  const Motion m = small_take();
  size_t at = joints + 4;
  for (int j = 0; j < m.num_joints(); ++j) at += 4 + m.skeleton.names[j].size() + 4 + 56 + 1;
  at += 8;
  REQUIRE(std::memcmp(bytes.data() + at, &m.num_frames, 4) == 0);
  fails(with_u32(bytes, at, 0xFFFFFFFF), "4294967295 frames of 24 joints do not fit its size");
  fails(with_u32(bytes, at, 2), "t.take: ");
  // A rotation that is not a unit quaternion: Motion::validate() names it.
  std::string bad = bytes;
  const double two = 2.0;
  std::memcpy(bad.data() + at + 4 + 8 + 1, &two, sizeof two);
  Result<TakeFile> r = read_take(bad, "t.take");
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().rfind("t.take: ", 0) == 0);
}
