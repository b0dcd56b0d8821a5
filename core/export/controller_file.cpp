#include "core/export/controller_file.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

#include <nlohmann/json.hpp>

#include "core/mdp/json_writing.h"
#include "core/scenario/environment_json.h"

namespace styleirl {

namespace {

using Json = nlohmann::json;

int cells(double size, double cell) {
  return std::max(1, static_cast<int>(std::floor(size / cell + 1e-9)));
}

void put_strings(JsonTextWriter& w, const std::vector<std::string>& list) {
  w.put('[');
  for (size_t i = 0; i < list.size(); ++i) {
    if (i) w.put(", ");
    w.put_string(list[i]);
  }
  w.put(']');
}

}  // namespace

uint64_t Controller::key(const ControllerState& s) const {
  const uint64_t n = static_cast<uint64_t>(slot_count);
  if (environment.kind == ScenarioKind::kNavigation) {
    return static_cast<uint64_t>(s.clip) * n + static_cast<uint64_t>(s.scenario);
  }
  const uint64_t clip = s.clip < 0 ? clips.size() : static_cast<uint64_t>(s.clip);
  const uint64_t heading = s.clip < 0 ? 0 : static_cast<uint64_t>(s.heading);
  const uint64_t z = s.clip < 0 ? 0 : static_cast<uint64_t>(s.cell_z);
  const uint64_t x = s.clip < 0 ? 0 : static_cast<uint64_t>(s.cell_x);
  return ((clip * n + heading) * static_cast<uint64_t>(cells_z) + z) *
             static_cast<uint64_t>(cells_x) +
         x;
}

int64_t Controller::find(const ControllerState& d) const {
  const uint64_t k = key(d);
  auto it = std::lower_bound(states.begin(), states.end(), k,
                             [&](const ControllerState& s, uint64_t v) { return key(s) < v; });
  if (it == states.end() || key(*it) != k) return -1;
  return it - states.begin();
}

WorldPose Controller::pose(uint32_t state) const {
  const ControllerState& s = states[state];
  WorldPose p;
  if (environment.kind == ScenarioKind::kNavigation) {
    p.heading = -s.scenario * 2 * M_PI / slot_count;
  } else if (s.clip < 0) {
    p.x = (environment.goal->min_x + environment.goal->max_x) / 2;
    p.z = (environment.goal->min_z + environment.goal->max_z) / 2;
  } else {
    p.x = (s.cell_x + 0.5) * environment.grid.cell_m;
    p.z = (s.cell_z + 0.5) * environment.grid.cell_m;
    p.heading = s.heading * 2 * M_PI / slot_count;
  }
  return p;
}

Controller make_controller(const ScenarioMdp& mdp, const Policy& policy,
                           const std::vector<double>& weights, const std::string& style) {
  const Mdp& m = mdp.mdp();
  Controller c;
  c.style = style;
  c.features = m.feature_names();
  c.weights = weights;
  c.environment = mdp.environment();
  const Environment& env = c.environment;
  const bool map = env.kind == ScenarioKind::kMap;
  c.cells_x = map ? cells(env.size_x, env.grid.cell_m) : 1;
  c.cells_z = map ? cells(env.size_z, env.grid.cell_m) : 1;
  c.slot_count = map ? env.grid.heading_slots : env.grid.direction_slots;
  for (int k = 0; k < mdp.num_clips(); ++k) c.clips.push_back(mdp.clip(k).name);
  for (StateId s : m.start_states()) c.starts.push_back(s);
  std::map<std::tuple<int, double, double, double>, int> landing_index;
  c.states.reserve(static_cast<size_t>(m.num_states()));
  for (StateId s = 0; s < m.num_states(); ++s) {
    const ScenarioState d = mdp.decode(s);
    const EdgeId e = m.first_edge(s) + static_cast<EdgeId>(policy[s]);
    ControllerState row{d.clip, d.cell_x, d.cell_z, d.heading, d.scenario, -1, m.next(e)};
    if (const std::optional<ActionLanding> l = mdp.landing(e)) {
      const auto key = std::make_tuple(l->clip, l->target.dx, l->target.dz, l->target.dtheta);
      auto [it, added] = landing_index.emplace(key, static_cast<int>(c.landings.size()));
      if (added) c.landings.push_back({l->clip, l->target.dx, l->target.dz, l->target.dtheta});
      row.landing = it->second;
    }
    c.states.push_back(row);
  }
  return c;
}

namespace {

void write_controller(const Controller& c, JsonTextWriter& w) {
  w.put("{\"format\": ");
  w.put_string(kControllerFormat);
  w.put(",\n \"style\": ");
  w.put_string(c.style);
  w.put(",\n \"features\": ");
  put_strings(w, c.features);
  w.put(",\n \"weights\": [");
  for (size_t i = 0; i < c.weights.size(); ++i) {
    if (i) w.put(", ");
    w.put_double(c.weights[i]);
  }
  w.put("],\n \"environment\": ");
  w.put(Json::parse(environment_to_json(c.environment)).dump());
  w.put(",\n \"encoding\": {\"scenario\": ");
  w.put_string(scenario_kind_name(c.environment.kind));
  w.put(", \"cells\": [");
  w.put_signed(c.cells_x);
  w.put(", ");
  w.put_signed(c.cells_z);
  w.put("], \"slots\": ");
  w.put_signed(c.slot_count);
  w.put("},\n \"clips\": ");
  put_strings(w, c.clips);
  w.put(",\n \"landings\": [");
  for (size_t i = 0; i < c.landings.size(); ++i) {
    const ControllerLanding& l = c.landings[i];
    w.put(i ? ",\n  [" : "\n  [");
    w.put_signed(l.clip);
    for (double v : {l.dx, l.dz, l.dtheta}) {
      w.put(", ");
      w.put_double(v);
    }
    w.put(']');
  }
  w.put("],\n \"starts\": [");
  for (size_t i = 0; i < c.starts.size(); ++i) {
    if (i) w.put(", ");
    w.put_unsigned(c.starts[i]);
  }
  w.put("],\n \"states\": [");
  for (size_t i = 0; i < c.states.size(); ++i) {
    const ControllerState& s = c.states[i];
    w.put(i ? ",\n  [" : "\n  [");
    for (int v : {s.clip, s.cell_x, s.cell_z, s.heading, s.scenario, s.landing}) {
      w.put_signed(v);
      w.put(',');
    }
    w.put_unsigned(s.next);
    w.put(']');
  }
  w.put("]}\n");
}

}  // namespace

std::string controller_to_json(const Controller& c) {
  JsonTextWriter w;
  write_controller(c, w);
  return w.take_text();
}

Status save_controller(const Controller& c, const std::string& path) {
  JsonTextWriter w;
  if (Status s = w.open(path); !s) return s;
  write_controller(c, w);
  return w.close();
}

ControllerRun run_controller(const Controller& c, size_t start, int steps) {
  ControllerRun run;
  uint32_t s = c.starts.at(start);
  WorldPose p = c.pose(s);
  run.states.push_back(s);
  run.poses.push_back(p);
  for (int k = 0; k < steps; ++k) {
    const ControllerState& row = c.states[s];
    if (row.landing < 0) break;
    const ControllerLanding& l = c.landings[static_cast<size_t>(row.landing)];
    // The landing's (left, forward) turned into the world by the heading (root_motion.h).
    const double sn = std::sin(p.heading), cs = std::cos(p.heading);
    p.x += l.dx * cs + l.dz * sn;
    p.z += -l.dx * sn + l.dz * cs;
    p.heading += l.dtheta;
    run.clips.push_back(c.clips[static_cast<size_t>(l.clip)]);
    s = row.next;
    run.states.push_back(s);
    run.poses.push_back(p);
  }
  run.goal_reached = c.states[s].clip < 0;
  return run;
}

}  // namespace styleirl
