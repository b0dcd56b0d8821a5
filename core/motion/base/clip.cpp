#include "core/motion/base/clip.h"

#include <cmath>

namespace styleirl {

void Motion::keep_frames(int first, int last) {
  assert(0 <= first && first <= last && last < num_frames);
  const size_t j = static_cast<size_t>(num_joints());
  rotations.erase(rotations.begin() + static_cast<long>((last + 1) * j), rotations.end());
  rotations.erase(rotations.begin(), rotations.begin() + static_cast<long>(first * j));
  root_translations.erase(root_translations.begin() + last + 1, root_translations.end());
  root_translations.erase(root_translations.begin(), root_translations.begin() + first);
  num_frames = last - first + 1;
}

Status Motion::validate() const {
  if (Status s = skeleton.validate(); !s) return Error{source + ": " + s.error()};
  if (!(fps > 0) || !std::isfinite(fps)) {
    return Error{source + ": the frame rate must be positive, got " + std::to_string(fps)};
  }
  if (num_frames < 1) return Error{source + ": has no frames"};
  const size_t j = static_cast<size_t>(num_joints());
  if (rotations.size() != j * static_cast<size_t>(num_frames) ||
      root_translations.size() != static_cast<size_t>(num_frames)) {
    return Error{source + ": the frame arrays do not match " + std::to_string(num_frames) +
                 " frames of " + std::to_string(j) + " joints"};
  }
  for (int f = 0; f < num_frames; ++f) {
    if (!root_translations[f].allFinite()) {
      return Error{source + ": frame " + std::to_string(f) +
                   ": the root translation is not finite"};
    }
    const std::span<const Eigen::Quaterniond> q = frame_rotations(f);
    for (size_t i = 0; i < j; ++i) {
      const double n = q[i].norm();
      if (!std::isfinite(n) || std::abs(n - 1.0) > 1e-3) {
        return Error{source + ": frame " + std::to_string(f) + ": joint '" + skeleton.names[i] +
                     "' has " +
                     (std::isfinite(n) ? "a rotation that is not a unit quaternion"
                                       : "a non-finite rotation")};
      }
    }
  }
  return {};
}

}  // namespace styleirl
