#pragma once
// The clip choice rule of recording (issue 18; docs/input.md, "How the recorder picks a clip"):
// the designer steers with a desired direction, a speed and three buttons, and at each clip
// boundary the recorder takes, among the actions the MDP state offers, the clip that best
// matches. A pure function of the state and the input, so a recording's clips can be predicted
// (and are, in the tests) from the inputs it read.
//
// Angles are radians, positive to the character's left (root_motion.h: dtheta > 0 turns left,
// a world heading grows toward +X). Every action of a state is scored by
//   heading  = |wrap(delta - turn)| + travel_weight * |wrap(delta - travel)|   when steering,
//              still_turn_weight * |turn|                                       when not;
//   speed    = speed_weight * |exit speed - desired speed|, the exit speed the clip's ground
//              speed over its second half (so a start, which ends fast, leads to walking and
//              a stop, which ends still, to standing), plus, while steering without run,
//              slow_weight * max(0, min(entry speed, desired speed) - exit speed) (slowing
//              below the speed asked for: no stopping while the stick is held; with run held
//              a stop may be the way into a run);
//   tags     = -jump_bonus for a jump clip with jump held, +jump_bonus without (a jump is
//              only taken when asked); the same with run_bonus for a run clip and run;
//              -stop_bonus for a stand clip with stop held;
// where delta is the desired direction relative to the facing, turn and travel the landed
// clip's heading change and direction of travel (its warp target; a clip slower than 0.25 m/s
// or tagged stand has no travel term), and the desired speed is
// speed * (run ? run_mps : walk_mps), 0 with stop held. Costs are in degrees (an angle of 1
// degree costs 1). An action's total is its own cost plus lookahead_discount times the least
// cost of lookahead - 1 more steps after it (the desired direction turning with the character,
// the input held), so a turn that pays off two clips later beats stopping and starting; the
// lowest total wins, ties going to the lower action index. Without jump held a jump clip is not
// taken at all unless the state offers nothing else.

#include <vector>

#include "core/mdp/mdp.h"
#include "core/motion/base/root_motion.h"  // wrap_angle
#include "core/scenario/scenario_mdp.h"

namespace styleirl {

struct SteeringInput {
  // The desired direction of travel relative to the character's facing (radians, positive to
  // its left). Ignored while speed is 0 and, in navigation, replaced by the state's own desired
  // direction (steering_direction()).
  double direction = 0;
  double speed = 0;  // 0 (not steering) .. 1 (full deflection)
  bool jump = false, stop = false, run = false;
};

struct SteeringParams {
  double walk_mps = 1.2;           // desired speed at full deflection
  double run_mps = 3.4;            // the same with run held
  double travel_weight = 0.5;      // of the travel direction's error, against the turn's
  double still_turn_weight = 0.5;  // turning while not steering
  double speed_weight = 40;        // degrees per m/s of speed error
  double slow_weight = 40;         // degrees per m/s of slowing below the desired speed
  double jump_bonus = 180;
  double run_bonus = 30;
  double stop_bonus = 30;
  int lookahead = 3;  // steps searched, >= 1 (1: the clip's own cost alone)
  double lookahead_discount = 0.8;
};

struct ClipScore {
  int action = -1;
  int clip = -1;  // ScenarioMdp::clip() index
  double heading = 0, speed = 0, tags = 0;
  double ahead = 0;  // choose_clip(): the discounted least cost of the steps after this one
  // The clip's own cost (without `ahead`).
  double total() const { return heading + speed + tags; }
};

// Every action of s that plays a clip, scored on its own (ahead = 0; the goal's stay action is
// left out).
std::vector<ClipScore> score_clips(const ScenarioMdp& mdp, StateId s, const SteeringInput& in,
                                   const SteeringParams& params = {});
// The action of s with the lowest total + ahead; action -1 when s offers no clip (the goal).
ClipScore choose_clip(const ScenarioMdp& mdp, StateId s, const SteeringInput& in,
                      const SteeringParams& params = {});

// The desired direction relative to the facing in s, for an input whose direction is the world
// heading `world_heading`: a map's state knows its heading, so this is world_heading minus it;
// navigation's state holds the desired direction itself (its slot), which is returned.
double steering_direction(const ScenarioMdp& mdp, StateId s, double world_heading);

// Navigation: s with its desired-direction slot set to the one nearest `relative` (radians,
// positive to the left); the stick sets the desired direction the state holds. A map's s, or
// one whose changed state is not in the MDP, comes back unchanged.
StateId with_desired_direction(const ScenarioMdp& mdp, StateId s, double relative);

}  // namespace styleirl
