#pragma once
// Stick figures of a take as a PNG, for looking at motion without the studio: a side view
// (the character's forward to the right, up) and a front view, one pose every `step` frames
// laid out left to right, each pose placed relative to its own root so they do not overlap.
// Left limbs are drawn red, right limbs blue, the floor grey. The PNG is RGB, 8-bit, with
// stored (uncompressed) deflate blocks, so the writer needs no library.

#include <string>
#include <vector>

#include "core/motion/base/clip.h"
#include "core/util/result.h"

namespace styleirl::cli {

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;  // row-major, 3 bytes a pixel
};

// Frames first, first + step, ... (at most `count` poses).
Image sketch_motion(const Motion& motion, int first, int step, int count);

Status write_png(const Image& image, const std::string& path);

}  // namespace styleirl::cli
