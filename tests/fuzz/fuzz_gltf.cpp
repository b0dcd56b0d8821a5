// libFuzzer target for glTF and GLB import, through the same path as the CLI: arbitrary bytes
// are written to a file named .glb (when they start with the GLB magic) or .gltf, and go to
// import_motion(), which sniffs the content, runs the pre-checks of format_check.h and only then
// hands the file to Assimp. The import must either succeed, with a motion that passes
// Motion::validate(), or fail with one line that starts with the file's name. The pre-checks
// alone are also run on the bytes, and must agree: a file they refuse never imports.

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "core/motion/io/format_check.h"
#include "core/motion/io/motion_import.h"

namespace {

bool well_formed(const std::string& error, const std::string& name) {
  return error.rfind(name + ": ", 0) == 0 && error.size() > name.size() + 2 &&
         error.find('\n') == std::string::npos;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace styleirl;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  static const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("styleirl-fuzz-gltf-" + std::to_string(getpid()));
  static const bool made = std::filesystem::create_directories(dir) || true;
  (void)made;
  const bool glb = bytes.substr(0, 4) == "glTF";
  const std::string path = (dir / (glb ? "input.glb" : "input.gltf")).string();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out) return 0;  // the disk, not the input
  }
  Result<MotionFormat> format = sniff_motion_format(bytes, path);
  bool checked = format.ok();
  if (!format.ok()) {
    if (!well_formed(format.error(), path)) std::abort();
  } else {
    const Status s = check_motion_content(*format, bytes, path, dir);
    if (!s.ok() && !well_formed(s.error(), path)) std::abort();
    checked = s.ok();
  }
  Result<Motion> motion = import_motion(path);
  if (!motion.ok()) {
    if (!well_formed(motion.error(), path)) std::abort();
    return 0;
  }
  if (!checked) std::abort();  // imported what the pre-checks refuse
  if (!motion->validate().ok()) std::abort();
  return 0;
}
