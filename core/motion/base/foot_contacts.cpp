#include "core/motion/base/foot_contacts.h"

#include <algorithm>
#include <cmath>

#include "core/motion/base/forward_kinematics.h"

namespace styleirl {

namespace {

// For each frame, the 5th-percentile height within +-w frames (the planted height nearby).
std::vector<double> windowed_low(const std::vector<double>& h, int w) {
  const int n = static_cast<int>(h.size());
  std::vector<double> out(n), window;
  const int step = std::max(1, w / 16);  // the floor changes slowly: sample it
  for (int f = 0; f < n; f += step) {
    window.assign(h.begin() + std::max(0, f - w), h.begin() + std::min(n, f + w + 1));
    const size_t k = static_cast<size_t>(0.05 * static_cast<double>(window.size()));
    std::nth_element(window.begin(), window.begin() + static_cast<long>(k), window.end());
    for (int g = f; g < std::min(n, f + step); ++g) out[g] = window[k];
  }
  return out;
}

// Flips runs shorter than min_len whose neighbours on both sides agree (or that touch an end
// and are followed by a long run), shortest first in one left-to-right pass per length.
void absorb_short_runs(std::vector<uint8_t>& x, int min_len) {
  const int n = static_cast<int>(x.size());
  for (int len = 1; len < min_len; ++len) {
    int start = 0;
    while (start < n) {
      int end = start;
      while (end < n && x[end] == x[start]) ++end;
      if (end - start <= len && (start > 0 || end < n)) {
        const uint8_t other = x[start] ? 0 : 1;
        for (int f = start; f < end; ++f) x[f] = other;
        // Merged into a neighbour: rescan from the start of that neighbour.
        while (start > 0 && x[start - 1] == other) --start;
        continue;
      }
      start = end;
    }
  }
}

}  // namespace

FootContacts detect_foot_contacts(const Motion& m, const JointRoles& roles,
                                  const ContactParams& params) {
  FootContacts c;
  if (!roles.has_feet() || m.num_frames < 3) return c;
  const int n = m.num_frames;
  const std::vector<Eigen::Vector3d> pos = world_positions(m);
  const size_t J = static_cast<size_t>(m.num_joints());
  const int k = std::max(1, static_cast<int>(std::lround(m.fps / 60.0)));  // +-k frames ~ 1/30 s
  const int w = std::max(1, static_cast<int>(std::lround(params.floor_window_s * m.fps)));
  // The body's ground speed, smoothed over about 0.2 s: a planted foot is slow compared
  // with it (a swing foot moves at twice the body's speed or more).
  std::vector<double> body_speed(n);
  {
    const int h = std::max(1, static_cast<int>(std::lround(0.1 * m.fps)));
    for (int f = 0; f < n; ++f) {
      const int a = std::max(0, f - h), b = std::min(n - 1, f + h);
      const Eigen::Vector3d d = pos[b * J] - pos[a * J];
      body_speed[f] = std::hypot(d.x(), d.z()) * m.fps / (b - a);
    }
  }
  auto planted = [&](int joint) {
    std::vector<uint8_t> out(n, 0);
    if (joint < 0) return out;
    std::vector<double> heights(n);
    for (int f = 0; f < n; ++f) heights[f] = pos[f * J + joint].y();
    const std::vector<double> low = windowed_low(heights, w);
    for (int f = 0; f < n; ++f) {
      const int a = std::max(0, f - k), b = std::min(n - 1, f + k);
      const double speed = (pos[b * J + joint] - pos[a * J + joint]).norm() * m.fps / (b - a);
      const double limit =
          std::max(params.speed_limit_mps, params.relative_speed_limit * body_speed[f]);
      out[f] = heights[f] <= low[f] + params.height_tolerance_m && speed <= limit;
    }
    return out;
  };
  auto foot = [&](int ankle, int toe) {
    std::vector<uint8_t> a = planted(ankle), t = planted(toe);
    for (int f = 0; f < n; ++f) a[f] = a[f] || t[f];
    absorb_short_runs(a, std::max(1, static_cast<int>(std::lround(params.min_run_s * m.fps))) + 1);
    return a;
  };
  c.left = foot(roles.left_foot, roles.left_toe);
  c.right = foot(roles.right_foot, roles.right_toe);
  return c;
}

}  // namespace styleirl
