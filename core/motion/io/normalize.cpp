#include "core/motion/io/normalize.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/motion/base/forward_kinematics.h"
#include "core/motion/base/joint_roles.h"
#include "core/motion/base/root_motion.h"

namespace styleirl {

namespace {

constexpr double kTypicalSizeM = 1.45;

// Frames to look at for statistics: all of them up to a few hundred, evenly spread beyond.
std::vector<int> sample_frames(int num_frames, int most = 400) {
  std::vector<int> frames;
  const int step = std::max(1, num_frames / most);
  for (int f = 0; f < num_frames; f += step) frames.push_back(f);
  return frames;
}

// Positions of all joints for the sampled frames, with the root at root_translations.
std::vector<Eigen::Vector3d> sampled_positions(const Motion& m, const std::vector<int>& frames) {
  const size_t J = static_cast<size_t>(m.num_joints());
  std::vector<Eigen::Vector3d> out(J * frames.size());
  std::vector<Eigen::Quaterniond> rot(J);
  for (size_t k = 0; k < frames.size(); ++k) {
    frame_pose(m, frames[k], std::span<Eigen::Vector3d>(out.data() + k * J, J), rot);
  }
  return out;
}

struct UpAxis {
  int axis = 1;
  bool negative = false;
  bool detected = false;
};

UpAxis detect_up(const Motion& m, const JointRoles& roles, const std::vector<Eigen::Vector3d>& pos,
                 size_t num_samples) {
  const size_t J = static_cast<size_t>(m.num_joints());
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  if (!roles.has_feet()) return {};
  for (size_t k = 0; k < num_samples; ++k) {
    const Eigen::Vector3d* p = pos.data() + k * J;
    const Eigen::Vector3d top = roles.has_legs()
                                    ? 0.5 * (p[roles.left_leg_top] + p[roles.right_leg_top])
                                    : p[roles.head >= 0 ? roles.head : 0];
    sum += top - 0.5 * (p[roles.left_foot] + p[roles.right_foot]);
  }
  UpAxis up;
  sum.cwiseAbs().maxCoeff(&up.axis);
  up.negative = sum[up.axis] < 0;
  up.detected = sum.norm() > 0;
  return up;
}

// Size of the skeleton in file units (step 3 of the header).
double skeleton_size(const Skeleton& s, const JointRoles& roles) {
  auto common = [&](int a, int b) {
    while (a != b) {
      if (a > b) {
        a = s.parents[a];
      } else {
        b = s.parents[b];
      }
    }
    return a;
  };
  if (roles.has_feet()) {
    const double leg = 0.5 * (s.chain_length(roles.left_foot) + s.chain_length(roles.right_foot)) -
                       s.chain_length(common(roles.left_foot, roles.right_foot));
    if (roles.head >= 0) {
      const int hub = common(roles.head, roles.left_foot);
      const double torso = s.chain_length(roles.head) - s.chain_length(hub);
      const double legs =
          0.5 * (s.chain_length(roles.left_foot) + s.chain_length(roles.right_foot)) -
          s.chain_length(hub);
      if (torso > 0 && legs > 0) return torso + legs;
    }
    if (leg > 0) return 2 * leg;
  }
  const std::vector<Eigen::Vector3d> rest = rest_positions(s);
  Eigen::Vector3d lo = rest[0], hi = rest[0];
  for (const Eigen::Vector3d& p : rest) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).maxCoeff();
}

// Root-relative RMS distance between the poses of two frames (positions p, q of J joints).
double pose_gap(const Eigen::Vector3d* p, const Eigen::Vector3d* q, size_t J) {
  double sum = 0;
  for (size_t j = 0; j < J; ++j) sum += ((p[j] - p[0]) - (q[j] - q[0])).squaredNorm();
  return std::sqrt(sum / static_cast<double>(J));
}

// Number of leading frames to drop (step 4): a first frame that jumps to the next (a T-pose
// or a stray reference pose), and the frames after it whose steps stay far above the take's
// typical frame-to-frame change (the cgspeed DAZ files blend out of the T-pose over 8 frames).
int leading_frames_to_drop(const Motion& m) {
  const int n = m.num_frames;
  if (n < 8) return 0;
  const int limit = std::min(n / 4, std::max(2, static_cast<int>(0.25 * m.fps)));
  const int last = std::min(n - 1, limit + static_cast<int>(2 * m.fps));
  std::vector<int> frames;
  for (int f = 0; f <= last; ++f) frames.push_back(f);
  const std::vector<Eigen::Vector3d> pos = sampled_positions(m, frames);
  const size_t J = static_cast<size_t>(m.num_joints());
  std::vector<double> gaps;
  for (size_t k = 0; k + 1 < frames.size(); ++k) {
    gaps.push_back(pose_gap(pos.data() + k * J, pos.data() + (k + 1) * J, J));
  }
  std::vector<double> later(gaps.begin() + limit, gaps.end());
  if (later.empty()) return 0;
  std::nth_element(later.begin(), later.begin() + static_cast<long>(later.size() / 2), later.end());
  const double typical = later[later.size() / 2];
  if (!(gaps[0] > 8 * typical && gaps[0] * m.fps > 1.0)) return 0;
  // Through the last large step that is reached without the take settling to its typical
  // change first.
  int drop = 1;
  for (int k = 1; k < limit && gaps[k] > typical; ++k) {
    if (gaps[k] > 3 * typical) drop = k + 1;
  }
  return drop;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(p * static_cast<double>(v.size())));
  std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
  return v[k];
}

}  // namespace

const char* unit_name(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::kMetres:
      return "m";
    case LengthUnit::kCentimetres:
      return "cm";
    case LengthUnit::kMillimetres:
      return "mm";
    case LengthUnit::kCmu:
      return "cmu";
    case LengthUnit::kInches:
      return "in";
  }
  return "m";
}

double metres_per(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::kMetres:
      return 1.0;
    case LengthUnit::kCentimetres:
      return 0.01;
    case LengthUnit::kMillimetres:
      return 0.001;
    case LengthUnit::kCmu:
      return 0.0254 / 0.45;
    case LengthUnit::kInches:
      return 0.0254;
  }
  return 1.0;
}

std::optional<LengthUnit> parse_unit(const std::string& name) {
  for (LengthUnit u : {LengthUnit::kMetres, LengthUnit::kCentimetres, LengthUnit::kMillimetres,
                       LengthUnit::kCmu, LengthUnit::kInches}) {
    if (name == unit_name(u)) return u;
  }
  return std::nullopt;
}

Result<NormalizeReport> normalize_motion(Motion& m, const NormalizeOptions& options) {
  NormalizeReport report;
  const JointRoles roles = find_joint_roles(m.skeleton);
  if (!roles.has_feet()) {
    m.warnings.push_back(m.source +
                         ": no left and right feet recognized by joint name; the up "
                         "axis is assumed to be +Y and foot contacts are not found");
  }
  const std::vector<int> frames = sample_frames(m.num_frames);
  std::vector<Eigen::Vector3d> pos = sampled_positions(m, frames);
  const size_t J = static_cast<size_t>(m.num_joints());

  // 1. Up axis.
  UpAxis up;
  if (options.up_axis) {
    up.axis = *options.up_axis;
    up.negative = options.up_negative;
  } else {
    up = detect_up(m, roles, pos, frames.size());
  }
  report.up = std::string(up.negative ? "-" : "+") + "xyz"[up.axis];
  Eigen::Vector3d up_dir = Eigen::Vector3d::Zero();
  up_dir[up.axis] = up.negative ? -1 : 1;

  // 2. Root offset.
  const Eigen::Vector3d root_offset = m.skeleton.offsets[0];
  bool add_offset = false;
  if (options.root_offset == RootOffsetRule::kAdd) {
    add_offset = true;
  } else if (options.root_offset == RootOffsetRule::kDetect && m.root_offset_ambiguous) {
    double lowest = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& p : pos) lowest = std::min(lowest, p.dot(up_dir));
    const double with = lowest + root_offset.dot(up_dir);
    add_offset = std::abs(with) < std::abs(lowest);
  }
  if (add_offset) {
    for (Eigen::Vector3d& t : m.root_translations) t += root_offset;
    for (Eigen::Vector3d& p : pos) p += root_offset;
    report.root_offset_added = true;
    m.warnings.push_back(m.source +
                         ": the root's OFFSET is added to its position channels "
                         "(the channels hold values relative to it)");
  }
  m.skeleton.offsets[0].setZero();
  m.root_offset_ambiguous = false;

  // 3. Units.
  const double size = skeleton_size(m.skeleton, roles);
  if (options.units) {
    report.units = *options.units;
    report.units_detected = false;
  } else {
    double best = std::numeric_limits<double>::infinity();
    for (LengthUnit u : {LengthUnit::kMetres, LengthUnit::kCentimetres, LengthUnit::kMillimetres,
                         LengthUnit::kCmu}) {
      const double miss = std::abs(std::log(size * metres_per(u) / kTypicalSizeM));
      if (miss < best) {
        best = miss;
        report.units = u;
      }
    }
  }
  const double s = metres_per(report.units) * m.metres_per_unit;
  report.metres_per_unit = s;
  report.size_m = size * s;
  if (report.units_detected && !(report.size_m > 0.4 && report.size_m < 5)) {
    m.warnings.push_back(m.source + ": cannot tell the units (the skeleton measures " +
                         std::to_string(size) + " file units); taking them as " +
                         unit_name(report.units) + ", state them if that is wrong");
  }
  for (Eigen::Vector3d& o : m.skeleton.offsets) o *= s;
  for (Eigen::Vector3d& t : m.root_translations) t *= s;
  m.metres_per_unit = 1;

  // Up to +Y.
  const Eigen::Quaterniond to_y =
      Eigen::Quaterniond::FromTwoVectors(up_dir, Eigen::Vector3d::UnitY()).normalized();
  for (int f = 0; f < m.num_frames; ++f) {
    m.root_translations[f] = to_y * m.root_translations[f];
    m.frame_rotations(f)[0] = (to_y * m.frame_rotations(f)[0]).normalized();
  }
  m.skeleton.rest_rotations[0] = (to_y * m.skeleton.rest_rotations[0]).normalized();

  // 4. Leading T-pose.
  if (options.drop_leading_tpose) {
    const int drop = leading_frames_to_drop(m);
    if (drop > 0) {
      m.keep_frames(drop, m.num_frames - 1);
      report.dropped_leading_frames = drop;
    }
  }
  if (m.num_frames < 2) return Error{m.source + ": fewer than 2 frames are left after normalizing"};

  // 5. Facing, origin, floor.
  std::vector<Eigen::Vector3d> first(J);
  std::vector<Eigen::Quaterniond> rot(J);
  frame_pose(m, 0, first, rot);
  if (options.align_start) {
    double yaw = 0;
    const Eigen::Vector3d forward = body_forward(m, roles, first, rot);
    if (std::hypot(forward.x(), forward.z()) > 1e-9) yaw = std::atan2(forward.x(), forward.z());
    if (!roles.has_legs()) {
      m.warnings.push_back(m.source +
                           ": no left and right legs recognized; the facing is taken from the "
                           "root's rotation");
    }
    const Eigen::Quaterniond turn(Eigen::AngleAxisd(-yaw, Eigen::Vector3d::UnitY()));
    const Eigen::Vector3d origin(first[0].x(), 0, first[0].z());
    for (int f = 0; f < m.num_frames; ++f) {
      m.root_translations[f] = turn * (m.root_translations[f] - origin);
      m.frame_rotations(f)[0] = (turn * m.frame_rotations(f)[0]).normalized();
    }
    m.skeleton.rest_rotations[0] = (turn * m.skeleton.rest_rotations[0]).normalized();
    report.facing_turn_rad = -yaw;
  }
  if (options.floor_at_zero) {
    const std::vector<int> after = sample_frames(m.num_frames);
    const std::vector<Eigen::Vector3d> p = sampled_positions(m, after);
    std::vector<double> lows;
    for (size_t k = 0; k < after.size(); ++k) {
      const Eigen::Vector3d* q = p.data() + k * J;
      double low = std::numeric_limits<double>::infinity();
      if (roles.has_feet()) {
        for (int j : {roles.left_foot, roles.right_foot, roles.left_toe, roles.right_toe}) {
          if (j >= 0) low = std::min(low, q[j].y());
        }
      } else {
        for (size_t j = 0; j < J; ++j) low = std::min(low, q[j].y());
      }
      lows.push_back(low);
    }
    const double floor = percentile(lows, 0.05);
    for (Eigen::Vector3d& t : m.root_translations) t.y() -= floor;
    report.floor_shift_m = -floor;
  }
  return report;
}

}  // namespace styleirl
