#include "core/motion/graph/clip_tags.h"

#include <cmath>
#include <limits>
#include <numbers>

namespace styleirl {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

std::string ClipTags::label() const {
  if (jump) return "jump";
  if (run) return "run";
  if (sidestep) return "sidestep";
  if (backward) return "backward";
  if (walk) return "walk";
  if (turn) return "turn";
  if (stand) return "stand";
  return "other";
}

std::string ClipTags::tag_list() const {
  std::string s;
  auto add = [&](bool on, const char* name) {
    if (!on) return;
    if (!s.empty()) s += ',';
    s += name;
  };
  add(stand, "stand");
  add(walk, "walk");
  add(run, "run");
  add(jump, "jump");
  add(sidestep, "sidestep");
  add(backward, "backward");
  add(turn, "turn");
  return s;
}

ClipTags tag_clip(const Motion& m, const TakeAnalysis& a, const ClipRange& clip,
                  const TagParams& params) {
  ClipTags t;
  const int first = clip.first, last = clip.last;
  const RootMotion& root = a.root;
  t.seconds = (last - first) / m.fps;
  const Displacement d = displacement(root, first, last);
  t.dx = d.dx;
  t.dz = d.dz;
  t.dtheta = d.dtheta;
  t.speed_mps = t.seconds > 0 ? ground_distance(root, first, last) / t.seconds : 0;
  const bool moving = t.speed_mps >= params.moving_mps;

  // Means over the clip's frames.
  double heading = 0, head_to_body = 0;
  double rise = 0;
  int flight = 0, longest_flight = 0, longest_start = -1;
  const bool has_head = !std::isnan(a.head_heading[first]);
  for (int f = first; f <= last; ++f) {
    heading += root.heading[f];
    if (has_head) head_to_body += wrap_angle(a.head_heading[f] - root.raw_heading[f]);
    rise = std::max(rise, a.pelvis_height[f] - a.pelvis_height[first]);
    const bool airborne = !a.contacts.empty() && !a.contacts.left[f] && !a.contacts.right[f];
    flight = airborne ? flight + 1 : 0;
    if (flight > longest_flight) {
      longest_flight = flight;
      longest_start = f - flight + 1;
    }
  }
  const double frames = last - first + 1;
  heading /= frames;
  t.flight_s = longest_flight / m.fps;
  t.pelvis_rise_m = rise;
  t.head_yaw_to_body_deg = has_head ? head_to_body / frames * kDeg : kNaN;

  t.travel_angle_deg = t.root_yaw_to_travel_deg = t.head_yaw_to_travel_deg = kNaN;
  if (moving) {
    const Eigen::Vector2d v = root.ground[last] - root.ground[first];
    const double travel = std::atan2(v.x(), v.y());
    t.travel_angle_deg = wrap_angle(travel - heading) * kDeg;
    t.root_yaw_to_travel_deg = -t.travel_angle_deg;
    if (has_head) {
      double head = 0;
      for (int f = first; f <= last; ++f) head += wrap_angle(a.head_heading[f] - travel);
      t.head_yaw_to_travel_deg = head / frames * kDeg;
    }
  }

  // Both feet leaving the ground together: the last planted frames of the two feet before
  // the longest flight lie close (running takes off from one foot).
  bool two_foot_takeoff = false;
  if (longest_start > 0) {
    auto last_planted = [&](const std::vector<uint8_t>& c) {
      int f = longest_start - 1;
      while (f >= 0 && !c[f]) --f;
      return f;
    };
    const int l = last_planted(a.contacts.left), r = last_planted(a.contacts.right);
    two_foot_takeoff = l >= 0 && r >= 0 && std::abs(l - r) <= params.takeoff_gap_s * m.fps;
  }
  t.jump = (two_foot_takeoff && t.flight_s >= params.hop_flight_s) ||
           t.flight_s >= params.leap_flight_s ||
           (t.flight_s >= params.hop_flight_s && t.pelvis_rise_m >= params.jump_rise_m);
  t.run = !t.jump && moving &&
          ((t.flight_s >= params.run_flight_s && t.speed_mps >= params.run_min_mps) ||
           t.speed_mps >= params.run_mps);
  t.turn = std::abs(t.dtheta) * kDeg >= params.turn_deg;
  t.stand = !moving && !t.jump && std::abs(t.dtheta) * kDeg < params.stand_turn_deg;
  if (moving) {
    const double angle = std::abs(t.travel_angle_deg);
    t.backward = angle > 135;
    t.sidestep = angle > 45 && angle <= 135;
    t.walk = !t.run && !t.jump && angle <= 45;
  }
  return t;
}

}  // namespace styleirl
