#include "core/scenario/statistics.h"

#include <algorithm>
#include <cmath>

#include "core/scenario/grid_moves.h"

namespace styleirl {

namespace {

void hazard_stats(const ScenarioMdp& m, const Trajectory& t, RolloutStatistics& r) {
  int moving = 0, with_bomb = 0;
  double distance = 0;
  for (const Step& step : t.steps) {
    const std::span<const float> phi = m.mdp().phi(m.mdp().first_edge(step.state) + step.action);
    r.damage_count += phi[0] > 0.5f;
    moving += phi[1] < 0.5f;
    if (phi[4] > 0) {
      distance += -std::log(static_cast<double>(phi[4]));
      ++with_bomb;
    }
  }
  r.moving_share =
      static_cast<double>(moving) / static_cast<double>(std::max<size_t>(1, t.steps.size()));
  r.mean_bomb_distance_m = with_bomb ? distance / with_bomb : 0;
}

void map_stats(const ScenarioMdp& m, const Trajectory& t, RolloutStatistics& r) {
  int facing = 0;
  double closest = 1e300;
  const std::vector<WorldPose> poses = m.poses(t);
  for (size_t k = 0; k < t.steps.size(); ++k) {
    const Step& step = t.steps[k];
    const EdgeId e = m.mdp().first_edge(step.state) + step.action;
    const std::span<const float> phi = m.mdp().phi(e);
    r.jump_over_count += phi[2] > 0.5f;
    facing += phi[7] > std::cos(M_PI / 4);
    r.goal_reached = r.goal_reached || m.is_goal(m.mdp().next(e));
    if (k + 1 < poses.size() && !m.is_goal(m.mdp().next(e))) {
      for (const Obstacle& o : m.environment().obstacles) {
        closest = std::min(closest, box_distance({poses[k + 1].x, poses[k + 1].z}, o, nullptr));
      }
    }
  }
  r.facing_obstacle_share =
      static_cast<double>(facing) / static_cast<double>(std::max<size_t>(1, t.steps.size()));
  r.min_obstacle_distance_m = closest == 1e300 ? 0 : closest;
}

void navigation_stats(const ScenarioMdp& m, const Trajectory& t, RolloutStatistics& r) {
  int moving = 0, backward = 0;
  double error = 0, speed = 0;
  for (const Step& step : t.steps) {
    const std::span<const float> phi = m.mdp().phi(m.mdp().first_edge(step.state) + step.action);
    backward += m.clip(m.action_clip(step.state, step.action)).tags.backward;
    speed += phi[6];
    if (phi[6] > 0.1f) {
      error += std::acos(std::clamp(static_cast<double>(phi[0]), -1.0, 1.0)) * 180 / M_PI;
      ++moving;
    }
  }
  const double n = static_cast<double>(std::max<size_t>(1, t.steps.size()));
  r.backward_share = backward / n;
  r.mean_speed_mps = speed / n;
  r.direction_error_deg = moving ? error / moving : 0;
}

}  // namespace

RolloutStatistics rollout_statistics(const ScenarioMdp& m, const Trajectory& t) {
  RolloutStatistics r;
  r.steps = static_cast<int>(t.steps.size());
  switch (m.kind()) {
    case ScenarioKind::kNavigation:
      navigation_stats(m, t, r);
      break;
    case ScenarioKind::kMap:
      map_stats(m, t, r);
      break;
    case ScenarioKind::kBombardment:
    case ScenarioKind::kFloor:
      hazard_stats(m, t, r);
      break;
  }
  return r;
}

}  // namespace styleirl
