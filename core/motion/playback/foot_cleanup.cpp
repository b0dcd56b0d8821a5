#include "core/motion/playback/foot_cleanup.h"

#include <algorithm>
#include <cmath>

#include "core/motion/base/forward_kinematics.h"
#include "core/motion/base/motion_math.h"
#include "core/motion/base/root_motion.h"
#include "core/motion/base/two_bone_ik.h"

namespace styleirl {

namespace {

// Each value raised to the largest within +-w frames, then averaged over +-w frames: a smooth
// curve that is at least the input wherever the input is above zero and flat.
std::vector<double> smooth_bumps(const std::vector<double>& x, int w) {
  const int n = static_cast<int>(x.size());
  std::vector<double> peak(x.size(), 0.0), out(x.size(), 0.0);
  for (int f = 0; f < n; ++f) {
    for (int g = std::max(0, f - w); g <= std::min(n - 1, f + w); ++g)
      peak[f] = std::max(peak[f], x[g]);
  }
  for (int f = 0; f < n; ++f) {
    double sum = 0;
    for (int g = f - w; g <= f + w; ++g) sum += peak[std::clamp(g, 0, n - 1)];
    out[f] = sum / (2 * w + 1);
  }
  return out;
}

// Where the reference says the ankle is in frames [first, last], given it is at `at` in frame
// `anchor`: the sum of its steps (zero without a reference).
std::vector<Eigen::Vector3d> reference_track(const std::vector<Eigen::Vector3d>* steps, int first,
                                             int last, int anchor, const Eigen::Vector3d& at) {
  std::vector<Eigen::Vector3d> track(static_cast<size_t>(last - first + 1), at);
  if (!steps) return track;
  for (int f = anchor + 1; f <= last; ++f) track[f - first] = track[f - 1 - first] + (*steps)[f];
  for (int f = anchor - 1; f >= first; --f)
    track[f - first] = track[f + 1 - first] - (*steps)[f + 1];
  return track;
}

// A leg and, per frame, the correction its ankle needs (empty when the leg is not cleaned).
struct Foot {
  LegChain chain;
  std::vector<Eigen::Vector3d> offset;
};

// The ankle corrections of one foot: in each planted run, toward the run's middle-frame
// position plus the reference's steps; outside it, fading out over `fade` frames. Counts the
// runs into `runs`.
std::vector<Eigen::Vector3d> foot_offsets(const std::vector<Eigen::Vector3d>& pos, size_t J,
                                          int ankle_joint, const std::vector<uint8_t>& planted,
                                          const std::vector<Eigen::Vector3d>* steps, int fade,
                                          bool pin_height, int& runs) {
  const int n = static_cast<int>(planted.size());
  std::vector<Eigen::Vector3d> offset(planted.size(), Eigen::Vector3d::Zero());
  auto ankle = [&](int f) -> const Eigen::Vector3d& {
    return pos[static_cast<size_t>(f) * J + static_cast<size_t>(ankle_joint)];
  };
  for (const std::pair<int, int>& run : planted_runs(planted)) {
    const int first = run.first, last = run.second;  // named, not bound: lambdas capture them
    ++runs;
    const int mid = (first + last) / 2;
    const std::vector<Eigen::Vector3d> target =
        reference_track(steps, first, last, mid, ankle(mid));
    auto correction = [&](int f) {
      Eigen::Vector3d c = target[f - first] - ankle(f);
      if (!steps && !pin_height) c.y() = 0;
      return c;
    };
    for (int f = first; f <= last; ++f) offset[f] += correction(f);
    const Eigen::Vector3d c_first = correction(first), c_last = correction(last);
    for (int i = 1; i <= fade; ++i) {
      const double w = 1 - smoothstep(static_cast<double>(i) / (fade + 1));
      if (first - i >= 0 && !planted[first - i]) offset[first - i] += w * c_first;
      if (last + i < n && !planted[last + i]) offset[last + i] += w * c_last;
    }
  }
  return offset;
}

// How far to lower the root in each frame so every corrected ankle is within reach_fraction of
// its leg's length (Kovar et al. adjust the root too), smoothed over `fade` frames so it does
// not pop. A leg the animation itself stretches further is left as stretched, up to what the IK
// reaches.
std::vector<double> root_drops(const std::vector<Eigen::Vector3d>& pos, size_t J,
                               const Foot (&feet)[2], double reach_fraction, int fade) {
  const size_t n = pos.size() / J;
  std::vector<double> drop(n, 0.0);
  for (const Foot& foot : feet) {
    if (foot.offset.empty()) continue;
    const size_t h = static_cast<size_t>(foot.chain.hip), k = static_cast<size_t>(foot.chain.knee),
                 a = static_cast<size_t>(foot.chain.ankle);
    for (size_t f = 0; f < n; ++f) {
      const size_t row = f * J;
      const double length =
          (pos[row + k] - pos[row + h]).norm() + (pos[row + a] - pos[row + k]).norm();
      const double reach =
          std::min(std::max(reach_fraction * length, (pos[row + a] - pos[row + h]).norm()),
                   kMaxReachFraction * length - 1e-7);
      const Eigen::Vector3d d = pos[row + a] + foot.offset[f] - pos[row + h];
      const double across = std::hypot(d.x(), d.z());
      if (d.norm() <= reach || across >= reach) continue;  // within reach, or no drop helps
      drop[f] = std::max(drop[f], -d.y() - std::sqrt(reach * reach - across * across));
    }
  }
  return smooth_bumps(drop, std::max(1, fade));
}

}  // namespace

Status FootCleanupParams::validate() const {
  if (!std::isfinite(blend_s) || blend_s < 0) {
    return Error{"the foot cleanup blend time must be 0 s or more, not " + std::to_string(blend_s)};
  }
  if (!(reach_fraction > 0.5 && reach_fraction <= kMaxReachFraction)) {
    return Error{"the foot cleanup reach fraction must be in (0.5, " +
                 std::to_string(kMaxReachFraction) + "], not " + std::to_string(reach_fraction)};
  }
  return {};
}

std::vector<std::pair<int, int>> planted_runs(const std::vector<uint8_t>& planted) {
  std::vector<std::pair<int, int>> runs;
  const int n = static_cast<int>(planted.size());
  for (int f = 0; f < n;) {
    if (!planted[f]) {
      ++f;
      continue;
    }
    int g = f;
    while (g + 1 < n && planted[g + 1]) ++g;
    runs.emplace_back(f, g);
    f = g + 1;
  }
  return runs;
}

Result<FootCleanupReport> clean_foot_skate(Motion& m, const JointRoles& roles,
                                           const FootContacts& contacts,
                                           const FootCleanupParams& params,
                                           const FootReference* reference) {
  if (Status s = params.validate(); !s.ok()) return Error{s.error()};
  FootCleanupReport report;
  const int n = m.num_frames;
  if (!roles.has_feet() || contacts.empty()) {
    report.warnings.push_back(m.source + ": no feet or no contacts; feet not cleaned");
    return report;
  }
  if (contacts.num_frames() != n || static_cast<int>(contacts.right.size()) != n) {
    return Error{m.source + ": foot contacts for " + std::to_string(contacts.num_frames()) +
                 " frames, the take has " + std::to_string(n)};
  }
  if (reference && (static_cast<int>(reference->left.size()) != n ||
                    static_cast<int>(reference->right.size()) != n)) {
    return Error{m.source + ": a foot reference for " + std::to_string(reference->left.size()) +
                 " frames, the take has " + std::to_string(n)};
  }
  const size_t J = static_cast<size_t>(m.num_joints());
  const std::vector<Eigen::Vector3d> pos = world_positions(m);
  const int fade = static_cast<int>(std::lround(params.blend_s * m.fps));

  Foot feet[2];
  const int foot_joint[2] = {roles.left_foot, roles.right_foot};
  const int leg_top[2] = {roles.left_leg_top, roles.right_leg_top};
  const std::vector<uint8_t>* planted[2] = {&contacts.left, &contacts.right};
  const std::vector<Eigen::Vector3d>* steps[2] = {reference ? &reference->left : nullptr,
                                                  reference ? &reference->right : nullptr};
  for (int side = 0; side < 2; ++side) {
    feet[side].chain = leg_chain(m.skeleton, foot_joint[side], leg_top[side]);
    if (feet[side].chain.ankle < 0) {
      report.warnings.push_back(m.source + ": no hip-knee-ankle chain for the " +
                                (side == 0 ? "left" : "right") + " foot; not cleaned");
      continue;
    }
    feet[side].offset = foot_offsets(pos, J, feet[side].chain.ankle, *planted[side], steps[side],
                                     fade, params.pin_height, report.runs);
  }
  const std::vector<double> drop = root_drops(pos, J, feet, params.reach_fraction, fade);

  std::vector<Eigen::Vector3d> frame_pos(J);
  std::vector<Eigen::Quaterniond> frame_rot(J);
  for (int f = 0; f < n; ++f) {
    bool any = drop[f] > 0;
    for (const Foot& foot : feet)
      any = any || (!foot.offset.empty() && foot.offset[f].norm() > 1e-12);
    if (!any) continue;
    m.root_translations[f].y() -= drop[f];
    report.max_root_drop_m = std::max(report.max_root_drop_m, drop[f]);
    frame_pose(m, f, frame_pos, frame_rot);
    const Eigen::Vector3d forward = body_forward(m, roles, frame_pos, frame_rot);
    // The legs are separate subtrees, so both solve from the same forward kinematics.
    for (const Foot& foot : feet) {
      if (foot.offset.empty() || (foot.offset[f].norm() <= 1e-12 && drop[f] <= 0)) continue;
      const Eigen::Vector3d target =
          pos[static_cast<size_t>(f) * J + static_cast<size_t>(foot.chain.ankle)] + foot.offset[f];
      report.max_correction_m = std::max(report.max_correction_m, foot.offset[f].norm());
      ++report.ik_frames;
      if (!apply_leg_ik(m.skeleton, foot.chain, m.frame_rotations(f), frame_pos, frame_rot, target,
                        forward)) {
        ++report.unreached;
      }
    }
  }
  return report;
}

FootSlide measure_foot_slide(const Motion& m, const JointRoles& roles, const FootContacts& contacts,
                             bool ground_only, const FootReference* reference) {
  FootSlide slide;
  if (!roles.has_feet() || contacts.num_frames() != m.num_frames) return slide;
  const size_t J = static_cast<size_t>(m.num_joints());
  const std::vector<Eigen::Vector3d> pos = world_positions(m);
  const int joint[2] = {roles.left_foot, roles.right_foot};
  const std::vector<uint8_t>* planted[2] = {&contacts.left, &contacts.right};
  const std::vector<Eigen::Vector3d>* steps[2] = {reference ? &reference->left : nullptr,
                                                  reference ? &reference->right : nullptr};
  for (int side = 0; side < 2; ++side) {
    const size_t a = static_cast<size_t>(joint[side]);
    for (const auto& [first, last] : planted_runs(*planted[side])) {
      ++slide.runs;
      const std::vector<Eigen::Vector3d> track =
          reference_track(steps[side], first, last, first, pos[static_cast<size_t>(first) * J + a]);
      for (int f = first; f <= last; ++f) {
        Eigen::Vector3d d = pos[static_cast<size_t>(f) * J + a] - track[f - first];
        if (ground_only) d.y() = 0;
        slide.max_m = std::max(slide.max_m, d.norm());
      }
    }
  }
  return slide;
}

}  // namespace styleirl
