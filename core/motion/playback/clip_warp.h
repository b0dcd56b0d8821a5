#pragma once
// Clip warping (Lee & Popovic 2010, Section 3, after Lee et al. 2009's parameterized clips):
// a clip is bent slightly so that its end lands exactly where a scenario's discretization
// wants it, on a grid cell centre and an angle slot.
//
// The warp is a displacement map on the root: at clip progress s(u) = smoothstep(u), u from 0
// at the first frame to 1 at the last, the root is moved by s * delta (ground, world frame)
// and the whole body turned about the root by s * dtheta. So the first frame is unchanged,
// the last lands exactly on the target, and the correction has zero rate at both ends (no
// jump in velocity across a transition). Joint rotations below the root are untouched.
//
// Warps are bounded (WarpBounds): a larger correction would show as sliding feet, so
// make_warp() refuses it with an error saying by how much it is exceeded.

#include <span>

#include <Eigen/Geometry>

#include "core/motion/base/clip.h"
#include "core/motion/base/root_motion.h"
#include "core/util/result.h"

namespace styleirl {

struct WarpBounds {
  double translation_m = 0.15;         // allowed end movement ...
  double translation_fraction = 0.15;  // ... or this fraction of the clip's travel, if larger
  double rotation_rad = 0.26;          // allowed |dtheta| (15 degrees) ...
  double rotation_fraction = 0.1;      // ... plus this fraction of the clip's own turn
};

struct ClipWarp {
  Eigen::Vector2d delta = Eigen::Vector2d::Zero();  // world ground (x, z) at the end
  double dtheta = 0;                                // radians at the end
};

// The target nearest to a clip's own end on a world grid of cell_m cells (centres at whole
// multiples) and slot_rad angle slots, for a clip that starts on a cell centre facing slot
// heading start_heading: returned as a displacement in the clip's start frame.
Displacement snap_to_grid(const Displacement& own, double start_heading, double cell_m,
                          double slot_rad);

// The warp that turns a clip's own displacement into target (both in the start frame of a
// clip starting with heading start_heading), or an error if it exceeds bounds.
Result<ClipWarp> make_warp(const Displacement& own, const Displacement& target,
                           double start_heading, const WarpBounds& bounds = {});

// The clip's frames with the warp applied (a new take of clip.num_frames() frames). The
// clip's first frame is taken as placed: frame 0 of the result equals it.
Motion warp_clip(const Motion& motion, const ClipRange& clip, const ClipWarp& warp);

// Local rotations and root position of a (warped or not) take at time t seconds, between
// frames: root positions interpolated linearly, rotations by slerp. t is clamped to the take.
void sample_pose(const Motion& motion, double t, std::span<Eigen::Quaterniond> rotations,
                 Eigen::Vector3d& root);

}  // namespace styleirl
