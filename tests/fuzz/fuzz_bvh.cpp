// libFuzzer target for the BVH import path: arbitrary bytes go through check_bvh_text and,
// when the check accepts them, through the whole import (written to a file, read by Assimp,
// validated). Each stage must either succeed, with a motion that passes Motion::validate(), or
// fail with one line that starts with the file's name. Anything else aborts, and so do
// sanitizer findings.

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "core/motion/io/bvh_check.h"
#include "core/motion/io/motion_import.h"

namespace {

// One line, starting with "<name>: ".
bool well_formed(const std::string& error, const std::string& name) {
  return error.rfind(name + ": ", 0) == 0 && error.size() > name.size() + 2 &&
         error.find('\n') == std::string::npos;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace styleirl;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  static const std::string path = (std::filesystem::temp_directory_path() /
                                   ("styleirl-fuzz-" + std::to_string(getpid()) + ".bvh"))
                                      .string();
  Result<BvhSummary> summary = check_bvh_text(text, path);
  if (!summary.ok()) {
    if (!well_formed(summary.error(), path)) std::abort();
    return 0;
  }
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    if (!out) return 0;  // the disk, not the input
  }
  Result<Motion> motion = import_motion(path);
  if (!motion.ok()) {
    if (!well_formed(motion.error(), path)) std::abort();
    return 0;
  }
  if (!motion->validate().ok()) std::abort();
  return 0;
}
