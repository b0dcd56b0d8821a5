#include "core/motion/generator/gait_pose.h"

#include <algorithm>
#include <cmath>

#include "core/motion/base/root_motion.h"
#include "core/motion/base/two_bone_ik.h"

namespace styleirl::gait {

namespace {

Eigen::Quaterniond axis_y(double a) { return yaw_rotation(a); }
Eigen::Quaterniond axis_z(double a) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()));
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

}  // namespace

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
    // The knee points between the body's facing and the foot's.
    const double knee_heading = st.heading + 0.5 * wrap_angle(st.foot_heading[k] - st.heading);
    leg_ik(rig, hip_joint, st.ankle[k], facing(knee_heading), thigh, shin);
    const Eigen::Quaterniond foot = yaw_rotation(st.foot_heading[k]) * pitch(-st.toe_lift[k]);
    q[rig.up_leg[k]] = (hips.conjugate() * thigh).normalized();
    q[rig.leg[k]] = (thigh.conjugate() * shin).normalized();
    q[rig.foot[k]] = (shin.conjugate() * foot).normalized();
    q[rig.toe[k]] = pitch(-st.toe_bend[k]);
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
  // Take-off and landing with the knees a little bent (the landing lower): a leg is never
  // stretched to its full length, where knee flexion changes fastest.
  const double low = 0.22, lift = -0.012, landing_y = kStandHeight - 0.03;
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
    const double vy = (landing_y - kStandHeight - lift) / flight + g * flight / 2;
    y = kStandHeight + lift + vy * tf - g * tf * tf / 2;
    z = 0.15 + (distance - 0.3) * tf / flight;
    arms = 1.4 - 0.4 * tf / flight;
  } else if (t < absorb) {
    const double s = smoothstep((t - land) / (absorb - land));
    y = landing_y - (landing_y - kStandHeight + low * 0.8) * s;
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
  // The legs differ as real ones do: the right foot lands a little behind the left and
  // tucks less. Each foot eases out of its plant over the first half of the flight and back
  // onto the landing spot over the second, so no joint snaps.
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector3d side(rig.hip[k].x(), 0, 0);
    const Eigen::Vector3d start = Eigen::Vector3d(0, kAnkleHeight, 0) + side;
    const Eigen::Vector3d landing =
        Eigen::Vector3d(0, kAnkleHeight, distance - (k == 1 ? 0.1 : 0.0)) + side;
    const double leg = rig.thigh + rig.shin, tuck = spec.tuck * (k == 1 ? 0.8 : 1.0);
    const Eigen::Vector3d carried =
        st.hips + side + Eigen::Vector3d(0, rig.hip[k].y() - leg * (0.93 - tuck), 0.05);
    if (t <= take_off) {
      st.ankle[k] = start;
    } else if (t >= land) {
      st.ankle[k] = landing;
    } else {
      const double half = flight / 2;
      const double out = smoothstep((t - take_off) / half), in = smoothstep((land - t) / half);
      const Eigen::Vector3d from = start + out * (carried - start);
      st.ankle[k] = landing + in * (from - landing);
      st.toe_lift[k] = -0.4 * std::min(out, in);  // toes point down in the air
    }
  }
  return st;
}

}  // namespace styleirl::gait
