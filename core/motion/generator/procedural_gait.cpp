#include "core/motion/generator/procedural_gait.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <functional>
#include <numbers>
#include <span>

#include "core/motion/base/mirror.h"
#include "core/motion/base/motion_math.h"
#include "core/motion/base/root_motion.h"
#include "core/motion/generator/gait_pose.h"

namespace styleirl {

namespace {

using namespace gait;  // the generator's private rig and pose state

// The root's ground path and heading for a locomotion spec, integrated on a fine grid that
// reaches two cycles beyond both ends of the clip.
class Path {
 public:
  Path(const GaitSpec& spec, double duration) : spec_(spec), duration_(duration) {
    const double margin = 2 * spec.cycle_s;
    t0_ = -margin;
    const int n = static_cast<int>(std::ceil((duration + 2 * margin) / kStep)) + 1;
    ground_.resize(n);
    ground_[0] = Eigen::Vector2d::Zero();
    for (int i = 1; i < n; ++i) {
      const double t = t0_ + (i - 0.5) * kStep;  // midpoint rule
      const double theta = heading(t);
      const Eigen::Vector3d v =
          forward_speed(t) * facing(theta) + lateral_speed(t) * left_of(theta);
      ground_[i] = ground_[i - 1] + kStep * Eigen::Vector2d(v.x(), v.z());
    }
    // Start the clip at the origin.
    const Eigen::Vector2d origin = ground(0);
    for (Eigen::Vector2d& g : ground_) g -= origin;
  }

  // Clip progress in [0, 1] (clamped outside the clip).
  double progress(double t) const { return std::clamp(t / duration_, 0.0, 1.0); }
  // How much of the spec's gait is on: 1 at full speed, 0 at rest.
  double intensity(double t) const {
    const double peak = std::max({std::abs(spec_.forward_start), std::abs(spec_.forward_end),
                                  std::abs(spec_.lateral_start), std::abs(spec_.lateral_end)});
    if (peak <= 0) return spec_.bell ? 0.0 : 1.0;
    const double speed = std::hypot(forward_speed(t), lateral_speed(t));
    return std::clamp(speed / peak, 0.0, 1.0);
  }
  double forward_speed(double t) const {
    return profile(spec_.forward_start, spec_.forward_end, t);
  }
  double lateral_speed(double t) const {
    return profile(spec_.lateral_start, spec_.lateral_end, t);
  }
  // Heading: the turn spread with zero angular speed at both ends.
  double heading(double t) const {
    const double u = progress(t);
    return spec_.turn_rad * (u - std::sin(2 * kPi * u) / (2 * kPi));
  }
  Eigen::Vector2d ground(double t) const {
    const double x = std::clamp((t - t0_) / kStep, 0.0, static_cast<double>(ground_.size() - 1));
    const size_t i = std::min(static_cast<size_t>(x), ground_.size() - 2);
    const double a = x - static_cast<double>(i);
    return (1 - a) * ground_[i] + a * ground_[i + 1];
  }

 private:
  static constexpr double kStep = 1.0 / 600;

  double profile(double start, double end, double t) const {
    const double u = progress(t);
    if (spec_.bell) {
      const double s = std::sin(kPi * u);
      return start * s * s;  // the peak is `start`
    }
    return lerp(start, end, smoothstep(u));
  }

  const GaitSpec& spec_;
  double duration_;
  double t0_;
  std::vector<Eigen::Vector2d> ground_;
};

// The foot as a rigid body that rolls: in a stance it strikes with the heel (toe up by the
// heel-strike pitch), rolls flat about the heel, stays flat, then rises onto the ball of the
// foot (toe joint) until lift-off; the swing carries it on a Hermite arc from the lift-off
// pose (with its velocity) to the next heel strike.
struct FootPose {
  Eigen::Vector3d ankle = Eigen::Vector3d::Zero();
  double heading = 0, pitch = 0, toe_bend = 0;
};

// Offsets from the ankle in the foot's own (forward, up) plane, in the flat foot.
constexpr double kHeelBack = 0.05, kBallForward = 0.13, kBallDown = 0.055;

// The vector (forward a, up u) in a foot of heading h pitched toe-up by p.
Eigen::Vector3d foot_vector(double h, double p, double a, double u) {
  return (a * std::cos(p) - u * std::sin(p)) * facing(h) +
         Eigen::Vector3d(0, a * std::sin(p) + u * std::cos(p), 0);
}

struct FootStyle {
  double strike = 0, rise = 0;            // heel-strike pitch and lift-off heel rise, radians
  double flat_at = 0.15, heel_off = 0.5;  // stance fractions
};

FootStyle foot_style(const GaitSpec& spec, double intensity) {
  FootStyle f;
  f.strike = intensity * (spec.run ? 0.1 : 0.3);
  f.rise = intensity * (spec.run ? 0.65 : 0.6);
  f.heel_off = spec.run ? 0.3 : 0.45;
  f.flat_at = spec.run ? 0.1 : 0.15;
  return f;
}

// The stance pose at fraction s of the stance for a foot planted flat with its ankle at plant.
FootPose stance_pose(const Eigen::Vector3d& plant, double h, const FootStyle& style, double s) {
  FootPose p;
  p.heading = h;
  p.ankle = plant;
  if (s < style.flat_at) {
    p.pitch = style.strike * (1 - smoothstep(s / style.flat_at));
    const Eigen::Vector3d heel = plant + foot_vector(h, 0, -kHeelBack, -kAnkleHeight);
    p.ankle = heel - foot_vector(h, p.pitch, -kHeelBack, -kAnkleHeight);
  } else if (s > style.heel_off) {
    const double u = (s - style.heel_off) / (1 - style.heel_off);
    p.pitch = -style.rise * u * u;
    const Eigen::Vector3d ball = plant + foot_vector(h, 0, kBallForward, -kBallDown);
    p.ankle = ball - foot_vector(h, p.pitch, kBallForward, -kBallDown);
    p.toe_bend = p.pitch;  // the toes stay flat on the floor
  }
  return p;
}

// Knee flexion (radians) a stance aims for at fraction s: for a walk flexion after heel
// strike, extension through mid-stance, flexion again before lift-off (the real curve's
// shape, docs/motion.md); for a run flexion to mid-stance and extension to lift-off.
double stance_knee_target(bool run, double s) {
  struct Knot {
    double s, deg;
  };
  static constexpr Knot walk[] = {{0, 6}, {0.2, 16}, {0.5, 6}, {0.7, 14}, {1, 40}};
  static constexpr Knot runk[] = {{0, 14}, {0.45, 30}, {1, 14}};
  const std::span<const Knot> k = run ? std::span<const Knot>(runk) : std::span<const Knot>(walk);
  size_t i = 0;
  while (i + 2 < k.size() && s > k[i + 1].s) ++i;
  const double u = smoothstep((s - k[i].s) / (k[i + 1].s - k[i].s));
  return lerp(k[i].deg, k[i + 1].deg, u) * kPi / 180;
}

// Hip-to-ankle distance for a knee flexion.
double leg_span(const Rig& rig, double flex) {
  return std::sqrt(rig.thigh * rig.thigh + rig.shin * rig.shin +
                   2 * rig.thigh * rig.shin * std::cos(flex));
}

constexpr double kStandFlex = 5 * kPi / 180;

// One foot's timing and pose at time t in a locomotion clip, and the pose it aims to reach
// at its next heel strike (for the pelvis height: the leg must reach it).
struct FootPhase {
  bool stance = false;
  double s = 0;  // fraction of the stance or the swing
  FootPose pose, next_strike;
};

// The body's state at t apart from the pelvis height and the feet.
FrameState body_state(const GaitSpec& spec, const Rig& rig, const Path& path, double t) {
  const double c = spec.cycle_s;
  const double b = path.intensity(t);
  const double theta = path.heading(t);
  const Eigen::Vector2d g = path.ground(t);
  FrameState st = stand_state(rig, g, theta, 0);
  const double phase = t / c - std::floor(t / c);
  const double sway_dir = std::cos(2 * kPi * (phase - spec.duty / 2));  // + toward the left foot
  // Walking backward the legs reach the other way, so pelvis and arms turn the other way too.
  const double dir = spec.forward_start + spec.forward_end < 0 ? -1.0 : 1.0;
  st.hips += b * 0.02 * sway_dir * left_of(theta);
  st.pelvis_yaw = -dir * b * 0.07 * std::cos(2 * kPi * phase);
  st.chest_yaw = -1.5 * st.pelvis_yaw;
  st.lean = lerp(kStandLean, spec.lean, b);
  st.elbow = lerp(kStandElbow, spec.elbow, b);
  st.head_yaw = b * spec.head_yaw + spec.head_sweep * std::sin(2 * kPi * path.progress(t));
  st.arm_swing[0] = -dir * b * spec.arm_swing * std::cos(2 * kPi * phase);
  st.arm_swing[1] = -st.arm_swing[0];
  return st;
}

class Locomotion {
 public:
  Locomotion(const GaitSpec& spec, const Rig& rig, const Path& path)
      : spec_(spec), rig_(rig), path_(path) {}

  // Once the pelvis height is known, late stances rise onto the ball of the foot as far as
  // the leg needs to keep its knee at the stance target (never stretched straight).
  void set_pelvis(std::function<double(double)> height) { pelvis_ = std::move(height); }

  // The stance pose of foot k at fraction s of the stance that starts at touch_down.
  FootPose stance(int k, double touch_down, double s) const {
    double h = 0;
    const Eigen::Vector3d at = plant(k, touch_down, h);
    const FootStyle st = style(touch_down);
    FootPose p = stance_pose(at, h, st, s);
    if (!pelvis_ || s <= st.heel_off) return p;
    const double t = touch_down + s * spec_.duty * spec_.cycle_s;
    FrameState body = body_state(spec_, rig_, path_, t);
    body.hips.y() = pelvis_(t);
    const Eigen::Vector3d hip =
        body.hips + yaw_rotation(body.heading + body.pelvis_yaw) * rig_.hip[k];
    const double flex = lerp(kStandFlex, stance_knee_target(spec_.run, s), path_.intensity(t));
    const double span = leg_span(rig_, flex);
    if ((hip - p.ankle).norm() <= span) return p;
    FootStyle more = st;  // bisect for the heel rise that brings the ankle within reach
    double lo = st.rise, hi = 1.2;
    for (int i = 0; i < 30; ++i) {
      more.rise = 0.5 * (lo + hi);
      ((hip - stance_pose(at, h, more, s).ankle).norm() > span ? lo : hi) = more.rise;
    }
    more.rise = hi;
    return stance_pose(at, h, more, s);
  }

  FootPhase foot(int k, double t) const {
    const double c = spec_.cycle_s, offset = k == 0 ? 0.0 : 0.5;
    const double touch_down = (std::floor(t / c - offset) + offset) * c;
    const double stance_s = spec_.duty * c;
    FootPhase f;
    f.stance = t - touch_down < stance_s;
    double next_heading = 0;
    const Eigen::Vector3d next_plant = plant(k, touch_down + c, next_heading);
    f.next_strike = stance_pose(next_plant, next_heading, style(touch_down + c), 0);
    if (f.stance) {
      f.s = (t - touch_down) / stance_s;
      f.pose = stance(k, touch_down, f.s);
      return f;
    }
    const double swing = c - stance_s;
    f.s = (t - touch_down - stance_s) / swing;
    const FootPose off = stance(k, touch_down, 1);
    const FootPose before = stance(k, touch_down, 1 - 1e-3);
    const Eigen::Vector3d v0 = (off.ankle - before.ankle) / (1e-3 * stance_s);
    const FootPose& to = f.next_strike;
    const double s = f.s, s2 = s * s, s3 = s2 * s;
    f.pose.ankle = (2 * s3 - 3 * s2 + 1) * off.ankle + (s3 - 2 * s2 + s) * swing * v0 +
                   (3 * s2 - 2 * s3) * to.ankle;
    const double distance = (to.ankle - off.ankle).norm();
    const double height = spec_.step_height * std::clamp(0.25 + 1.5 * distance, 0.0, 1.0);
    f.pose.ankle.y() += height * std::sin(kPi * std::pow(s, 0.8));
    f.pose.heading = lerp(off.heading, to.heading, smoothstep(s));
    f.pose.pitch = lerp(off.pitch, to.pitch, smoothstep(s));
    f.pose.toe_bend = off.toe_bend * (1 - smoothstep(2 * s));
    return f;
  }

  FootStyle style(double touch_down) const {
    return foot_style(spec_, path_.intensity(touch_down + spec_.duty * spec_.cycle_s / 2));
  }

  // The flat ankle position of the stance that starts at touch_down: the root's ground
  // position where the hip passes over the foot, plus the hip's sideways offset.
  Eigen::Vector3d plant(int k, double touch_down, double& heading) const {
    // Stepping sideways the leading foot is planted late in its stance and the trailing one
    // early, so the trailing foot closes beside the leading one instead of crossing it.
    const double fwd = std::abs(spec_.forward_start) + std::abs(spec_.forward_end);
    const double lat = spec_.lateral_start + spec_.lateral_end;
    const double sideways = std::abs(lat) / std::max(1e-9, std::abs(lat) + fwd);
    const bool leading = (lat > 0) == (k == 0);
    const double frac = lerp(spec_.run ? 0.45 : 0.4, leading ? 0.9 : 0.1, sideways);
    const double over = touch_down + frac * spec_.duty * spec_.cycle_s;
    heading = path_.heading(over);
    const Eigen::Vector2d at = path_.ground(over);
    return Eigen::Vector3d(at.x(), kAnkleHeight, at.y()) + rig_.hip[k].x() * left_of(heading);
  }

 private:
  const GaitSpec& spec_;
  const Rig& rig_;
  const Path& path_;
  std::function<double(double)> pelvis_;
};

// Pelvis height for a locomotion clip: each leg that stands must reach its ankle with the
// knee flexed by the stance target (no leg is ever stretched straight); the pelvis is the soft
// minimum of these heights, bridged over flights, capped by the standing height less the
// crouch and smoothed over 0.1 s, on a grid with margins at both ends.
class PelvisTrack {
 public:
  PelvisTrack(const GaitSpec& spec, const Rig& rig, const Path& path, const Locomotion& loco,
              double duration)
      : t0_(-2 * spec.cycle_s) {
    const int n = static_cast<int>(std::ceil((duration - 2 * t0_) / kStep)) + 1;
    std::vector<double> raw(n);
    for (int i = 0; i < n; ++i) raw[i] = raw_height(spec, rig, path, loco, t0_ + i * kStep);
    bridge_flights(raw);
    for (int i = 0; i < n; ++i) {
      const double b = path.intensity(t0_ + i * kStep);
      raw[i] = std::min(raw[i], kStandHeight - b * spec.crouch);
    }
    const int w = static_cast<int>(std::lround(0.05 / kStep));
    height_.resize(n);
    for (int i = 0; i < n; ++i) {
      double sum = 0;
      int count = 0;
      for (int j = std::max(0, i - w); j <= std::min(n - 1, i + w); ++j, ++count) sum += raw[j];
      height_[i] = sum / count;
    }
  }

  double at(double t) const {
    const double x = std::clamp((t - t0_) / kStep, 0.0, static_cast<double>(height_.size() - 1));
    const size_t i = std::min(static_cast<size_t>(x), height_.size() - 2);
    const double a = x - static_cast<double>(i);
    return (1 - a) * height_[i] + a * height_[i + 1];
  }

 private:
  static constexpr double kStep = 1.0 / 300;

  // The lowest pelvis height the standing legs allow at t, NaN when no foot stands.
  static double raw_height(const GaitSpec& spec, const Rig& rig, const Path& path,
                           const Locomotion& loco, double t) {
    const FrameState st = body_state(spec, rig, path, t);
    const double b = path.intensity(t);
    const Eigen::Quaterniond yaw = yaw_rotation(st.heading + st.pelvis_yaw);
    constexpr double kSoft = 0.0015;
    const double shift = kStandHeight;  // keeps the exponentials in range
    double sum = 0;
    for (int k = 0; k < 2; ++k) {
      const FootPhase f = loco.foot(k, t);
      if (!f.stance || f.s > foot_style(spec, b).heel_off) continue;
      const double flex = lerp(kStandFlex, stance_knee_target(spec.run, f.s), b);
      const Eigen::Vector3d hip = st.hips + yaw * rig.hip[k];
      const double span = leg_span(rig, flex) - 0.0005;
      const double across = std::hypot(hip.x() - f.pose.ankle.x(), hip.z() - f.pose.ankle.z());
      const double reach = f.pose.ankle.y() +
                           std::sqrt(std::max(0.0, span * span - across * across)) - rig.hip[k].y();
      sum += std::exp(-(reach - shift) / kSoft);
    }
    return sum > 0 ? shift - kSoft * std::log(sum) : std::nan("");
  }

  // Flights (no foot standing) are bridged by a cubic between the heights and slopes at
  // their ends.
  static void bridge_flights(std::vector<double>& h) {
    const int n = static_cast<int>(h.size());
    for (int i = 0; i < n;) {
      if (!std::isnan(h[i])) {
        ++i;
        continue;
      }
      int e = i;
      while (e < n && std::isnan(h[e])) ++e;
      const int a = i - 1, z = e;
      if (a < 1 || z + 1 >= n) {
        const double v = a >= 0 ? h[a] : z < n ? h[z] : kStandHeight;
        for (int j = i; j < e; ++j) h[j] = v;
      } else {
        const double len = z - a, m0 = (h[a] - h[a - 1]) * len, m1 = (h[z + 1] - h[z]) * len;
        for (int j = i; j < e; ++j) {
          const double s = (j - a) / len, s2 = s * s, s3 = s2 * s;
          h[j] = (2 * s3 - 3 * s2 + 1) * h[a] + (s3 - 2 * s2 + s) * m0 + (3 * s2 - 2 * s3) * h[z] +
                 (s3 - s2) * m1;
        }
      }
      i = e;
    }
  }

  double t0_;
  std::vector<double> height_;
};

FrameState locomotion_state(const GaitSpec& spec, const Rig& rig, const Path& path,
                            const Locomotion& loco, const PelvisTrack& pelvis, double t) {
  FrameState st = body_state(spec, rig, path, t);
  const double c = spec.cycle_s, phase = t / c - std::floor(t / c);
  // An extra bounce for bouncy styles (spec.bob), lowest at each heel strike.
  st.hips.y() = pelvis.at(t) - path.intensity(t) * spec.bob * 0.5 * (1 + std::cos(4 * kPi * phase));
  for (int k = 0; k < 2; ++k) {
    const FootPhase f = loco.foot(k, t);
    st.ankle[k] = f.pose.ankle;
    st.foot_heading[k] = f.pose.heading;
    st.toe_lift[k] = f.pose.pitch;
    st.toe_bend[k] = f.pose.toe_bend;
  }
  return st;
}

}  // namespace

Skeleton starter_skeleton() {
  Skeleton s;
  const int hips = s.add_joint("Hips", -1, {0, 0, 0});
  for (const double side : {1.0, -1.0}) {
    const std::string p = side > 0 ? "Left" : "Right";
    const int up = s.add_joint(p + "UpLeg", hips, {0.09 * side, -0.06, 0});
    const int leg = s.add_joint(p + "Leg", up, {0, -0.44, 0});
    const int foot = s.add_joint(p + "Foot", leg, {0, -0.42, 0});
    const int toe = s.add_joint(p + "ToeBase", foot, {0, -0.055, 0.13});
    s.add_joint("EndSite_" + p + "ToeBase", toe, {0, 0, 0.06}, Eigen::Quaterniond::Identity(),
                true);
  }
  const int spine = s.add_joint("Spine", hips, {0, 0.10, 0});
  const int chest = s.add_joint("Chest", spine, {0, 0.18, 0});
  const int neck = s.add_joint("Neck", chest, {0, 0.22, 0});
  const int head = s.add_joint("Head", neck, {0, 0.10, 0});
  s.add_joint("EndSite_Head", head, {0, 0.18, 0.02}, Eigen::Quaterniond::Identity(), true);
  for (const double side : {1.0, -1.0}) {
    const std::string p = side > 0 ? "Left" : "Right";
    const int collar = s.add_joint(p + "Shoulder", chest, {0.03 * side, 0.17, -0.01});
    const int arm = s.add_joint(p + "Arm", collar, {0.14 * side, 0, 0});
    const int fore = s.add_joint(p + "ForeArm", arm, {0.27 * side, 0, 0});
    const int hand = s.add_joint(p + "Hand", fore, {0.25 * side, 0, 0});
    s.add_joint("EndSite_" + p + "Hand", hand, {0.08 * side, 0, 0}, Eigen::Quaterniond::Identity(),
                true);
  }
  return s;
}

namespace {

Motion make_unmirrored(const GaitSpec& spec, double fps) {
  using namespace gait;
  Motion m;
  m.source = spec.name;
  m.skeleton = starter_skeleton();
  m.fps = fps;
  const Rig rig = make_rig(m.skeleton);
  double duration = spec.seconds;
  if (spec.kind == GaitKind::kCycle) {
    const int cycle_frames = std::max(2, static_cast<int>(std::lround(spec.cycle_s * fps)));
    duration = spec.cycles * cycle_frames / fps;
  }
  GaitSpec timed = spec;
  if (spec.kind == GaitKind::kCycle) timed.cycle_s = duration / spec.cycles;
  m.num_frames = static_cast<int>(std::lround(duration * fps)) + 1;
  const int J = m.num_joints();
  m.rotations.resize(static_cast<size_t>(m.num_frames) * J);
  m.root_translations.resize(m.num_frames);
  const Path path(timed, duration);
  if (spec.kind == GaitKind::kCycle) {
    Locomotion loco(timed, rig, path);
    const PelvisTrack pelvis(timed, rig, path, loco, duration);
    loco.set_pelvis([&pelvis](double t) { return pelvis.at(t); });
    for (int f = 0; f < m.num_frames; ++f) {
      const FrameState st = locomotion_state(timed, rig, path, loco, pelvis, f / fps);
      m.root_translations[f] = st.hips;
      pose_frame(rig, m.skeleton, st, m.frame_rotations(f));
    }
    return m;
  }
  for (int f = 0; f < m.num_frames; ++f) {
    const double t = f / fps;
    const FrameState st = spec.kind == GaitKind::kStand ? standing_state(timed, rig, t)
                                                        : jumping_state(timed, rig, t);
    m.root_translations[f] = st.hips;
    pose_frame(rig, m.skeleton, st, m.frame_rotations(f));
  }
  return m;
}

}  // namespace

Motion make_gait_clip(const GaitSpec& spec, double fps) {
  Motion m = make_unmirrored(spec, fps);
  if (!spec.mirrored) return m;
  Result<Motion> mirrored = mirror_motion(m);
  assert(mirrored.ok());  // the starter skeleton is symmetric by construction
  mirrored->source = spec.name;
  return std::move(mirrored).value();
}

}  // namespace styleirl
