#pragma once
// write_bvh: a Motion as BVH text. The hierarchy is written depth first from the root; the
// root gets 6 channels (Xposition Yposition Zposition, then its rotations), every other joint
// 3 rotation channels, and end sites become "End Site" blocks. Rotations are written as Euler
// angles in degrees in the channel order `rotation_order` ("ZXY": Zrotation Xrotation
// Yrotation, meaning R = Rz Rx Ry), with `precision` digits after the point, so the text is
// deterministic for a given Motion. Rest rotations are not part of BVH: each frame's local
// rotations are written as they are, and the rest pose read back has identity rotations.

#include <string>

#include "core/motion/base/clip.h"
#include "core/util/result.h"

namespace styleirl {

struct BvhWriteOptions {
  std::string rotation_order = "ZXY";  // any order of X, Y and Z
  int precision = 4;                   // digits after the decimal point
  Status validate() const;
};

std::string write_bvh(const Motion& motion, const BvhWriteOptions& options = {});

// Writes write_bvh() to path; the error names the path.
Status save_bvh(const Motion& motion, const std::string& path, const BvhWriteOptions& options = {});

}  // namespace styleirl
