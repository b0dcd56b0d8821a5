// import_in_helper: the studio's import in a child process. A real import through the styleirl
// binary, and each way a child can fail (an error line, a crash, a hang, no program) coming
// back as one line naming the file.

#include <catch2/catch.hpp>

#include <filesystem>

#include "app/import_helper/import_helper.h"
#include "core/motion/io/motion_import.h"
#include "tests/core/mdp/temp_dir.h"

using namespace styleirl;
using import_helper::HelperOptions;
using import_helper::HelperResult;
using import_helper::import_in_helper;

namespace {

const std::string kWalk = STYLEIRL_SOURCE_DIR "/assets/motions/walk.bvh";

HelperOptions with_command(std::vector<std::string> command, double timeout_s = 60) {
  HelperOptions o;
  o.command = std::move(command);
  o.timeout_s = timeout_s;
  return o;
}

}  // namespace

TEST_CASE("the helper imports a file into a checked BVH", "[cli][import_helper]") {
  testing::TempDir dir;
  const std::string out = dir.file("walk.bvh");
  const HelperResult r = import_in_helper(kWalk, out, with_command({STYLEIRL_CLI_PATH}));
  INFO(r.error);
  REQUIRE(r.ok);
  CHECK(r.report.find("\"file\": \"" + kWalk + "\"") != std::string::npos);
  CHECK(r.report.find("\"units\": ") != std::string::npos);
  Result<Motion> back = import_motion(out);
  REQUIRE(back.ok());
  Result<Motion> source = import_motion(kWalk);
  REQUIRE(source.ok());
  CHECK(back->num_frames == source->num_frames);
  CHECK(back->skeleton.num_animated_joints() == source->skeleton.num_animated_joints());
}

TEST_CASE("every failure of the helper is one line naming the file", "[cli][import_helper]") {
  testing::TempDir dir;
  const std::string bad = dir.write("model.fbx", "v 0 0 0\n");
  const std::string out = dir.file("out.bvh");
  auto one_line = [&](const HelperResult& r, const std::string& part) {
    CHECK_FALSE(r.ok);
    INFO(r.error);
    CHECK(r.error.rfind(bad + ": ", 0) == 0);
    CHECK(r.error.find('\n') == std::string::npos);
    CHECK(r.error.find(part) != std::string::npos);
  };
  // The child's own error line, without the command's prefix.
  one_line(import_in_helper(bad, out, with_command({STYLEIRL_CLI_PATH})),
           "by its content this is not BVH, FBX, glTF or GLB");
  CHECK_FALSE(std::filesystem::exists(out));
  // A child that crashes, as a parser might on a hostile file.
  one_line(import_in_helper(bad, out, with_command({"/bin/sh", "-c", "kill -SEGV $$", "sh"})),
           "the importer crashed (Segmentation fault); the file is probably malformed");
  // A child that hangs is stopped at the deadline.
  one_line(import_in_helper(bad, out, with_command({"/bin/sh", "-c", "sleep 30", "sh"}, 0.3)),
           "the importer took longer than 0.3 s and was stopped");
  // A child that fails without a word.
  one_line(import_in_helper(bad, out, with_command({"/bin/sh", "-c", "exit 3", "sh"})),
           "the importer failed with exit status 3");
  one_line(import_in_helper(bad, out, with_command({"/nonexistent/styleirl"})),
           "the importer could not be started: cannot run /nonexistent/styleirl");
  one_line(import_in_helper(bad, out, with_command({})), "no command given");
}
