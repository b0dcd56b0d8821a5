#include "core/motion/generator/starter_library.h"

#include <numbers>

#include "core/motion/io/bvh_writer.h"

namespace styleirl {

namespace {

constexpr double kDeg = std::numbers::pi / 180;

// Stride duration for a walking or running speed (cadence rises with speed).
double walk_cycle(double speed) { return 2 / (1.6 + 0.25 * speed); }
double run_cycle(double speed) { return 2 / (2.4 + 0.15 * speed); }

GaitSpec walk(const std::string& name, double speed) {
  GaitSpec g;
  g.name = name;
  g.forward_start = g.forward_end = speed;
  g.cycle_s = walk_cycle(speed);
  g.arm_swing = 0.15 + 0.2 * speed;
  g.bob = 0.012 + 0.01 * speed;
  return g;
}

GaitSpec run(const std::string& name, double speed) {
  GaitSpec g;
  g.name = name;
  g.run = true;
  g.forward_start = g.forward_end = speed;
  g.cycle_s = run_cycle(speed);
  g.duty = 0.38;
  g.step_height = 0.16;
  g.bob = 0.035;
  g.lean = 0.18;
  g.arm_swing = 0.6;
  g.elbow = 1.3;
  return g;
}

// From rest to rest: the speed is a sin^2 bell peaking at `forward` / `lateral`.
GaitSpec steps(const std::string& name, double forward, double lateral, double turn, int cycles) {
  GaitSpec g = walk(name, 0);
  g.bell = true;
  g.forward_start = forward;
  g.lateral_start = lateral;
  g.turn_rad = turn;
  g.cycles = cycles;
  g.cycle_s = 1.0;
  g.arm_swing = 0.2;
  g.bob = 0.015;
  g.step_height = 0.07;
  return g;
}

GaitSpec ramp(GaitSpec g, const std::string& name, double from, double to) {
  g.name = name;
  g.forward_start = from;
  g.forward_end = to;
  return g;
}

GaitSpec sneak(const std::string& name) {
  GaitSpec g = walk(name, 0.6);
  g.cycle_s = 1.4;
  g.crouch = 0.14;
  g.lean = 0.35;
  g.step_height = 0.06;
  g.arm_swing = 0.1;
  g.elbow = 1.1;
  g.bob = 0.008;
  g.head_yaw = 0;
  return g;
}

GaitSpec watchful(const std::string& name, double head) {
  GaitSpec g = walk(name, 1.0);
  g.head_yaw = head;
  g.arm_swing = 0.2;
  g.lean = 0.02;
  return g;
}

GaitSpec playful(const std::string& name) {
  GaitSpec g = walk(name, 1.3);
  g.cycle_s = 0.9;
  g.bob = 0.05;
  g.step_height = 0.15;
  g.arm_swing = 0.6;
  g.elbow = 0.6;
  g.lean = -0.02;
  return g;
}

GaitSpec stand(const std::string& name, double seconds, double head_sweep) {
  GaitSpec g;
  g.name = name;
  g.kind = GaitKind::kStand;
  g.seconds = seconds;
  g.head_sweep = head_sweep;
  return g;
}

GaitSpec jump(const std::string& name, double distance, double flight, double tuck) {
  GaitSpec g;
  g.name = name;
  g.kind = GaitKind::kJump;
  g.seconds = 1.6;
  g.jump_distance = distance;
  g.jump_flight_s = flight;
  g.tuck = tuck;
  return g;
}

GaitSpec turning(GaitSpec g, const std::string& name, double turn) {
  g.name = name;
  g.turn_rad = turn;
  return g;
}

}  // namespace

std::vector<GaitSpec> starter_clip_specs() {
  std::vector<GaitSpec> clips;
  // Standing and idling.
  clips.push_back(stand("stand_idle", 2.0, 0));
  clips.push_back(stand("stand_look_around", 3.0, 60 * kDeg));
  // Walking: start, stop, several speeds, turns while walking.
  clips.push_back(ramp(walk("", 1.2), "walk_start", 0, 1.2));
  clips.push_back(ramp(walk("", 1.2), "walk_stop", 1.2, 0));
  for (const auto& [name, speed] :
       {std::pair{"walk_slow", 0.8}, std::pair{"walk_0p9", 0.9}, std::pair{"walk", 1.2},
        std::pair{"walk_1p05", 1.05}, std::pair{"walk_brisk", 1.5}, std::pair{"walk_1p35", 1.35},
        std::pair{"walk_fast", 1.8}}) {
    clips.push_back(walk(name, speed));
  }
  clips.push_back(ramp(walk("", 1.2), "walk_speed_up", 1.2, 1.5));
  clips.push_back(ramp(walk("", 1.5), "walk_slow_down", 1.5, 1.2));
  for (const int deg : {45, -45, 90, -90, 180, -180}) {
    const std::string side = deg > 0 ? "left_" : "right_";
    GaitSpec g =
        turning(walk("", 1.2), "walk_turn_" + side + std::to_string(std::abs(deg)), deg * kDeg);
    if (std::abs(deg) == 180) g.cycles = 2;
    clips.push_back(g);
  }
  // Backward and sideways, from rest to rest.
  clips.push_back(steps("walk_backward", -1.0, 0, 0, 2));
  clips.push_back(steps("walk_backward_short", -0.8, 0, 0, 1));
  clips.push_back(steps("sidestep_left", 0, 0.7, 0, 1));
  clips.push_back(steps("sidestep_right", 0, -0.7, 0, 1));
  clips.push_back(steps("sidestep_left_long", 0, 0.8, 0, 2));
  clips.push_back(steps("sidestep_right_long", 0, -0.8, 0, 2));
  // Turns in place.
  for (const int deg : {45, -45, 90, -90, 180, -180}) {
    const std::string side = deg > 0 ? "left_" : "right_";
    clips.push_back(steps("turn_in_place_" + side + std::to_string(std::abs(deg)), 0, 0, deg * kDeg,
                          std::abs(deg) == 180 ? 2 : 1));
  }
  // Running.
  GaitSpec run_start = ramp(run("", 3.0), "run_start", 0, 3.0);
  run_start.cycles = 2;
  clips.push_back(run_start);
  GaitSpec run_stop = ramp(run("", 3.0), "run_stop", 3.0, 0);
  run_stop.cycles = 2;
  clips.push_back(run_stop);
  clips.push_back(run("run", 3.0));
  clips.push_back(run("run_fast", 3.6));
  clips.push_back(ramp(run("", 3.6), "run_speed_up", 3.0, 3.6));
  clips.push_back(ramp(run("", 3.6), "run_slow_down", 3.6, 3.0));
  clips.push_back(turning(run("", 3.0), "run_turn_left_45", 45 * kDeg));
  clips.push_back(turning(run("", 3.0), "run_turn_right_45", -45 * kDeg));
  // Jumps.
  clips.push_back(jump("jump_forward", 0.8, 0.4, 0.12));
  clips.push_back(jump("jump_over_obstacle", 1.2, 0.55, 0.35));
  // Styles: a cautious sneak, a watchful walk that keeps the head turned, a bouncy walk.
  clips.push_back(ramp(sneak(""), "sneak_start", 0, 0.6));
  clips.push_back(sneak("sneak"));
  clips.push_back(turning(sneak(""), "sneak_turn_left_90", 90 * kDeg));
  clips.push_back(turning(sneak(""), "sneak_turn_right_90", -90 * kDeg));
  clips.push_back(ramp(sneak(""), "sneak_stop", 0.6, 0));
  clips.push_back(ramp(watchful("", 50 * kDeg), "watchful_start_left", 0, 1.0));
  clips.push_back(watchful("watchful_walk_left", 50 * kDeg));
  clips.push_back(ramp(watchful("", 50 * kDeg), "watchful_stop_left", 1.0, 0));
  clips.push_back(ramp(watchful("", -50 * kDeg), "watchful_start_right", 0, 1.0));
  clips.push_back(watchful("watchful_walk_right", -50 * kDeg));
  clips.push_back(ramp(watchful("", -50 * kDeg), "watchful_stop_right", 1.0, 0));
  clips.push_back(ramp(playful(""), "playful_start", 0, 1.3));
  clips.push_back(playful("playful_walk"));
  clips.push_back(turning(playful(""), "playful_turn_left_90", 90 * kDeg));
  clips.push_back(turning(playful(""), "playful_turn_right_90", -90 * kDeg));
  clips.push_back(ramp(playful(""), "playful_stop", 1.3, 0));
  return clips;
}

Status write_starter_library(const std::string& dir, std::vector<std::string>* written) {
  for (const GaitSpec& spec : starter_clip_specs()) {
    const std::string path = dir + "/" + spec.name + ".bvh";
    if (Status s = save_bvh(make_gait_clip(spec, kStarterFps), path); !s) return s;
    if (written) written->push_back(path);
  }
  return {};
}

}  // namespace styleirl
