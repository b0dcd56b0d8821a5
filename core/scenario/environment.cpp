#include "core/scenario/environment.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace styleirl {

const char* scenario_kind_name(ScenarioKind kind) {
  switch (kind) {
    case ScenarioKind::kNavigation:
      return "navigation";
    case ScenarioKind::kMap:
      return "map";
    case ScenarioKind::kBombardment:
      return "bombardment";
    case ScenarioKind::kFloor:
      return "floor";
  }
  return "?";
}

std::optional<ScenarioKind> parse_scenario_kind(const std::string& name) {
  if (name == "navigation") return ScenarioKind::kNavigation;
  if (name == "map") return ScenarioKind::kMap;
  if (name == "bombardment") return ScenarioKind::kBombardment;
  if (name == "floor") return ScenarioKind::kFloor;
  return std::nullopt;
}

namespace {

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string obstacle_label(const Obstacle& o) { return "obstacle '" + o.name + "'"; }

bool finite(std::initializer_list<double> values) {
  for (double v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

// Distance from (x, z) to a box (0 inside).
double box_distance(double x, double z, double x0, double z0, double x1, double z1) {
  const double dx = std::max({x0 - x, 0.0, x - x1});
  const double dz = std::max({z0 - z, 0.0, z - z1});
  return std::hypot(dx, dz);
}

Status check_box(const std::string& what, double x0, double z0, double x1, double z1,
                 const Environment& env) {
  if (!finite({x0, z0, x1, z1})) return Error{what + ": a corner is not a finite number"};
  if (!(x1 > x0 && z1 > z0)) {
    return Error{what + ": \"max\" must be larger than \"min\" on both axes (it is empty)"};
  }
  if (x0 < 0 || z0 < 0 || x1 > env.size_x || z1 > env.size_z) {
    return Error{what + ": [" + num(x0) + ", " + num(z0) + "] - [" + num(x1) + ", " + num(z1) +
                 "] is outside the map [0, 0] - [" + num(env.size_x) + ", " + num(env.size_z) +
                 "]"};
  }
  return {};
}

Status check_grid(const Environment& env) {
  const Discretization& g = env.grid;
  if (!(g.cell_m >= 0.05 && g.cell_m <= 2)) {
    return Error{"\"cell_m\" is " + num(g.cell_m) + ", expected 0.05 to 2 metres"};
  }
  if (g.heading_slots < 4 || g.heading_slots > 64) {
    return Error{"\"heading_slots\" is " + std::to_string(g.heading_slots) + ", expected 4 to 64"};
  }
  if (g.direction_slots < 8 || g.direction_slots > 360) {
    return Error{"\"direction_slots\" is " + std::to_string(g.direction_slots) +
                 ", expected 8 to 360"};
  }
  if (!(env.gamma > 0 && env.gamma < 1)) {
    return Error{"\"gamma\" is " + num(env.gamma) + ", expected a number in (0, 1)"};
  }
  if (!(env.character_radius_m >= 0 && env.character_radius_m <= 1)) {
    return Error{"\"character_radius_m\" is " + num(env.character_radius_m) +
                 ", expected 0 to 1 metre"};
  }
  if (!(env.jump_clearance_m >= 0 && env.jump_clearance_m <= 2)) {
    return Error{"\"jump_clearance_m\" is " + num(env.jump_clearance_m) +
                 ", expected 0 to 2 metres"};
  }
  return {};
}

// Size, obstacles and starts: what every scenario with a grid pose needs.
Status check_ground(const Environment& env) {
  if (!finite({env.size_x, env.size_z}) || env.size_x <= 0 || env.size_z <= 0) {
    return Error{"\"size_m\" must be two positive numbers"};
  }
  const double cells = std::max(env.size_x, env.size_z) / env.grid.cell_m;
  if (cells > kMaxCellsPerSide) {
    return Error{"\"size_m\" is " + num(cells) + " cells on its longer side, more than the " +
                 std::to_string(kMaxCellsPerSide) + " the builder accepts"};
  }
  for (size_t i = 0; i < env.obstacles.size(); ++i) {
    const Obstacle& o = env.obstacles[i];
    if (Status s = check_box(obstacle_label(o), o.min_x, o.min_z, o.max_x, o.max_z, env); !s) {
      return s;
    }
    if (!(std::isfinite(o.height_m) && o.height_m > 0)) {
      return Error{obstacle_label(o) + ": \"height_m\" must be a positive number"};
    }
    for (size_t j = 0; j < i; ++j) {
      const Obstacle& p = env.obstacles[j];
      if (o.min_x < p.max_x && p.min_x < o.max_x && o.min_z < p.max_z && p.min_z < o.max_z) {
        return Error{obstacle_label(o) + " overlaps " + obstacle_label(p)};
      }
    }
  }
  for (size_t i = 0; i < env.starts.size(); ++i) {
    const StartPose& s = env.starts[i];
    const std::string what = "start " + std::to_string(i);
    if (!finite({s.x, s.z, s.heading_deg})) return Error{what + ": not a finite pose"};
    if (s.x < 0 || s.z < 0 || s.x > env.size_x || s.z > env.size_z) {
      return Error{what + ": (" + num(s.x) + ", " + num(s.z) + ") is outside the map"};
    }
    for (const Obstacle& o : env.obstacles) {
      if (box_distance(s.x, s.z, o.min_x, o.min_z, o.max_x, o.max_z) < env.character_radius_m) {
        return Error{what + ": (" + num(s.x) + ", " + num(s.z) + ") is blocked by " +
                     obstacle_label(o) + " (closer than the character's radius)"};
      }
    }
  }
  return {};
}

Status check_map(const Environment& env) {
  if (Status s = check_ground(env); !s) return s;
  if (!env.goal) return Error{"a map needs a \"goal\" region"};
  const Region& g = *env.goal;
  if (Status s = check_box("the goal", g.min_x, g.min_z, g.max_x, g.max_z, env); !s) return s;
  for (const Obstacle& o : env.obstacles) {
    if (g.min_x < o.max_x && o.min_x < g.max_x && g.min_z < o.max_z && o.min_z < g.max_z) {
      return Error{"the goal overlaps " + obstacle_label(o)};
    }
  }
  for (size_t i = 0; i < env.starts.size(); ++i) {
    if (g.contains(env.starts[i].x, env.starts[i].z)) {
      return Error{"start " + std::to_string(i) + ": it is already in the goal"};
    }
  }
  return {};
}

Status check_bombardment(const Environment& env) {
  if (Status s = check_ground(env); !s) return s;
  const BombSchedule& b = env.bombs;
  if (b.period_steps < 1 || b.period_steps > 20) {
    return Error{"bombs: \"period_steps\" is " + std::to_string(b.period_steps) +
                 ", expected 1 to 20"};
  }
  if (b.fuse_steps <= b.period_steps || b.fuse_steps > 2 * b.period_steps) {
    return Error{"bombs: \"fuse_steps\" is " + std::to_string(b.fuse_steps) +
                 ", expected more than \"period_steps\" and at most twice it (at most two "
                 "bombs live)"};
  }
  if (!(b.blast_radius_m > 0 && b.blast_radius_m <= 10)) {
    return Error{"bombs: \"blast_radius_m\" is " + num(b.blast_radius_m) +
                 ", expected more than 0 and at most 10 metres"};
  }
  if (!(b.cell_m >= env.grid.cell_m && b.cell_m <= 5)) {
    return Error{"bombs: \"cell_m\" is " + num(b.cell_m) + ", expected the grid's cell (" +
                 num(env.grid.cell_m) + " m) to 5 metres"};
  }
  if (env.size_z / b.cell_m > kMaxBombCells) {
    return Error{"bombs: the corridor is " + num(env.size_z / b.cell_m) +
                 " bomb cells long, more than the " + std::to_string(kMaxBombCells) +
                 " the builder accepts"};
  }
  if (!(b.ahead_m >= 0 && b.ahead_m <= 10)) {
    return Error{"bombs: \"ahead_m\" is " + num(b.ahead_m) + ", expected 0 to 10 metres"};
  }
  return {};
}

Status check_floor(const Environment& env) {
  if (Status s = check_ground(env); !s) return s;
  const FloorSchedule& f = env.floor;
  if (f.tiles.empty()) return Error{"floor: no \"tiles\": at least one falling tile is needed"};
  if (f.warning_steps < 1 || f.warning_steps > 50) {
    return Error{"floor: \"warning_steps\" is " + std::to_string(f.warning_steps) +
                 ", expected 1 to 50"};
  }
  for (size_t i = 0; i < f.tiles.size(); ++i) {
    const FallingTile& t = f.tiles[i];
    const std::string what = "tile '" + t.name + "'";
    if (Status s = check_box(what, t.min_x, t.min_z, t.max_x, t.max_z, env); !s) return s;
    if (t.fall_step < 1 || t.fall_step > kMaxFallStep) {
      return Error{what + ": \"fall_step\" is " + std::to_string(t.fall_step) + ", expected 1 to " +
                   std::to_string(kMaxFallStep)};
    }
    for (size_t j = 0; j < i; ++j) {
      const FallingTile& p = f.tiles[j];
      if (t.min_x < p.max_x && p.min_x < t.max_x && t.min_z < p.max_z && p.min_z < t.max_z) {
        return Error{what + " overlaps tile '" + p.name + "'"};
      }
    }
  }
  return {};
}

}  // namespace

Status Environment::validate() const {
  if (Status s = check_grid(*this); !s) return s;
  if (starts.empty()) return Error{"no \"starts\": at least one start pose is needed"};
  if (kind == ScenarioKind::kMap) return check_map(*this);
  if (kind == ScenarioKind::kBombardment) return check_bombardment(*this);
  if (kind == ScenarioKind::kFloor) return check_floor(*this);
  for (size_t i = 0; i < starts.size(); ++i) {
    if (!std::isfinite(starts[i].direction_deg)) {
      return Error{"start " + std::to_string(i) + ": \"direction_deg\" is not a finite number"};
    }
  }
  return {};
}

}  // namespace styleirl
