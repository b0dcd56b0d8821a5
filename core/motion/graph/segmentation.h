#pragma once
// Segmentation of a long take into step-sized clips, cut where a foot touches down (a frame
// at which a foot becomes planted). Cuts closer than min_clip_s to the previous cut or to the
// end of the take are skipped; a stretch longer than max_clip_s without a touch-down (standing,
// a long flight) is split evenly into pieces no longer than that. Neighbouring clips share
// their boundary frame. Without contacts (no feet), the take is cut evenly.

#include <vector>

#include "core/motion/base/clip.h"
#include "core/motion/base/foot_contacts.h"

namespace styleirl {

struct SegmentParams {
  double min_clip_s = 0.25;
  double max_clip_s = 1.2;
  Status validate() const;
};

// Clips covering frames [0, num_frames - 1] of take motion_index. num_frames >= 2.
std::vector<ClipRange> segment_at_contacts(int num_frames, double fps, const FootContacts& contacts,
                                           int motion_index, const SegmentParams& params = {});

// The frames at which either foot touches down (frame 0 is never one).
std::vector<int> touch_down_frames(const FootContacts& contacts);

}  // namespace styleirl
