// Seeded random corruption of valid BVH text: byte flips, deletions, insertions of BVH words,
// numbers and punctuation, truncations and duplicated spans. Whatever the damage, the BVH
// check and the whole import either accept the text and give a valid motion, or reject it with
// one line that starts with the file's name; they never crash, hang or trip the sanitizers
// (this suite also runs under ASan and UBSan).

#include <catch2/catch.hpp>

#include <random>
#include <string>
#include <vector>

#include "core/motion/io/bvh_check.h"
#include "core/motion/io/bvh_writer.h"
#include "core/motion/io/motion_import.h"
#include "tests/core/motion/motion_test_util.h"

using namespace styleirl;

namespace {

const std::vector<std::string> kInsertions = {
    "{",
    "}",
    "\n",
    " ",
    "\t",
    "\r",
    "0",
    "1",
    "-",
    ".",
    "e",
    "+",
    "-1",
    "1.5",
    "1e999",
    "1e-320",
    "nan",
    "inf",
    "99999999999",
    "ROOT",
    "JOINT",
    "JOINT X\n{\nOFFSET 0 1 0\nCHANNELS 3 Xrotation Yrotation Zrotation\n",
    "End Site\n{\nOFFSET 0 0 0\n}\n",
    "OFFSET",
    "OFFSET 1 2 3\n",
    "CHANNELS",
    "CHANNELS 6",
    "CHANNELS 0\n",
    "Xposition",
    "Zrotation",
    "MOTION",
    "Frames:",
    "Frames: 0\n",
    "Frames: 1\n",
    "Frame Time:",
    "Frame Time: 0\n",
    "HIERARCHY",
    "\xff",
    std::string(1, '\0'),
    "0 0 0 0 0 0 0 0 0\n"};

uint64_t below(std::mt19937_64& rng, uint64_t n) { return n == 0 ? 0 : rng() % n; }

void mutate(std::string& text, std::mt19937_64& rng) {
  const auto pos = [&](size_t extra) {
    return static_cast<size_t>(below(rng, text.size() + extra));
  };
  switch (below(rng, 6)) {
    case 0:
      if (!text.empty()) text[pos(0)] = static_cast<char>(below(rng, 256));
      break;
    case 1:
      if (!text.empty()) text.erase(pos(0), 1 + below(rng, 12));
      break;
    case 2:
    case 3:
      text.insert(pos(1), kInsertions[below(rng, kInsertions.size())]);
      break;
    case 4:
      text.resize(pos(1));
      break;
    case 5: {
      if (text.empty()) break;
      const std::string span = text.substr(pos(0), 1 + below(rng, 60));
      text.insert(pos(1), span);
      break;
    }
  }
}

void check_message(const std::string& error, const std::string& source) {
  INFO(error);
  REQUIRE(error.rfind(source + ": ", 0) == 0);
  REQUIRE(error.size() > source.size() + 2);
  REQUIRE(error.find('\n') == std::string::npos);
}

std::vector<std::string> originals() {
  Motion biped = testing::make_biped(6, 30);
  for (int f = 0; f < biped.num_frames; ++f) {
    biped.root_translations[f].z() = 0.1 * f;
    biped.frame_rotations(f)[2] = Eigen::AngleAxisd(0.1 * f, Eigen::Vector3d::UnitX());
  }
  BvhWriteOptions zyx;
  zyx.rotation_order = "ZYX";
  return {
      write_bvh(biped), write_bvh(biped, zyx),
      "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n"
      "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
      "  JOINT LeftUpLeg\n  {\n    OFFSET 10 -5 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n"
      "    End Site\n    {\n      OFFSET 0 -40 0\n    }\n  }\n}\n"
      "MOTION\nFrames: 3\nFrame Time: 0.0333333\n"
      "0 90 0 0 0 0 1 2 3\n1 90 0 0 0 0 1 2 3\n2 90 0 0 0 0 1 2 3\n"};
}

}  // namespace

TEST_CASE("corrupted BVH text is checked without crashing", "[motion][corruption]") {
  const std::vector<std::string> texts = originals();
  std::mt19937_64 rng(20240612);
  int accepted = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    std::string text = texts[trial % texts.size()];
    const int edits = 1 + static_cast<int>(below(rng, 3));
    for (int e = 0; e < edits; ++e) mutate(text, rng);
    Result<BvhSummary> r = check_bvh_text(text, "corrupt.bvh");
    if (!r.ok()) {
      check_message(r.error(), "corrupt.bvh");
      continue;
    }
    ++accepted;
    REQUIRE(r->data_rows == r->declared_frames);
    REQUIRE(r->num_channels > 0);
    REQUIRE(r->frame_time > 0);
  }
  // Some mutants are harmless (a changed digit, a space): the check is not rejecting everything.
  CHECK(accepted > 300);
  CHECK(accepted < 19000);
}

TEST_CASE("corrupted BVH files are imported or rejected with one line", "[motion][corruption]") {
  const std::vector<std::string> texts = originals();
  testing::TempDir dir;
  std::mt19937_64 rng(77);
  int accepted = 0, rejected_by_assimp = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::string text = texts[trial % texts.size()];
    const int edits = 1 + static_cast<int>(below(rng, 2));
    for (int e = 0; e < edits; ++e) mutate(text, rng);
    const std::string names[] = {"t0.bvh", "t1.bvh", "t2.bvh", "t3.bvh"};
    const std::string path = dir.write(names[trial % 4], text);
    Result<Motion> m = import_motion(path);
    if (!m.ok()) {
      check_message(m.error(), path);
      if (m.error().find("Assimp") != std::string::npos) ++rejected_by_assimp;
      continue;
    }
    ++accepted;
    REQUIRE(m->validate().ok());
    REQUIRE(m->num_frames >= 2);
  }
  INFO("accepted " << accepted << ", rejected by Assimp " << rejected_by_assimp);
  CHECK(accepted > 100);
  // The strict check leaves Assimp little to reject.
  CHECK(rejected_by_assimp < 30);
}
