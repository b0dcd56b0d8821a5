#include "core/scenario/steering.h"

#include <algorithm>
#include <cmath>

#include "core/motion/base/root_motion.h"

namespace styleirl {

namespace {

constexpr double kDegrees = 180.0 / M_PI;

// The ground speed over the clip's first or second half (the gait it takes the character from
// or leaves it in: a start ends fast, a stop ends still), scaled as the warp scales the whole
// clip's travel.
double half_speed(const LibraryClipInfo& clip, const Displacement& target, bool second) {
  const size_t n = clip.path.size();
  if (n < 3 || clip.tags.seconds <= 0) return 0.0;
  const size_t mid = (n - 1) / 2;
  const double frames = static_cast<double>(second ? n - 1 - mid : mid);
  const double seconds = clip.tags.seconds * frames / static_cast<double>(n - 1);
  const double own = clip.path.back().norm();
  const double scale = own > 1e-6 ? std::hypot(target.dx, target.dz) / own : 1.0;
  const Eigen::Vector2d d = second ? clip.path.back() - clip.path[mid] : clip.path[mid];
  return seconds > 0 ? d.norm() * scale / seconds : 0.0;
}

double tag_cost(const ClipTags& tags, const SteeringInput& in, const SteeringParams& p) {
  double cost = 0;
  if (tags.jump) cost += in.jump ? -p.jump_bonus : p.jump_bonus;
  if (tags.run) cost += in.run ? -p.run_bonus : p.run_bonus;
  if (tags.stand && in.stop) cost -= p.stop_bonus;
  return cost;
}

}  // namespace

std::vector<ClipScore> score_clips(const ScenarioMdp& mdp, StateId s, const SteeringInput& in,
                                   const SteeringParams& p) {
  std::vector<ClipScore> out;
  const bool steering = in.speed > 0 && !in.stop;
  const double delta = wrap_angle(in.direction);
  const double desired_mps = in.stop ? 0.0 : in.speed * (in.run ? p.run_mps : p.walk_mps);
  const int n = mdp.mdp().num_actions(s);
  for (int a = 0; a < n; ++a) {
    const std::optional<ActionLanding> l = mdp.landing(mdp.mdp().first_edge(s) + a);
    if (!l) continue;  // the goal's stay
    const LibraryClipInfo& info = mdp.clip(l->clip);
    const Displacement& t = l->target;
    const double speed = half_speed(info, t, true);
    const bool moving = !info.tags.stand && speed >= 0.25;
    ClipScore score;
    score.action = a;
    score.clip = l->clip;
    if (steering) {
      score.heading = std::abs(wrap_angle(delta - t.dtheta)) * kDegrees;
      if (moving) {
        const double travel = std::atan2(t.dx, t.dz);
        score.heading += p.travel_weight * std::abs(wrap_angle(delta - travel)) * kDegrees;
      }
    } else {
      score.heading = p.still_turn_weight * std::abs(wrap_angle(t.dtheta)) * kDegrees;
    }
    score.speed = p.speed_weight * std::abs(speed - desired_mps);
    if (steering && !in.run) {  // slowing below the walking speed asked for
      const double entry = half_speed(info, t, false);
      score.speed += p.slow_weight * std::max(0.0, std::min(entry, desired_mps) - speed);
    }
    score.tags = tag_cost(info.tags, in, p);
    out.push_back(score);
  }
  return out;
}

namespace {

// The least cost of `depth` more steps from s, the desired direction turning with the character.
double best_ahead(const ScenarioMdp& mdp, StateId s, SteeringInput in, const SteeringParams& p,
                  int depth) {
  if (depth <= 0) return 0.0;
  double best = 0.0;
  bool any = false;
  for (const ClipScore& c : score_clips(mdp, s, in, p)) {
    const EdgeId e = mdp.mdp().first_edge(s) + c.action;
    SteeringInput next = in;
    next.direction = wrap_angle(in.direction - mdp.landing(e)->target.dtheta);
    const double total =
        c.total() + p.lookahead_discount * best_ahead(mdp, mdp.mdp().next(e), next, p, depth - 1);
    if (!any || total < best) best = total;
    any = true;
  }
  return best;
}

}  // namespace

ClipScore choose_clip(const ScenarioMdp& mdp, StateId s, const SteeringInput& in,
                      const SteeringParams& p) {
  ClipScore best;
  double best_total = 0.0;
  const std::vector<ClipScore> scores = score_clips(mdp, s, in, p);
  bool only_jumps = true;
  for (const ClipScore& c : scores) only_jumps &= mdp.clip(c.clip).tags.jump;
  for (ClipScore c : scores) {
    if (!in.jump && !only_jumps && mdp.clip(c.clip).tags.jump) continue;
    const EdgeId e = mdp.mdp().first_edge(s) + c.action;
    SteeringInput next = in;
    next.direction = wrap_angle(in.direction - mdp.landing(e)->target.dtheta);
    c.ahead = p.lookahead_discount * best_ahead(mdp, mdp.mdp().next(e), next, p, p.lookahead - 1);
    const double total = c.total() + c.ahead;
    if (best.action < 0 || total < best_total) {
      best = c;
      best_total = total;
    }
  }
  return best;
}

double steering_direction(const ScenarioMdp& mdp, StateId s, double world_heading) {
  const ScenarioState st = mdp.decode(s);
  if (mdp.kind() == ScenarioKind::kNavigation) {
    return wrap_angle(st.scenario * 2 * M_PI / mdp.environment().grid.direction_slots);
  }
  return wrap_angle(world_heading - mdp.world_pose(s).heading);
}

StateId with_desired_direction(const ScenarioMdp& mdp, StateId s, double relative) {
  if (mdp.kind() != ScenarioKind::kNavigation) return s;
  ScenarioState st = mdp.decode(s);
  const int slots = mdp.environment().grid.direction_slots;
  const long slot = std::lround(wrap_angle(relative) / (2 * M_PI) * slots);
  st.scenario = static_cast<int>(((slot % slots) + slots) % slots);
  return mdp.encode(st).value_or(s);
}

}  // namespace styleirl
