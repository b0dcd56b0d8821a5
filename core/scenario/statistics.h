#pragma once
// The signature statistics of a rollout (issue 15, `styleirl scenario evaluate`): what shows a
// style on an environment, computed from the MDP's own features and clips, so they hold for any
// trajectory valid in the ScenarioMdp (a scripted run, a learned policy's rollout, a recording).
//
//   navigation   direction_error_deg: mean |desired - travel direction| over moving steps;
//                backward_share: steps playing a clip tagged backward; mean_speed_mps.
//   map          goal_reached; jump_over_count; facing_obstacle_share: steps whose head faces
//                the closest obstacle within 1.5 m within 45 degrees (face_obstacle > cos 45);
//                min_obstacle_distance_m: the least landing-cell distance to an obstacle box.
//   bombardment, damage_count: steps ending in damage; moving_share: steps not standing still;
//   floor        mean_bomb_distance_m: mean distance to the soonest live bomb (or tile about to
//                fall) over the steps that have one.

#include "core/mdp/trajectory.h"
#include "core/scenario/scenario_mdp.h"

namespace styleirl {

struct RolloutStatistics {
  int steps = 0;
  double direction_error_deg = 0, backward_share = 0, mean_speed_mps = 0;
  bool goal_reached = false;
  int jump_over_count = 0;
  double facing_obstacle_share = 0, min_obstacle_distance_m = 0;
  int damage_count = 0;
  double moving_share = 0, mean_bomb_distance_m = 0;
};

// The statistics of the scenario's kind (the others stay 0); t must be valid for mdp.mdp().
RolloutStatistics rollout_statistics(const ScenarioMdp& mdp, const Trajectory& t);

}  // namespace styleirl
