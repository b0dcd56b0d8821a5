#include "core/motion/graph/segmentation.h"

#include <cmath>

namespace styleirl {

Status SegmentParams::validate() const {
  if (!(min_clip_s > 0) || !(max_clip_s >= 2 * min_clip_s) || !std::isfinite(max_clip_s)) {
    return Error{"segmentation needs 0 < min_clip_s and 2 min_clip_s <= max_clip_s"};
  }
  return {};
}

std::vector<int> touch_down_frames(const FootContacts& c) {
  std::vector<int> out;
  for (int f = 1; f < c.num_frames(); ++f) {
    if ((c.left[f] && !c.left[f - 1]) || (c.right[f] && !c.right[f - 1])) out.push_back(f);
  }
  return out;
}

std::vector<ClipRange> segment_at_contacts(int num_frames, double fps, const FootContacts& contacts,
                                           int motion_index, const SegmentParams& params) {
  assert(num_frames >= 2 && params.validate().ok());
  const int last = num_frames - 1;
  const double min_frames = params.min_clip_s * fps;
  std::vector<int> cuts = {0};
  if (!contacts.empty()) {
    for (int f : touch_down_frames(contacts)) {
      if (f - cuts.back() >= min_frames && last - f >= min_frames) cuts.push_back(f);
    }
  }
  cuts.push_back(last);
  std::vector<ClipRange> clips;
  const double max_frames = params.max_clip_s * fps;
  for (size_t i = 0; i + 1 < cuts.size(); ++i) {
    const int a = cuts[i], b = cuts[i + 1];
    const int pieces = std::max(1, static_cast<int>(std::ceil((b - a) / max_frames - 1e-9)));
    for (int p = 0; p < pieces; ++p) {
      const int from = a + static_cast<int>(std::lround(static_cast<double>(b - a) * p / pieces));
      const int to =
          a + static_cast<int>(std::lround(static_cast<double>(b - a) * (p + 1) / pieces));
      if (to > from) clips.push_back({motion_index, from, to});
    }
  }
  return clips;
}

}  // namespace styleirl
