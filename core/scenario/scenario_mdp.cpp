#include "core/scenario/scenario_mdp.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "core/motion/base/motion_math.h"
#include "core/scenario/scenario_space.h"

namespace styleirl {

std::optional<int> ScenarioMdp::find_clip(const std::string& name) const {
  for (int c = 0; c < num_clips(); ++c) {
    if (clip(c).name == name) return c;
  }
  return std::nullopt;
}

uint64_t ScenarioMdp::key_of(const ScenarioState& s) const {
  if (env_.kind == ScenarioKind::kNavigation) {
    return static_cast<uint64_t>(s.clip) * slots_ + static_cast<uint64_t>(s.scenario);
  }
  if (s.scenario == 1) return grid_key(num_clips(), 0, 0, 0, slots_, nz_, nx_);
  return hazard_key(grid_key(s.clip, s.heading, s.cell_z, s.cell_x, slots_, nz_, nx_), s.phase,
                    s.bombs[0], s.bombs[1], phases_, bomb_base_);
}

ScenarioState ScenarioMdp::state_of_key(uint64_t key) const {
  ScenarioState s;
  if (env_.kind == ScenarioKind::kNavigation) {
    s.clip = static_cast<int>(key / slots_);
    s.scenario = static_cast<int>(key % slots_);
    return s;
  }
  if (env_.kind == ScenarioKind::kMap && key == grid_key(num_clips(), 0, 0, 0, slots_, nz_, nx_)) {
    s.clip = -1;
    s.scenario = 1;
    return s;
  }
  const uint64_t base = static_cast<uint64_t>(bomb_base_);
  const uint64_t inner = key % (static_cast<uint64_t>(phases_) * base * base);
  s.phase = static_cast<int>(inner / (base * base));
  s.bombs = {static_cast<int>(inner / base % base) - 1, static_cast<int>(inner % base) - 1};
  key /= static_cast<uint64_t>(phases_) * base * base;
  s.cell_x = static_cast<int>(key % nx_);
  s.cell_z = static_cast<int>(key / nx_ % nz_);
  s.heading = static_cast<int>(key / nx_ / nz_ % slots_);
  s.clip = static_cast<int>(key / nx_ / nz_ / slots_);
  return s;
}

ScenarioState ScenarioMdp::decode(StateId s) const { return state_of_key(keys_[s]); }

std::optional<StateId> ScenarioMdp::encode(const ScenarioState& s) const {
  const bool goal = env_.kind == ScenarioKind::kMap && s.scenario == 1;
  if (!goal) {
    if (s.clip < 0 || s.clip >= num_clips()) return std::nullopt;
    if (env_.kind == ScenarioKind::kNavigation) {
      if (s.scenario < 0 || s.scenario >= slots_ || s.cell_x || s.cell_z || s.heading) {
        return std::nullopt;
      }
    } else if (s.scenario != 0 || s.cell_x < 0 || s.cell_x >= nx_ || s.cell_z < 0 ||
               s.cell_z >= nz_ || s.heading < 0 || s.heading >= slots_ || s.phase < 0 ||
               s.phase >= phases_ || s.bombs[0] < -1 || s.bombs[0] > bomb_base_ - 2 ||
               s.bombs[1] < -1 || s.bombs[1] > bomb_base_ - 2) {
      return std::nullopt;
    }
  }
  const uint64_t key = key_of(goal ? ScenarioState{.clip = -1, .scenario = 1} : s);
  auto it = std::lower_bound(keys_.begin(), keys_.end(), key);
  if (it == keys_.end() || *it != key) return std::nullopt;
  return static_cast<StateId>(it - keys_.begin());
}

bool ScenarioMdp::is_goal(StateId s) const { return decode(s).clip < 0; }

WorldPose ScenarioMdp::world_pose(StateId id) const {
  const ScenarioState s = decode(id);
  WorldPose p;
  if (env_.kind == ScenarioKind::kNavigation) {
    p.heading = -s.scenario * 2 * M_PI / slots_;  // the desired direction is world +Z
    return p;
  }
  if (s.clip < 0) {
    p.x = (env_.goal->min_x + env_.goal->max_x) / 2;
    p.z = (env_.goal->min_z + env_.goal->max_z) / 2;
    return p;
  }
  p.x = (s.cell_x + 0.5) * env_.grid.cell_m;
  p.z = (s.cell_z + 0.5) * env_.grid.cell_m;
  p.heading = s.heading * 2 * M_PI / slots_;
  return p;
}

std::optional<ActionLanding> ScenarioMdp::landing(EdgeId e) const {
  if (landing_[e] == kNoLanding) return std::nullopt;
  return landings_[landing_[e]];
}

int ScenarioMdp::action_clip(StateId s, int a) const {
  const std::optional<ActionLanding> l = landing(mdp_.first_edge(s) + a);
  return l ? l->clip : -1;
}

int ScenarioMdp::find_action(StateId s, int c) const {
  for (int a = 0; a < mdp_.num_actions(s); ++a) {
    if (action_clip(s, a) == c) return a;
  }
  return -1;
}

Result<StateId> ScenarioMdp::locate(const StartPose& start, const HazardStart& hazard) const {
  ScenarioState s;
  if (start.clip.empty()) {
    s.clip = decode(mdp_.start_states()[0]).clip;
  } else {
    const std::optional<int> c = find_clip(start.clip);
    if (!c) return Error{"clip \"" + start.clip + "\" is not among the MDP's clips"};
    s.clip = *c;
  }
  if (env_.kind == ScenarioKind::kNavigation) {
    const long slot = std::lround(start.direction_deg / 360.0 * slots_);
    s.scenario = static_cast<int>(((slot % slots_) + slots_) % slots_);
  } else {
    if (Status st = locate_hazards(start, hazard, s); !st) return Error{st.error()};
    const double cell = env_.grid.cell_m;
    if (!(start.x >= 0 && start.z >= 0 && start.x <= env_.size_x && start.z <= env_.size_z)) {
      return Error{"the start (" + std::to_string(start.x) + ", " + std::to_string(start.z) +
                   ") is outside the map"};
    }
    s.cell_x = std::clamp(static_cast<int>(std::floor(start.x / cell)), 0, nx_ - 1);
    s.cell_z = std::clamp(static_cast<int>(std::floor(start.z / cell)), 0, nz_ - 1);
    const long h = std::lround(start.heading_deg / 360.0 * slots_);
    s.heading = static_cast<int>(((h % slots_) + slots_) % slots_);
  }
  const std::optional<StateId> id = encode(s);
  if (!id) {
    return Error{"no state for clip \"" + clip(s.clip).name +
                 "\" at this pose: it is blocked, unreachable from the environment's starts, "
                 "or has no way on"};
  }
  return *id;
}

Status ScenarioMdp::locate_hazards(const StartPose& start, const HazardStart& h,
                                   ScenarioState& s) const {
  if (env_.kind != ScenarioKind::kBombardment && env_.kind != ScenarioKind::kFloor) return {};
  if (h.phase) {
    if (*h.phase < 0 || *h.phase >= phases_) {
      return Error{"\"phase\" " + std::to_string(*h.phase) + " is outside 0 to " +
                   std::to_string(phases_ - 1)};
    }
    s.phase = *h.phase;
    for (size_t k = 0; k < 2; ++k) {
      if (!h.bombs_z[k]) continue;
      if (env_.kind != ScenarioKind::kBombardment) return Error{"a floor has no bombs"};
      if (!(*h.bombs_z[k] >= 0 && *h.bombs_z[k] <= env_.size_z)) {
        return Error{"a bomb at z = " + std::to_string(*h.bombs_z[k]) + " is outside the corridor"};
      }
      s.bombs[k] = bomb_cell_of(env_, *h.bombs_z[k]);
    }
    return {};
  }
  if (env_.kind == ScenarioKind::kBombardment) {
    s.bombs[1] = bomb_drop_cell(env_, start.z, start.heading_deg * M_PI / 180);
  }
  return {};
}

std::vector<ScenarioMdp::Bomb> ScenarioMdp::bombs(StateId id) const {
  std::vector<Bomb> out;
  if (env_.kind != ScenarioKind::kBombardment) return out;
  const ScenarioState s = decode(id);
  const int countdown[2] = {env_.bombs.fuse_steps - env_.bombs.period_steps - s.phase,
                            env_.bombs.fuse_steps - s.phase};
  for (int k = 0; k < 2; ++k) {
    if (s.bombs[k] < 0) continue;
    const WorldPose p = bomb_position(s.bombs[k]);
    out.push_back({p.x, p.z, countdown[k]});
  }
  return out;
}

WorldPose ScenarioMdp::bomb_position(int b) const {
  return {env_.size_x / 2, (b + 0.5) * env_.bombs.cell_m, 0};
}

int ScenarioMdp::bomb_cell_at(double z) const { return bomb_cell_of(env_, z); }

std::vector<int> ScenarioMdp::tile_countdowns(StateId id) const {
  std::vector<int> out;
  if (env_.kind != ScenarioKind::kFloor) return out;
  const int t = decode(id).phase;
  for (const FallingTile& tile : env_.floor.tiles) out.push_back(tile.fall_step - t);
  return out;
}

std::vector<WorldPose> ScenarioMdp::poses(const Trajectory& t) const {
  std::vector<WorldPose> out;
  if (t.steps.empty()) return out;
  WorldPose p = world_pose(t.steps.front().state);
  out.push_back(p);
  for (const Step& step : t.steps) {
    assert(step.state < mdp_.num_states() && step.action < mdp_.num_actions(step.state));
    const std::optional<ActionLanding> l = landing(mdp_.first_edge(step.state) + step.action);
    if (!l) break;
    const Eigen::Vector2d d = rotate_ground({l->target.dx, l->target.dz}, p.heading);
    p.x += d.x();
    p.z += d.y();
    p.heading += l->target.dtheta;
    out.push_back(p);
  }
  return out;
}

namespace {

// frames [r.first, r.last] of take, turned and moved rigidly so that the root's ground
// position at the first frame is at p and its smoothed heading (from_heading) becomes
// p.heading.
Motion placed_copy(const Motion& take, const ClipRange& r, double from_heading,
                   const WorldPose& p) {
  Motion m = take;
  m.keep_frames(r.first, r.last);
  const Eigen::Quaterniond turn = yaw_rotation(p.heading - from_heading);
  const Eigen::Vector3d pivot(m.root_translations[0].x(), 0, m.root_translations[0].z());
  const Eigen::Vector3d dest(p.x, 0, p.z);
  for (int f = 0; f < m.num_frames; ++f) {
    m.root_translations[f] = dest + turn * (m.root_translations[f] - pivot);
    m.frame_rotations(f)[0] = (turn * m.frame_rotations(f)[0]).normalized();
  }
  return m;
}

}  // namespace

ScenarioMdp::Playback ScenarioMdp::playback(const Trajectory& t) const {
  Playback out;
  const std::vector<WorldPose> at = poses(t);
  for (size_t k = 0; k + 1 < at.size(); ++k) {
    const Step& step = t.steps[k];
    const ActionLanding l = *landing(mdp_.first_edge(step.state) + step.action);
    const LibraryClipInfo& info = clip(l.clip);
    PathClip pc;
    double heading = info.start_heading;
    if (k == 0) {
      out.takes.push_back(
          placed_copy(library_->takes()[info.range.motion], info.range, info.start_heading, at[0]));
      pc.range = ClipRange{0, 0, info.range.num_frames() - 1};
      heading = at[0].heading;
    } else {
      pc.range = info.range;
      pc.range.motion += 1;
    }
    Result<ClipWarp> w = make_warp(info.own, l.target, heading,
                                   WarpBounds{1e9, 1, 1e9, 1});  // the build checked the bounds
    if (w) pc.warp = *w;
    out.clips.push_back(pc);
  }
  if (!out.clips.empty()) {
    out.takes.insert(out.takes.end(), library_->takes().begin(), library_->takes().end());
  }
  return out;
}

Result<ClipPath> ScenarioMdp::play(const Trajectory& t, const ClipPathParams& params) const {
  const Playback p = playback(t);
  if (p.clips.empty()) return Error{"the trajectory plays no clip"};
  return ClipPath::build(p.takes, p.clips, params);
}

}  // namespace styleirl
