#include "app/studio/recording.h"

#include <cassert>
#include <cmath>

namespace styleirl::studio {

double stick_heading(float x, float y, double view_yaw) {
  // The camera looks along (-sin yaw, -cos yaw) in (x, z); its right is (cos yaw, -sin yaw).
  const double c = std::cos(view_yaw), s = std::sin(view_yaw);
  const double wx = x * c - y * s, wz = -x * s - y * c;
  return (wx == 0 && wz == 0) ? 0.0 : std::atan2(wx, wz);
}

Recording::Recording(std::shared_ptr<const ScenarioMdp> mdp, StateId start)
    : mdp_(std::move(mdp)), start_(start), state_(start) {
  assert(mdp_ && start < mdp_->mdp().num_states());
  facing_ = mdp_->world_pose(start).heading;
}

bool Recording::finished() const { return mdp_->is_goal(state_); }

namespace {
bool steers(const InputState& in) { return in.speed > 0 && !in.stop; }
}  // namespace

StateId Recording::steered_state(const InputState& in, double view_yaw) const {
  if (mdp_->kind() != ScenarioKind::kNavigation || !steers(in)) return state_;
  const double relative = wrap_angle(stick_heading(in.x, in.y, view_yaw) - facing_);
  return with_desired_direction(*mdp_, state_, relative);
}

SteeringInput Recording::steering(const InputState& in, double view_yaw) const {
  SteeringInput s;
  const StateId at = steered_state(in, view_yaw);
  s.direction = steering_direction(*mdp_, at, stick_heading(in.x, in.y, view_yaw));
  s.speed = in.speed;
  s.jump = in.jump;
  s.stop = in.stop;
  s.run = in.run;
  return s;
}

ClipScore Recording::preview(const InputState& in, double view_yaw) const {
  if (finished()) return {};
  return choose_clip(*mdp_, steered_state(in, view_yaw), steering(in, view_yaw));
}

RecordedStep Recording::step(const InputState& in, double view_yaw) {
  RecordedStep r;
  if (finished()) return r;
  r.state = steered_state(in, view_yaw);
  r.new_piece = r.state != state_;
  const SteeringInput s = steering(in, view_yaw);
  const ClipScore c = choose_clip(*mdp_, r.state, s);
  if (c.action < 0) return r;
  r.action = c.action;
  r.clip = c.clip;
  r.input = in;
  r.direction = s.direction;
  const EdgeId e = mdp_->mdp().first_edge(r.state) + c.action;
  state_ = mdp_->mdp().next(e);
  facing_ = mdp_->kind() == ScenarioKind::kNavigation ? facing_ + mdp_->landing(e)->target.dtheta
                                                      : mdp_->world_pose(state_).heading;
  steps_.push_back(r);
  return r;
}

Trajectory Recording::playback_trajectory() const {
  Trajectory t;
  StateId s = start_;
  for (const RecordedStep& r : steps_) {
    const int a = mdp_->find_action(s, r.clip);
    if (a < 0) break;  // navigation offers every successor in every slot; kept for safety
    t.steps.push_back({s, a});
    s = mdp_->mdp().next(mdp_->mdp().first_edge(s) + a);
  }
  return t;
}

std::vector<Trajectory> Recording::pieces() const {
  std::vector<Trajectory> out;
  for (size_t k = 0; k < steps_.size(); ++k) {
    if (k == 0 || steps_[k].new_piece) out.emplace_back();
    out.back().steps.push_back({steps_[k].state, steps_[k].action});
  }
  return out;
}

std::vector<ScenarioExample> Recording::examples(const std::string& name) const {
  std::vector<ScenarioExample> out;
  const std::vector<Trajectory> p = pieces();
  for (size_t k = 0; k < p.size(); ++k) {
    const std::string n = k == 0 ? name : name + " (" + std::to_string(k + 1) + ")";
    out.push_back(decode_trajectory(*mdp_, p[k], n));
  }
  return out;
}

}  // namespace styleirl::studio
