#pragma once
// normalize_motion: brings a take as imported (file units and axes) to the form everything
// downstream assumes: metres, +Y up, the first frame's root on the ground origin facing +Z,
// the floor at height 0, no leading T-pose frame, and the root translation a world position.
//
// Steps, in order (each can be forced instead of detected, see NormalizeOptions):
// 1. Up axis: the axis (+-X, +-Y, +-Z) closest to the mean vector from the feet to the tops
//    of the legs over the take (legs stand up in bipeds and quadrupeds alike; the head or the
//    root stands in when the legs' tops are not found).
// 2. Root offset: when a BVH root has both a nonzero OFFSET and position channels, some tools
//    add the two and some (Assimp) use the channels alone. The choice that puts the lowest
//    joint nearer the floor wins (cmu_iclone variant B: channels are small relative values
//    and the OFFSET holds the hips' 105 cm height).
// 3. Units: a pose-independent size (root-to-head plus root-to-foot bone lengths, or twice the
//    leg without a head) is compared with a typical adult's 1.45 m for each of metres,
//    centimetres, millimetres and the CMU unit (2.54 / 0.45 cm = 0.0564 m); the nearest in
//    ratio wins. Inches are never guessed (they sit too near the CMU unit); state them.
// 4. Leading T-pose: a first frame whose pose jumps to the next one (more than 8 times the
//    take's median frame-to-frame change and faster than 1 m/s) is dropped, with the frames
//    after it up to the last one that still changes more than 3 times the median before the
//    change first falls to the median (the cgspeed conversions put a T-pose at frame 0; the
//    DAZ-friendly ones also blend out of it over the next 7 frames).
// 5. Facing and origin: rotated about +Y so the first frame faces +Z (body_forward() of
//    root_motion.h: the hips' and shoulders' right-to-left axes crossed with up), moved so its
//    root is over the origin, and shifted so the floor (the 5th percentile over frames of the
//    lowest foot point) is at height 0.

#include <optional>
#include <string>

#include "core/motion/base/clip.h"
#include "core/util/result.h"

namespace styleirl {

enum class LengthUnit { kMetres, kCentimetres, kMillimetres, kCmu, kInches };

// "m", "cm", "mm", "cmu", "in".
const char* unit_name(LengthUnit unit);
double metres_per(LengthUnit unit);
// Parses a unit name (as above); nullopt if unknown.
std::optional<LengthUnit> parse_unit(const std::string& name);

enum class RootOffsetRule { kDetect, kAdd, kIgnore };

struct NormalizeOptions {
  std::optional<LengthUnit> units;  // nullopt: detect
  std::optional<int> up_axis;       // 0, 1, 2 for X, Y, Z; nullopt: detect
  bool up_negative = false;         // with up_axis: the axis points down
  RootOffsetRule root_offset = RootOffsetRule::kDetect;
  bool drop_leading_tpose = true;
  bool align_start = true;    // step 5's rotation and horizontal move
  bool floor_at_zero = true;  // step 5's vertical shift
};

struct NormalizeReport {
  LengthUnit units = LengthUnit::kMetres;
  bool units_detected = true;
  double metres_per_unit = 1;
  double size_m = 0;      // the size measure of step 3, in metres
  std::string up = "+y";  // the file's up axis
  bool root_offset_added = false;
  int dropped_leading_frames = 0;
  double facing_turn_rad = 0;  // rotation applied about +Y
  double floor_shift_m = 0;    // vertical shift applied
};

// Normalizes motion in place; warnings go to motion.warnings. Fails only when the result is
// unusable (fewer than two frames left).
Result<NormalizeReport> normalize_motion(Motion& motion, const NormalizeOptions& options = {});

}  // namespace styleirl
