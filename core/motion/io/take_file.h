#pragma once
// The take file, "styleirl-take/1": one normalized Motion and its NormalizeReport, exactly as
// they are in memory (every double bit for bit, rest rotations included). It is how an import
// done in another process (`styleirl motion import --format take`, the CLI's forked import)
// hands its result back; BVH text would round the values and drop the rest rotations.
//
// Little-endian, no padding:
//   8 bytes magic 0x89 'S' 'I' 'R' 'L' 'T' 'K' '1'; u32 version (1);
//   string source; u32 J; J x (string name, i32 parent, 3 f64 offset, 4 f64 rest w x y z,
//   u8 end site); f64 fps; u32 F; f64 metres_per_unit; u8 root_offset_ambiguous;
//   F x J x 4 f64 rotations (w x y z); F x 3 f64 root translations; u32 W; W strings;
//   the report: u8 units, u8 units_detected, f64 metres_per_unit, f64 size_m, string up,
//   u8 root_offset_added, i32 dropped_leading_frames, f64 facing_turn_rad, f64 floor_shift_m;
//   and nothing after it. A string is a u32 byte count and its bytes.
//
// Reading checks every count against the bytes left before it allocates, caps the take at
// kMaxJointFrames, and ends with Motion::validate(), so a truncated or hostile file is one
// error starting with the path, never a crash or a large allocation.

#include <string>
#include <string_view>

#include "core/motion/base/clip.h"
#include "core/motion/io/normalize.h"
#include "core/util/result.h"

namespace styleirl {

struct TakeFile {
  Motion motion;
  NormalizeReport report;
};

std::string write_take(const Motion& motion, const NormalizeReport& report);
// Errors start with where.
Result<TakeFile> read_take(std::string_view bytes, const std::string& where);

// Writes to a temporary file beside path, then renames it into place.
Status save_take(const Motion& motion, const NormalizeReport& report, const std::string& path);
Result<TakeFile> load_take(const std::string& path);

}  // namespace styleirl
