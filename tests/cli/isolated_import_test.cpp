// The command-line tool imports each motion file in a forked child (app/cli/isolated_import.h):
// the take comes back bit for bit, a bad file's message is the one an import in this process
// gives, and a child that crashes (as Assimp does on some malformed files) is one line naming
// the file while the tool goes on. Also `motion import --format take`, the studio's helper.

#include <catch2/catch.hpp>

#include <unistd.h>
#include <csignal>
#include <cstring>

#include "app/cli/isolated_import.h"
#include "core/motion/graph/motion_library.h"
#include "core/motion/io/take_file.h"
#include "tests/cli/cli_run.h"
#include "tests/core/motion/motion_test_util.h"

using namespace styleirl;
using cli::load_motion_isolated;
using cli::take_from_child;

namespace {

const std::string kWalk = STYLEIRL_SOURCE_DIR "/assets/motions/walk.bvh";

bool same_take(const Motion& a, const Motion& b) {
  bool rest = a.skeleton.rest_rotations.size() == b.skeleton.rest_rotations.size();
  for (size_t j = 0; rest && j < a.skeleton.rest_rotations.size(); ++j) {
    rest = a.skeleton.rest_rotations[j].coeffs() == b.skeleton.rest_rotations[j].coeffs();
  }
  return rest && a.source == b.source && a.skeleton.names == b.skeleton.names &&
         a.skeleton.parents == b.skeleton.parents && a.skeleton.offsets == b.skeleton.offsets &&
         a.fps == b.fps && a.num_frames == b.num_frames &&
         a.rotations.size() == b.rotations.size() &&
         std::memcmp(a.rotations.data(), b.rotations.data(),
                     a.rotations.size() * sizeof(a.rotations[0])) == 0 &&
         a.root_translations == b.root_translations && a.warnings == b.warnings;
}

}  // namespace

TEST_CASE("an import in a child gives the take an import here gives", "[cli][isolated]") {
  std::vector<std::string> files = {kWalk};
  if (testing::have_mocap()) {
    files.push_back(testing::mocap("cmu_daz/16_36.bvh"));
    files.push_back(testing::mocap("character/CesiumMan.glb"));
  } else {
    WARN("SKIPPED: the real motion-capture data is not at " + testing::kMocapDir +
         "; only the bundled walk is compared");
  }
  for (const std::string& f : files) {
    INFO(f);
    NormalizeReport here_report, child_report;
    Result<Motion> here = load_motion(f, {}, {}, &here_report);
    Result<Motion> child = load_motion_isolated(f, {}, {}, &child_report);
    REQUIRE(here.ok() == child.ok());
    if (!here.ok()) {
      CHECK(here.error() == child.error());
      continue;
    }
    CHECK(same_take(*here, *child));
    CHECK(here_report.units == child_report.units);
    CHECK(here_report.up == child_report.up);
    CHECK(here_report.dropped_leading_frames == child_report.dropped_leading_frames);
  }
}

TEST_CASE("a bad file's message comes back from the child unchanged", "[cli][isolated]") {
  testing::TempDir dir;
  for (const std::string& f : {dir.write("model.fbx", "v 0 0 0\n"), dir.file("missing.bvh"),
                               dir.write("cut.bvh", "HIERARCHY\nROOT Hips\n{\n")}) {
    Result<Motion> here = load_motion(f);
    Result<Motion> child = load_motion_isolated(f, {}, {}, nullptr);
    REQUIRE_FALSE(here.ok());
    REQUIRE_FALSE(child.ok());
    CHECK(child.error() == here.error());
  }
}

TEST_CASE("a child that crashes or dies is one line naming the file", "[cli][isolated]") {
  Result<TakeFile> crashed = take_from_child("bad.glb", []() -> Result<TakeFile> {
    std::raise(SIGSEGV);
    return Error{"not reached"};
  });
  REQUIRE_FALSE(crashed.ok());
  CHECK(crashed.error() ==
        "bad.glb: the importer crashed (Segmentation fault); the file is probably malformed");
  Result<TakeFile> aborted = take_from_child("bad.fbx", []() -> Result<TakeFile> { std::abort(); });
  REQUIRE_FALSE(aborted.ok());
  CHECK(aborted.error() ==
        "bad.fbx: the importer crashed (Aborted); the file is probably malformed");
  Result<TakeFile> exited = take_from_child("bad.bvh", []() -> Result<TakeFile> { _exit(4); });
  REQUIRE_FALSE(exited.ok());
  CHECK(exited.error() == "bad.bvh: the importer failed with exit status 4");
  // The process that asked goes on, and its next import works.
  CHECK(load_motion_isolated(kWalk, {}, {}, nullptr).ok());
}

TEST_CASE("a library over a folder survives a file that crashes its importer", "[cli][isolated]") {
  LibraryOptions options = cli::isolated({});
  auto inner = options.load;
  options.load = [inner](const std::string& file, NormalizeReport& report) -> Result<Motion> {
    if (file.find("crash") == std::string::npos) return inner(file, report);
    Result<TakeFile> t = take_from_child(file, []() -> Result<TakeFile> {
      std::raise(SIGSEGV);
      return Error{"not reached"};
    });
    return Error{t.error()};
  };
  const MotionLibrary lib = build_library({"crash.glb", kWalk}, options);
  REQUIRE(lib.errors.size() == 1);
  CHECK(lib.errors[0] ==
        "crash.glb: the importer crashed (Segmentation fault); the file is probably malformed");
  REQUIRE(lib.takes.size() == 1);
  CHECK(lib.takes[0].source == kWalk);
}

TEST_CASE("motion import --format take writes the take bit for bit", "[cli][isolated]") {
  testing::TempDir dir;
  const std::string out = dir.file("walk.take");
  testing::CliRun r =
      testing::run_cli({"motion", "import", kWalk, "--out", out, "--format", "take"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(r.out.find("\"units\": ") != std::string::npos);
  Result<TakeFile> back = load_take(out);
  REQUIRE(back.ok());
  Result<Motion> here = load_motion(kWalk);
  REQUIRE(here.ok());
  CHECK(same_take(back->motion, *here));
  testing::CliRun bad =
      testing::run_cli({"motion", "import", kWalk, "--out", out, "--format", "obj"});
  CHECK(bad.code == 2);
  CHECK(bad.err == "styleirl motion import: --format must be bvh or take, got 'obj'\n");
}
