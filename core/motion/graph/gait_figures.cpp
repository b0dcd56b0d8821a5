#include "core/motion/graph/gait_figures.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/motion/base/forward_kinematics.h"

namespace styleirl {

namespace {

constexpr double kDeg = 180 / std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double median(std::vector<double> v) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(std::lround(p * static_cast<double>(v.size() - 1)))];
}

struct Run {
  int begin, end;  // [begin, end)
};

// Runs of `value` in a contact track that neither start nor end the take.
std::vector<Run> inner_runs(const std::vector<uint8_t>& c, uint8_t value) {
  std::vector<Run> runs;
  const int n = static_cast<int>(c.size());
  for (int f = 0; f < n;) {
    int e = f;
    while (e < n && c[e] == c[f]) ++e;
    if (c[f] == value && f > 0 && e < n) runs.push_back({f, e});
    f = e;
  }
  return runs;
}

double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

// Per-frame tracks of one side.
struct Side {
  int foot = -1, knee = -1, hip = -1, toe = -1, hand = -1;
  std::vector<double> knee_deg, pitch_deg, ankle_y, toe_y, fore, hand_fore, lateral;
};

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const size_t n = a.size();
  if (n < 2) return 0;
  double ma = 0, mb = 0;
  for (size_t i = 0; i < n; ++i) ma += a[i], mb += b[i];
  ma /= static_cast<double>(n);
  mb /= static_cast<double>(n);
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < n; ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0;
}

int hand_of(const Skeleton& s, int arm_top) {
  // The arm's chain end below the upper arm: upper arm -> forearm -> hand.
  int j = arm_top;
  for (int depth = 0; depth < 2 && j >= 0; ++depth) {
    int child = -1;
    for (int c = 0; c < s.num_joints(); ++c) {
      if (s.parents[c] == j && !s.end_site[c]) child = child < 0 ? c : child;
    }
    j = child;
  }
  return j;
}

void fill_tracks(const Motion& m, const TakeAnalysis& a, Side side[2]) {
  const std::vector<Eigen::Vector3d> p = world_positions(m);
  const size_t J = static_cast<size_t>(m.num_joints());
  for (int f = 0; f < m.num_frames; ++f) {
    const double th = a.root.raw_heading[f];
    const Eigen::Vector3d fwd(std::sin(th), 0, std::cos(th)), left(std::cos(th), 0, -std::sin(th));
    const auto at = [&](int j) { return p[f * J + j]; };
    for (int k = 0; k < 2; ++k) {
      Side& s = side[k];
      const Eigen::Vector3d ankle = at(s.foot), knee = at(s.knee), hip = at(s.hip);
      s.knee_deg.push_back(angle_between(knee - hip, ankle - knee) * kDeg);
      const Eigen::Vector3d foot = s.toe >= 0 ? at(s.toe) - ankle : fwd;
      s.pitch_deg.push_back(std::atan2(foot.y(), std::hypot(foot.x(), foot.z())) * kDeg);
      s.ankle_y.push_back(ankle.y());
      s.toe_y.push_back(s.toe >= 0 ? at(s.toe).y() : ankle.y());
      s.fore.push_back((ankle - at(0)).dot(fwd));
      s.lateral.push_back(ankle.dot(left));
      if (s.hand >= 0) s.hand_fore.push_back((at(s.hand) - at(0)).dot(fwd));
    }
  }
}

// Frames at which a foot plants after both feet were up for at least 0.1 s.
std::vector<int> landings(const FootContacts& c, double fps) {
  std::vector<int> out;
  int airborne = 0;
  for (int f = 0; f < c.num_frames(); ++f) {
    const bool down = c.left[f] || c.right[f];
    if (down && airborne >= std::max(1.0, 0.1 * fps)) out.push_back(f);
    airborne = down ? 0 : airborne + 1;
  }
  return out;
}

void stance_figures(const TakeAnalysis& a, const Side side[2], GaitFigures& g) {
  std::vector<double> all, contact, loading, mid, strike, off, clearance, toe_clearance;
  for (int k = 0; k < 2; ++k) {
    const std::vector<uint8_t>& c = k == 0 ? a.contacts.left : a.contacts.right;
    const Side& s = side[k];
    for (const Run& r : inner_runs(c, 1)) {
      const int n = r.end - r.begin;
      if (n < 3) continue;
      ++g.stances;
      double peak = -1e9, low = 1e9;
      std::vector<double> pitch;
      for (int f = r.begin; f < r.end; ++f) {
        const double u = (f - r.begin) / static_cast<double>(n - 1);
        all.push_back(s.knee_deg[f]);
        pitch.push_back(s.pitch_deg[f]);
        if (u <= 0.4) peak = std::max(peak, s.knee_deg[f]);
        if (u >= 0.3 && u <= 0.7) low = std::min(low, s.knee_deg[f]);
      }
      contact.push_back(s.knee_deg[r.begin]);
      loading.push_back(peak);
      mid.push_back(low);
      const double flat = median(pitch);
      strike.push_back(s.pitch_deg[r.begin] - flat);
      off.push_back(s.pitch_deg[r.end - 1] - flat);
    }
    for (const Run& r : inner_runs(c, 0)) {
      const double base = std::min(s.ankle_y[r.begin - 1], s.ankle_y[r.end]);
      double top = base;
      for (int f = r.begin; f < r.end; ++f) top = std::max(top, s.ankle_y[f]);
      clearance.push_back(top - base);
      const double toe_base = std::min(s.toe_y[r.begin - 1], s.toe_y[r.end]);
      double toe_top = toe_base;
      for (int f = r.begin; f < r.end; ++f) toe_top = std::max(toe_top, s.toe_y[f]);
      toe_clearance.push_back(toe_top - toe_base);
    }
  }
  g.stance_knee_low_deg = percentile(all, 0.05);
  g.stance_knee_high_deg = percentile(all, 0.95);
  g.knee_at_contact_deg = median(contact);
  g.knee_loading_peak_deg = median(loading);
  g.knee_midstance_deg = median(mid);
  g.heel_strike_pitch_deg = median(strike);
  g.toe_off_pitch_deg = median(off);
  g.swing_clearance_m = median(clearance);
  g.toe_clearance_m = median(toe_clearance);
  std::vector<double> planted;
  for (int k = 0; k < 2; ++k) {
    const std::vector<uint8_t>& c = k == 0 ? a.contacts.left : a.contacts.right;
    for (size_t f = 0; f < c.size(); ++f) {
      if (c[f]) planted.push_back(side[k].ankle_y[f]);
    }
  }
  g.planted_ankle_m = percentile(planted, 0.05);
}

double angular_speed(const Motion& m, int joint, int f) {
  const Eigen::Quaterniond& a = m.frame_rotations(f)[joint];
  const Eigen::Quaterniond& b = m.frame_rotations(f + 1)[joint];
  return a.angularDistance(b) * m.fps * kDeg;
}

void speed_figures(const Motion& m, const TakeAnalysis& a, const Side side[2], GaitFigures& g) {
  const std::vector<int> land = landings(a.contacts, m.fps);
  g.landings = static_cast<int>(land.size());
  g.landing_knee_deg = land.empty() ? kNaN : 0;
  for (const int l : land) {
    for (int f = l; f < std::min(m.num_frames, l + static_cast<int>(0.3 * m.fps) + 1); ++f) {
      g.landing_knee_deg = std::max({g.landing_knee_deg, side[0].knee_deg[f], side[1].knee_deg[f]});
    }
  }
  const int near = static_cast<int>(std::ceil(0.1 * m.fps));
  for (int f = 0; f + 1 < m.num_frames; ++f) {
    const bool by_landing = std::any_of(land.begin(), land.end(),
                                        [&](int l) { return f + 1 >= l - near && f <= l + near; });
    for (int k = 0; k < 2; ++k) {
      g.max_leg_difference_deg =
          std::max(g.max_leg_difference_deg, std::abs(side[0].knee_deg[f] - side[1].knee_deg[f]));
      if (by_landing) continue;
      g.max_knee_speed_dps = std::max(g.max_knee_speed_dps, angular_speed(m, side[k].knee, f));
      g.max_hip_speed_dps = std::max(g.max_hip_speed_dps, angular_speed(m, side[k].hip, f));
    }
  }
  g.min_passing_gap_m = std::numeric_limits<double>::infinity();
  for (int f = 0; f < m.num_frames; ++f) {
    if (std::abs(side[0].fore[f] - side[1].fore[f]) > 0.1) continue;
    g.min_passing_gap_m = std::min(g.min_passing_gap_m, side[0].lateral[f] - side[1].lateral[f]);
  }
}

}  // namespace

GaitFigures measure_gait(const Motion& m, const TakeAnalysis& a) {
  GaitFigures g;
  const JointRoles& r = a.roles;
  if (!r.has_feet() || a.contacts.empty() || m.num_frames < 3) return g;
  Side side[2];
  const int feet[2] = {r.left_foot, r.right_foot}, toes[2] = {r.left_toe, r.right_toe};
  const int arms[2] = {r.left_arm_top, r.right_arm_top};
  for (int k = 0; k < 2; ++k) {
    side[k].foot = feet[k];
    side[k].knee = m.skeleton.parents[feet[k]];
    side[k].hip = side[k].knee >= 0 ? m.skeleton.parents[side[k].knee] : -1;
    side[k].toe = toes[k];
    side[k].hand = arms[k] >= 0 ? hand_of(m.skeleton, arms[k]) : -1;
    if (side[k].hip < 0) return g;
  }
  fill_tracks(m, a, side);
  g.knee_deg[0] = side[0].knee_deg;
  g.knee_deg[1] = side[1].knee_deg;
  stance_figures(a, side, g);
  speed_figures(m, a, side, g);
  if (!side[0].hand_fore.empty() && side[0].hand >= 0 && side[1].hand >= 0) {
    g.arm_leg_correlation = 0.5 * (correlation(side[0].hand_fore, side[0].fore) +
                                   correlation(side[1].hand_fore, side[1].fore));
  }
  // Standing height: the legs' tops with the legs straight over a planted ankle.
  const Skeleton& sk = m.skeleton;
  const double leg = 0.5 * (sk.offsets[side[0].knee].norm() + sk.offsets[side[0].foot].norm() +
                            sk.offsets[side[1].knee].norm() + sk.offsets[side[1].foot].norm());
  g.standing_height_m = leg + (std::isfinite(g.planted_ankle_m) ? g.planted_ankle_m : 0);
  double mean = 0;
  for (const double h : a.pelvis_height) mean += h;
  mean /= static_cast<double>(a.pelvis_height.size());
  g.pelvis_drop_m = g.standing_height_m - mean;
  return g;
}

}  // namespace styleirl
