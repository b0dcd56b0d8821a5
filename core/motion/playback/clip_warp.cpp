#include "core/motion/playback/clip_warp.h"

#include <algorithm>
#include <cmath>

#include "core/motion/base/motion_math.h"

namespace styleirl {

namespace {

// From the start frame (left, forward) of heading theta to world (x, z).
Eigen::Vector2d to_world(const Eigen::Vector2d& local, double theta) {
  const double s = std::sin(theta), c = std::cos(theta);
  return {local.x() * c + local.y() * s, -local.x() * s + local.y() * c};
}

}  // namespace

Displacement snap_to_grid(const Displacement& own, double start_heading, double cell_m,
                          double slot_rad) {
  const Eigen::Vector2d end = to_world({own.dx, own.dz}, start_heading);
  const Eigen::Vector2d snapped(cell_m * std::round(end.x() / cell_m),
                                cell_m * std::round(end.y() / cell_m));
  const Eigen::Vector2d local = to_facing_frame(snapped, start_heading);
  Displacement target;
  target.dx = local.x();
  target.dz = local.y();
  const double end_heading = start_heading + own.dtheta;
  target.dtheta = slot_rad * std::round(end_heading / slot_rad) - start_heading;
  return target;
}

Result<ClipWarp> make_warp(const Displacement& own, const Displacement& target,
                           double start_heading, const WarpBounds& bounds) {
  ClipWarp w;
  w.dtheta = target.dtheta - own.dtheta;
  // warp_clip() turns the path about its start by dtheta, which moves the end too; delta is
  // what is left to move after that.
  const Eigen::Vector2d own_end(own.dx, own.dz), target_end(target.dx, target.dz);
  const Eigen::Vector2d bent = to_world(own_end, w.dtheta);
  w.delta = to_world(target_end - bent, start_heading);
  const double travel = own_end.norm();
  const double max_move = std::max(bounds.translation_m, bounds.translation_fraction * travel);
  const double max_turn = bounds.rotation_rad + bounds.rotation_fraction * std::abs(own.dtheta);
  const double moved = (target_end - own_end).norm();
  if (moved > max_move + 1e-12) {
    return Error{"the warp moves the clip's end by " + std::to_string(moved) +
                 " m, more than the " + std::to_string(max_move) + " m allowed"};
  }
  if (std::abs(w.dtheta) > max_turn + 1e-12) {
    return Error{"the warp turns the clip's end by " + std::to_string(w.dtheta) +
                 " rad, more than the " + std::to_string(max_turn) + " rad allowed"};
  }
  return w;
}

Motion warp_clip(const Motion& m, const ClipRange& clip, const ClipWarp& warp) {
  Motion out = m;
  out.keep_frames(clip.first, clip.last);
  const int n = out.num_frames;
  const Eigen::Vector3d pivot_start = out.root_translations[0];
  for (int f = 0; f < n; ++f) {
    const double s = smoothstep(n > 1 ? static_cast<double>(f) / (n - 1) : 1.0);
    const Eigen::Quaterniond turn(Eigen::AngleAxisd(s * warp.dtheta, Eigen::Vector3d::UnitY()));
    // Turn about the clip's starting root (so the path bends, not just the body), then move.
    Eigen::Vector3d p = pivot_start + turn * (out.root_translations[f] - pivot_start);
    p += s * Eigen::Vector3d(warp.delta.x(), 0, warp.delta.y());
    out.root_translations[f] = p;
    out.frame_rotations(f)[0] = (turn * out.frame_rotations(f)[0]).normalized();
  }
  return out;
}

void sample_pose(const Motion& m, double t, std::span<Eigen::Quaterniond> rotations,
                 Eigen::Vector3d& root) {
  assert(rotations.size() == static_cast<size_t>(m.num_joints()));
  const double x = std::clamp(t * m.fps, 0.0, static_cast<double>(m.num_frames - 1));
  const int a = std::min(static_cast<int>(x), m.num_frames - 1);
  const int b = std::min(a + 1, m.num_frames - 1);
  const double w = x - a;
  root = (1 - w) * m.root_translations[a] + w * m.root_translations[b];
  const std::span<const Eigen::Quaterniond> qa = m.frame_rotations(a), qb = m.frame_rotations(b);
  for (size_t j = 0; j < rotations.size(); ++j) rotations[j] = qa[j].slerp(w, qb[j]).normalized();
}

}  // namespace styleirl
