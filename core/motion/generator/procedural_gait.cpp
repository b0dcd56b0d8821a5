#include "core/motion/generator/procedural_gait.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/motion/base/motion_math.h"
#include "core/motion/base/two_bone_ik.h"

namespace styleirl {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kStandHeight = 0.97;   // hips above the floor when standing
constexpr double kAnkleHeight = 0.065;  // a planted ankle above the floor
constexpr double kStandElbow = 0.2;
constexpr double kStandLean = 0.04;

double lerp(double a, double b, double s) { return a + (b - a) * s; }

Eigen::Quaterniond pitch(double a) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()));
}
Eigen::Quaterniond axis_y(double a) { return yaw_rotation(a); }
Eigen::Quaterniond axis_z(double a) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()));
}

// Facing and left directions on the ground for heading theta (root_motion.h's convention).
Eigen::Vector3d facing(double theta) { return {std::sin(theta), 0, std::cos(theta)}; }
Eigen::Vector3d left_of(double theta) { return {std::cos(theta), 0, -std::sin(theta)}; }

// Joint indices of the starter skeleton; side 0 is left, 1 right.
struct Rig {
  int hips, spine, chest, neck, head;
  int up_leg[2], leg[2], foot[2], toe[2], collar[2], arm[2], forearm[2], hand[2];
  double thigh, shin;      // bone lengths
  Eigen::Vector3d hip[2];  // UpLeg offsets from the hips
};

Rig make_rig(const Skeleton& s) {
  Rig r{};
  r.hips = s.find("Hips");
  r.spine = s.find("Spine");
  r.chest = s.find("Chest");
  r.neck = s.find("Neck");
  r.head = s.find("Head");
  const char* sides[2] = {"Left", "Right"};
  for (int k = 0; k < 2; ++k) {
    const std::string p = sides[k];
    r.up_leg[k] = s.find(p + "UpLeg");
    r.leg[k] = s.find(p + "Leg");
    r.foot[k] = s.find(p + "Foot");
    r.toe[k] = s.find(p + "ToeBase");
    r.collar[k] = s.find(p + "Shoulder");
    r.arm[k] = s.find(p + "Arm");
    r.forearm[k] = s.find(p + "ForeArm");
    r.hand[k] = s.find(p + "Hand");
    r.hip[k] = s.offsets[r.up_leg[k]];
  }
  r.thigh = s.offsets[r.leg[0]].norm();
  r.shin = s.offsets[r.foot[0]].norm();
  return r;
}

// World rotation of a leg bone whose rest direction is -Y: +Y along the bone toward its
// parent, +X the knee's hinge axis.
Eigen::Quaterniond bone_frame(const Eigen::Vector3d& bone_dir, const Eigen::Vector3d& hinge) {
  const Eigen::Vector3d y = -bone_dir.normalized();
  const Eigen::Vector3d x = (hinge - hinge.dot(y) * y).normalized();
  Eigen::Matrix3d m;
  m.col(0) = x;
  m.col(1) = y;
  m.col(2) = x.cross(y);
  return Eigen::Quaterniond(m).normalized();
}

// Two-bone IK (two_bone_ik.h): world rotations of thigh and shin that put the ankle at
// `ankle` from the hip joint at `hip`, the knee toward `forward`.
void leg_ik(const Rig& rig, const Eigen::Vector3d& hip, const Eigen::Vector3d& ankle,
            const Eigen::Vector3d& forward, Eigen::Quaterniond& thigh, Eigen::Quaterniond& shin) {
  const TwoBoneSolution s = solve_two_bone(hip, ankle, rig.thigh, rig.shin, forward);
  const Eigen::Vector3d hinge = s.pole.cross(s.axis);
  thigh = bone_frame(s.upper_dir, hinge);
  shin = bone_frame((s.end - s.knee).normalized(), hinge);
}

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

// How far the pelvis must drop below its standing height so a steady gait's legs reach their
// plants at touch-down and lift-off (where the foot is furthest from the hip).
double reach_drop(const GaitSpec& spec, const Rig& rig) {
  if (spec.kind != GaitKind::kCycle) return 0;
  const double speed = std::max(std::hypot(spec.forward_start, spec.lateral_start),
                                std::hypot(spec.forward_end, spec.lateral_end));
  const double half = speed * spec.duty * spec.cycle_s / 2;
  const double reach = 0.97 * (rig.thigh + rig.shin);
  const double bob_at_touch_down = (spec.run ? -1 : 1) * spec.bob * std::cos(2 * kPi * spec.duty);
  const double highest = kAnkleHeight - rig.hip[0].y() +
                         std::sqrt(std::max(0.0, reach * reach - half * half)) - bob_at_touch_down;
  return std::max(0.0, kStandHeight - spec.crouch - highest);
}

// Everything a frame's pose is made from.
struct FrameState {
  Eigen::Vector3d hips = Eigen::Vector3d::Zero();
  double heading = 0;
  double pelvis_yaw = 0, lean = kStandLean, chest_yaw = 0;
  Eigen::Vector3d ankle[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  double foot_heading[2] = {0, 0};
  double toe_lift[2] = {0, 0};  // foot pitch, radians (toe up)
  double arm_swing[2] = {0, 0};
  double elbow = kStandElbow;
  double head_yaw = 0, head_pitch = 0;
};

// Local rotations of all joints for a frame state.
void pose_frame(const Rig& rig, const Skeleton& s, const FrameState& st,
                std::span<Eigen::Quaterniond> q) {
  for (Eigen::Quaterniond& r : q) r.setIdentity();
  const Eigen::Quaterniond hips = yaw_rotation(st.heading + st.pelvis_yaw);
  q[rig.hips] = hips;
  q[rig.spine] = pitch(st.lean / 2);
  q[rig.chest] = yaw_rotation(st.chest_yaw) * pitch(st.lean / 2);
  // The neck undoes the trunk's turn and lean so the head looks along heading + head_yaw.
  q[rig.neck] = yaw_rotation(-st.pelvis_yaw - st.chest_yaw) * pitch(-st.lean / 2);
  q[rig.head] = yaw_rotation(st.head_yaw) * pitch(st.head_pitch - st.lean / 2);
  for (int k = 0; k < 2; ++k) {
    const double side = k == 0 ? 1 : -1;
    const Eigen::Vector3d hip_joint = st.hips + hips * s.offsets[rig.up_leg[k]];
    Eigen::Quaterniond thigh, shin;
    leg_ik(rig, hip_joint, st.ankle[k], facing(st.heading), thigh, shin);
    const Eigen::Quaterniond foot = yaw_rotation(st.foot_heading[k]) * pitch(-st.toe_lift[k]);
    q[rig.up_leg[k]] = (hips.conjugate() * thigh).normalized();
    q[rig.leg[k]] = (thigh.conjugate() * shin).normalized();
    q[rig.foot[k]] = (shin.conjugate() * foot).normalized();
    q[rig.toe[k]] = pitch(0.6 * st.toe_lift[k]);
    q[rig.arm[k]] = pitch(-st.arm_swing[k]) * axis_z(-side * (kPi / 2 - 0.12));
    q[rig.forearm[k]] = axis_y(-side * (st.elbow + 0.3 * std::max(0.0, st.arm_swing[k])));
  }
}

// The stand pose's state at ground position g facing theta, with the pelvis lowered by drop.
FrameState stand_state(const Rig& rig, const Eigen::Vector2d& g, double theta, double drop) {
  FrameState st;
  st.heading = theta;
  st.hips = Eigen::Vector3d(g.x(), kStandHeight - drop, g.y());
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector3d side = rig.hip[k].x() * left_of(theta);
    st.ankle[k] = Eigen::Vector3d(g.x(), kAnkleHeight, g.y()) + side;
    st.foot_heading[k] = theta;
  }
  return st;
}

FrameState locomotion_state(const GaitSpec& spec, const Rig& rig, const Path& path, double t,
                            double drop) {
  const double c = spec.cycle_s;
  const double b = path.intensity(t);
  const double theta = path.heading(t);
  const Eigen::Vector2d g = path.ground(t);
  FrameState st = stand_state(rig, g, theta, 0);
  const double phase = t / c - std::floor(t / c);
  const double sway_dir = std::cos(2 * kPi * (phase - spec.duty / 2));  // + toward the left foot
  const double bob = (spec.run ? -1 : 1) * spec.bob * std::cos(4 * kPi * (phase - spec.duty / 2));
  const double crouch = b * spec.crouch + b * drop;
  st.hips = Eigen::Vector3d(g.x(), kStandHeight - crouch + b * bob, g.y()) +
            b * 0.02 * sway_dir * left_of(theta);
  st.pelvis_yaw = -b * 0.07 * std::cos(2 * kPi * phase);
  st.chest_yaw = 1.5 * b * 0.07 * std::cos(2 * kPi * phase);
  st.lean = lerp(kStandLean, spec.lean, b);
  st.elbow = lerp(kStandElbow, spec.elbow, b);
  st.head_yaw = b * spec.head_yaw + spec.head_sweep * std::sin(2 * kPi * path.progress(t));
  st.arm_swing[0] = -b * spec.arm_swing * std::cos(2 * kPi * phase);
  st.arm_swing[1] = -st.arm_swing[0];
  for (int k = 0; k < 2; ++k) {
    const double offset = k == 0 ? 0.0 : 0.5;
    const double lateral = rig.hip[k].x();
    const double cycle = std::floor(t / c - offset);
    const double touch_down = (cycle + offset) * c;
    auto plant = [&](double td, double& heading_out) -> Eigen::Vector3d {
      const double mid = td + spec.duty * c / 2;
      heading_out = path.heading(mid);
      const Eigen::Vector2d at = path.ground(mid);
      return Eigen::Vector3d(at.x(), kAnkleHeight, at.y()) + lateral * left_of(heading_out);
    };
    double h0 = 0, h1 = 0;
    const Eigen::Vector3d from = plant(touch_down, h0);
    if (t - touch_down < spec.duty * c) {
      st.ankle[k] = from;
      st.foot_heading[k] = h0;
      continue;
    }
    const Eigen::Vector3d to = plant(touch_down + c, h1);
    const double lift_off = touch_down + spec.duty * c;
    const double s = (t - lift_off) / (touch_down + c - lift_off);
    const double distance = (to - from).norm();
    const double height = spec.step_height * std::clamp(0.25 + 1.5 * distance, 0.0, 1.0);
    const double arc = std::sin(kPi * s);
    st.ankle[k] = from + smoothstep(s) * (to - from) + Eigen::Vector3d(0, height * arc, 0);
    st.foot_heading[k] = lerp(h0, h1, smoothstep(s));
    st.toe_lift[k] = 0.35 * arc * std::clamp(height / 0.08, 0.0, 1.0);
  }
  return st;
}

FrameState standing_state(const GaitSpec& spec, const Rig& rig, double t) {
  const double u = t / spec.seconds;
  FrameState st = stand_state(rig, Eigen::Vector2d::Zero(), 0, 0);
  const double breath = std::sin(2 * kPi * 2 * u);  // two breaths, back to rest at the end
  st.hips += 0.015 * std::sin(2 * kPi * u) * left_of(0) + Eigen::Vector3d(0, 0.004 * breath, 0);
  st.lean = kStandLean + 0.02 * breath;
  st.head_yaw = spec.head_sweep * std::sin(2 * kPi * u);
  st.head_pitch = 0.05 * std::sin(2 * kPi * u) * (spec.head_sweep > 0 ? 1 : 0);
  return st;
}

FrameState jumping_state(const GaitSpec& spec, const Rig& rig, double t) {
  // Phases (seconds): crouch to 0.35, push off to `take_off`, flight, absorb, stand up.
  const double take_off = 0.55, flight = spec.jump_flight_s, land = take_off + flight;
  const double absorb = land + 0.2, end = spec.seconds;
  const double g = 9.81;
  const double low = 0.22, lift = 0.03;
  const double distance = spec.jump_distance;
  FrameState st = stand_state(rig, Eigen::Vector2d::Zero(), 0, 0);
  double y = kStandHeight, z = 0, arms = 0;
  if (t < 0.35) {
    const double s = smoothstep(t / 0.35);
    y -= low * s;
    z = 0.05 * s;
    arms = -0.8 * s;
  } else if (t < take_off) {
    const double s = smoothstep((t - 0.35) / (take_off - 0.35));
    y = kStandHeight - low + (low + lift) * s;
    z = 0.05 + 0.1 * s;
    arms = lerp(-0.8, 1.4, s);
  } else if (t < land) {
    const double tf = t - take_off;
    const double vy = g * flight / 2;
    y = kStandHeight + lift + vy * tf - g * tf * tf / 2;
    z = 0.15 + (distance - 0.3) * tf / flight;
    arms = 1.4 - 0.4 * tf / flight;
  } else if (t < absorb) {
    const double s = smoothstep((t - land) / (absorb - land));
    y = kStandHeight + lift - (lift + low * 0.8) * s;
    z = distance - 0.15 + 0.1 * s;
    arms = lerp(1.0, 0.3, s);
  } else {
    const double s = smoothstep((t - absorb) / (end - absorb));
    y = kStandHeight - low * 0.8 * (1 - s);
    z = distance - 0.05 + 0.05 * s;
    arms = 0.3 * (1 - s);
  }
  st.hips = Eigen::Vector3d(0, y, z);
  st.lean = kStandLean + 0.35 * (kStandHeight - std::min(y, kStandHeight)) / low;
  st.arm_swing[0] = st.arm_swing[1] = arms;
  st.elbow = kStandElbow + 0.3 * std::abs(arms) / 1.4;
  // Feet: planted at the start until take-off, then carried under the body and tucked, then
  // planted at the landing spot; blended over 0.1 s at each end of the flight.
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector3d side(rig.hip[k].x(), 0, 0);
    const Eigen::Vector3d start = Eigen::Vector3d(0, kAnkleHeight, 0) + side;
    const Eigen::Vector3d landing = Eigen::Vector3d(0, kAnkleHeight, distance) + side;
    const double leg = rig.thigh + rig.shin;
    const Eigen::Vector3d carried =
        st.hips + side + Eigen::Vector3d(0, rig.hip[k].y() - leg * (0.93 - spec.tuck), 0.05);
    if (t <= take_off) {
      st.ankle[k] = start;
    } else if (t >= land) {
      st.ankle[k] = landing;
    } else {
      const double out = smoothstep((t - take_off) / 0.1), in = smoothstep((land - t) / 0.1);
      const Eigen::Vector3d from = start + out * (carried - start);
      st.ankle[k] = landing + in * (from - landing);
      st.toe_lift[k] = -0.4 * std::min(out, in);  // toes point down in the air
    }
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

Motion make_gait_clip(const GaitSpec& spec, double fps) {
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
  const double drop = reach_drop(timed, rig);
  for (int f = 0; f < m.num_frames; ++f) {
    const double t = f / fps;
    const FrameState st = spec.kind == GaitKind::kCycle
                              ? locomotion_state(timed, rig, path, t, drop)
                          : spec.kind == GaitKind::kStand ? standing_state(timed, rig, t)
                                                          : jumping_state(timed, rig, t);
    m.root_translations[f] = st.hips;
    pose_frame(rig, m.skeleton, st, m.frame_rotations(f));
  }
  return m;
}

}  // namespace styleirl
