#include "core/scenario/examples.h"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/scenario/text_file.h"

namespace styleirl {

Result<Trajectory> encode_example(const ScenarioMdp& mdp, const ScenarioExample& ex) {
  const std::string who = "example '" + ex.name + "'";
  if (ex.clips.empty()) return Error{who + ": it plays no clip"};
  Result<StateId> start = mdp.locate(ex.start, ex.start_state);
  if (!start) return Error{who + ", start: " + start.error()};
  Trajectory t;
  StateId s = *start;
  for (size_t i = 0; i < ex.clips.size(); ++i) {
    const std::string at = who + ", step " + std::to_string(i) + ": clip \"" + ex.clips[i] + "\" ";
    if (mdp.is_goal(s)) return Error{at + "comes after the goal was reached"};
    const std::optional<int> c = mdp.find_clip(ex.clips[i]);
    if (!c) {
      return Error{at + (mdp.library().find(ex.clips[i]) ? "is not among the MDP's clips"
                                                         : "is not in the motion library")};
    }
    const int a = mdp.find_action(s, *c);
    if (a < 0) {
      const LibraryClipInfo& from = mdp.clip(mdp.decode(s).clip);
      bool follows = false;
      for (int n : from.successors) follows = follows || n == mdp.library_clip(*c);
      return Error{at + "is not offered here: " +
                   (follows ? "it would collide, leave the map, need too large a warp, or lead "
                              "where no clip can go on"
                            : "it cannot follow \"" + from.name + "\" in the motion graph")};
    }
    t.steps.push_back({s, a});
    s = mdp.mdp().next(mdp.mdp().first_edge(s) + a);
  }
  // The goal is absorbing: an example that reaches it stays there, for as many steps as still
  // weigh more than 1e-4 of the first (so its feature expectations count the goal, Eq. 7).
  if (mdp.is_goal(s)) {
    const int stay = static_cast<int>(std::ceil(std::log(1e-4) / std::log(mdp.mdp().gamma())));
    for (int k = 0; k < stay; ++k) t.steps.push_back({s, 0});
  }
  return t;
}

ScenarioExample decode_trajectory(const ScenarioMdp& mdp, const Trajectory& t,
                                  const std::string& name) {
  ScenarioExample ex;
  ex.name = name;
  ex.environment = mdp.environment().name;
  if (t.steps.empty()) return ex;
  const StateId s0 = t.steps.front().state;
  const ScenarioState st = mdp.decode(s0);
  const WorldPose p = mdp.world_pose(s0);
  ex.start.clip = st.clip >= 0 ? mdp.clip(st.clip).name : "";
  if (mdp.kind() == ScenarioKind::kNavigation) {
    ex.start.direction_deg = st.scenario * 360.0 / mdp.environment().grid.direction_slots;
  } else {
    ex.start.x = p.x;
    ex.start.z = p.z;
    ex.start.heading_deg = st.heading * 360.0 / mdp.environment().grid.heading_slots;
  }
  if (mdp.kind() == ScenarioKind::kBombardment || mdp.kind() == ScenarioKind::kFloor) {
    ex.start_state.phase = st.phase;
    for (size_t k = 0; k < 2; ++k) {
      if (st.bombs[k] >= 0) ex.start_state.bombs_z[k] = mdp.bomb_position(st.bombs[k]).z;
    }
  }
  for (const Step& step : t.steps) {
    const int c = mdp.action_clip(step.state, step.action);
    if (c < 0) break;
    ex.clips.push_back(mdp.clip(c).name);
  }
  return ex;
}

EncodedExamples encode_examples(const ScenarioMdp& mdp, std::span<const ScenarioExample> examples) {
  EncodedExamples out;
  for (const ScenarioExample& ex : examples) {
    if (ex.environment != mdp.environment().name) continue;
    ++out.considered;
    Result<Trajectory> t = encode_example(mdp, ex);
    if (t) {
      out.demos.trajectories.push_back(std::move(*t));
    } else {
      out.problems.push_back(mdp.environment().name + ": " + t.error());
    }
  }
  return out;
}

namespace {

using Json = nlohmann::json;

void warn_unknown(const Json& j, const std::set<std::string>& known, const std::string& where,
                  std::vector<std::string>& warnings) {
  for (const auto& [key, value] : j.items()) {
    if (!known.count(key)) warnings.push_back(where + "unknown key \"" + key + "\" (ignored)");
  }
}

// "phase" (a whole number) and "bombs_z" ([older, newer], each a number or null).
Status read_start_state(const Json& j, const std::string& where, HazardStart& p) {
  if (j.contains("phase")) {
    if (!j["phase"].is_number_integer() || std::abs(j["phase"].get<int64_t>()) > (1 << 20)) {
      return Error{where + "start: \"phase\" must be a whole number"};
    }
    p.phase = static_cast<int>(j["phase"].get<int64_t>());
  }
  if (!j.contains("bombs_z")) return {};
  const Json& b = j["bombs_z"];
  const std::string bad =
      where + "start: \"bombs_z\" must be [older, newer], each a number or null";
  if (!b.is_array() || b.size() != 2) return Error{bad};
  for (size_t k = 0; k < 2; ++k) {
    if (b[k].is_null()) continue;
    if (!b[k].is_number() || !std::isfinite(b[k].get<double>())) return Error{bad};
    p.bombs_z[k] = b[k].get<double>();
  }
  return {};
}

Status read_start(const Json& j, const std::string& where, StartPose& p, HazardStart& h,
                  std::vector<std::string>& w) {
  if (!j.is_object()) return Error{where + "\"start\" must be an object"};
  warn_unknown(j, {"clip", "x", "z", "heading_deg", "direction_deg", "phase", "bombs_z"},
               where + "start: ", w);
  if (j.contains("clip")) {
    if (!j["clip"].is_string()) return Error{where + "start: \"clip\" must be a string"};
    p.clip = j["clip"].get<std::string>();
  }
  for (auto [key, out] :
       {std::pair{"x", &p.x}, std::pair{"z", &p.z}, std::pair{"heading_deg", &p.heading_deg},
        std::pair{"direction_deg", &p.direction_deg}}) {
    if (!j.contains(key)) continue;
    if (!j[key].is_number() || !std::isfinite(j[key].get<double>())) {
      return Error{where + "start: \"" + key + "\" must be a finite number"};
    }
    *out = j[key].get<double>();
  }
  return read_start_state(j, where, h);
}

Status read_example(const Json& j, const std::string& where, ScenarioExample& ex,
                    std::vector<std::string>& w) {
  if (!j.is_object()) return Error{where + "must be an object"};
  warn_unknown(j, {"name", "environment", "start", "clips"}, where, w);
  for (auto [key, out] : {std::pair{"name", &ex.name}, std::pair{"environment", &ex.environment}}) {
    if (!j.contains(key)) continue;
    if (!j[key].is_string()) return Error{where + "\"" + key + "\" must be a string"};
    *out = j[key].get<std::string>();
  }
  if (!j.contains("start")) return Error{where + "missing \"start\""};
  if (Status s = read_start(j["start"], where, ex.start, ex.start_state, w); !s) return s;
  if (!j.contains("clips") || !j["clips"].is_array()) {
    return Error{where + "\"clips\" must be an array of clip names"};
  }
  for (const Json& c : j["clips"]) {
    if (!c.is_string()) return Error{where + "\"clips\" must be an array of clip names"};
    ex.clips.push_back(c.get<std::string>());
  }
  if (ex.clips.empty()) return Error{where + "\"clips\" is empty"};
  return {};
}

}  // namespace

Result<ExampleSet> parse_examples(const std::string& text, const std::string& source,
                                  std::vector<std::string>* warnings) {
  const std::string prefix = source + ": ";
  Result<Json> parsed = scenario_detail::parse_json_text(text, prefix);
  if (!parsed) return Error{parsed.error()};
  Json& j = *parsed;
  if (!j.is_object()) return Error{prefix + "the top level must be an object"};
  if (!j.contains("format") || j["format"] != kExamplesFormat) {
    return Error{prefix + "\"format\" must be \"" + kExamplesFormat + "\""};
  }
  std::vector<std::string> w;
  warn_unknown(j, {"format", "style", "examples", "description"}, "", w);
  ExampleSet set;
  if (j.contains("style") && j["style"].is_string()) set.style = j["style"].get<std::string>();
  if (!j.contains("examples") || !j["examples"].is_array() || j["examples"].empty()) {
    return Error{prefix + "\"examples\" must be a non-empty array"};
  }
  for (size_t i = 0; i < j["examples"].size(); ++i) {
    ScenarioExample ex;
    ex.name = "example " + std::to_string(i);
    const std::string where = "examples[" + std::to_string(i) + "]: ";
    if (Status s = read_example(j["examples"][i], where, ex, w); !s)
      return Error{prefix + s.error()};
    set.examples.push_back(std::move(ex));
  }
  if (warnings) {
    for (const std::string& m : w) warnings->push_back(prefix + m);
  }
  return set;
}

Result<ExampleSet> load_examples(const std::string& path, std::vector<std::string>* warnings) {
  Result<std::string> text = scenario_detail::read_text_file(path, kMaxExamplesBytes,
                                                             "the 64 MiB an examples file may be");
  if (!text) return Error{text.error()};
  return parse_examples(*text, path, warnings);
}

std::string examples_to_json(const ExampleSet& set) {
  std::ostringstream out;
  out << "{\"format\": \"" << kExamplesFormat << "\", \"style\": " << Json(set.style).dump()
      << ",\n \"examples\": [";
  for (size_t i = 0; i < set.examples.size(); ++i) {
    const ScenarioExample& ex = set.examples[i];
    Json start{{"clip", ex.start.clip},
               {"x", ex.start.x},
               {"z", ex.start.z},
               {"heading_deg", ex.start.heading_deg},
               {"direction_deg", ex.start.direction_deg}};
    if (ex.start_state.phase) {
      start["phase"] = *ex.start_state.phase;
      Json bombs = Json::array();
      for (const std::optional<double>& b : ex.start_state.bombs_z) {
        bombs.push_back(b ? Json(*b) : Json(nullptr));
      }
      start["bombs_z"] = bombs;
    }
    Json e{
        {"name", ex.name}, {"environment", ex.environment}, {"start", start}, {"clips", ex.clips}};
    out << (i ? ",\n  " : "\n  ") << e.dump();
  }
  out << "]}\n";
  return out.str();
}

Status save_examples(const ExampleSet& set, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) return Error{path + ": cannot open for writing"};
  out << examples_to_json(set);
  out.close();
  if (!out) return Error{path + ": writing failed"};
  return {};
}

}  // namespace styleirl
