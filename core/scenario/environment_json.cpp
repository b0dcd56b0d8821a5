#include "core/scenario/environment_json.h"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/scenario/text_file.h"

namespace styleirl {

namespace {

using Json = nlohmann::json;

// Reads one JSON object's keys, remembering which were used; the rest are warned about.
class ObjectReader {
 public:
  ObjectReader(const Json& j, std::string where, std::vector<std::string>* warnings)
      : j_(j), where_(std::move(where)), warnings_(warnings) {}
  ~ObjectReader() {
    if (!warnings_) return;
    for (const auto& [key, value] : j_.items()) {
      if (!used_.count(key)) {
        warnings_->push_back(where_ + "unknown key \"" + key + "\" (ignored)");
      }
    }
  }
  const Json* find(const std::string& key) {
    used_.insert(key);
    auto it = j_.find(key);
    return it == j_.end() ? nullptr : &*it;
  }
  Status number(const std::string& key, double& out) {
    const Json* v = find(key);
    if (!v) return {};
    if (!v->is_number()) return Error{where_ + "\"" + key + "\" must be a number"};
    out = v->get<double>();
    return {};
  }
  Status integer(const std::string& key, int& out) {
    const Json* v = find(key);
    if (!v) return {};
    if (!v->is_number_integer()) return Error{where_ + "\"" + key + "\" must be a whole number"};
    const int64_t i = v->get<int64_t>();
    if (i < -(1 << 30) || i > (1 << 30)) return Error{where_ + "\"" + key + "\" is out of range"};
    out = static_cast<int>(i);
    return {};
  }
  Status string(const std::string& key, std::string& out) {
    const Json* v = find(key);
    if (!v) return {};
    if (!v->is_string()) return Error{where_ + "\"" + key + "\" must be a string"};
    out = v->get<std::string>();
    return {};
  }
  Status strings(const std::string& key, std::vector<std::string>& out) {
    const Json* v = find(key);
    if (!v) return {};
    if (!v->is_array()) return Error{where_ + "\"" + key + "\" must be an array of strings"};
    for (const Json& e : *v) {
      if (!e.is_string()) return Error{where_ + "\"" + key + "\" must be an array of strings"};
      out.push_back(e.get<std::string>());
    }
    return {};
  }
  // [a, b]
  Status pair(const std::string& key, double& a, double& b, bool required) {
    const Json* v = find(key);
    if (!v) return required ? Status(Error{where_ + "missing \"" + key + "\""}) : Status();
    if (!v->is_array() || v->size() != 2 || !(*v)[0].is_number() || !(*v)[1].is_number()) {
      return Error{where_ + "\"" + key + "\" must be two numbers [x, z]"};
    }
    a = (*v)[0].get<double>();
    b = (*v)[1].get<double>();
    return {};
  }
  const std::string& where() const { return where_; }

 private:
  const Json& j_;
  std::string where_;
  std::vector<std::string>* warnings_;
  std::set<std::string> used_;
};

Status read_box(const Json& j, const std::string& where, std::vector<std::string>* warnings,
                double& x0, double& z0, double& x1, double& z1, Obstacle* obstacle) {
  if (!j.is_object()) return Error{where + "must be an object"};
  ObjectReader r(j, where, warnings);
  if (Status s = r.pair("min", x0, z0, true); !s) return s;
  if (Status s = r.pair("max", x1, z1, true); !s) return s;
  if (obstacle) {
    if (Status s = r.string("name", obstacle->name); !s) return s;
    if (Status s = r.number("height_m", obstacle->height_m); !s) return s;
  }
  return {};
}

Status read_obstacles(const Json& list, std::vector<std::string>* w, Environment& env) {
  if (!list.is_array()) return Error{"\"obstacles\" must be an array"};
  for (size_t i = 0; i < list.size(); ++i) {
    Obstacle o;
    o.name = "obstacle " + std::to_string(i);
    const std::string where = "obstacles[" + std::to_string(i) + "]: ";
    if (Status s = read_box(list[i], where, w, o.min_x, o.min_z, o.max_x, o.max_z, &o); !s) {
      return s;
    }
    env.obstacles.push_back(o);
  }
  return {};
}

Status read_bombs(const Json& j, std::vector<std::string>* w, BombSchedule& b) {
  if (!j.is_object()) return Error{"\"bombs\" must be an object"};
  ObjectReader r(j, "bombs: ", w);
  std::string drop;
  for (Status s : {r.integer("period_steps", b.period_steps), r.integer("fuse_steps", b.fuse_steps),
                   r.number("blast_radius_m", b.blast_radius_m), r.number("cell_m", b.cell_m),
                   r.number("ahead_m", b.ahead_m), r.string("drop", drop)}) {
    if (!s) return s;
  }
  if (drop == "above" || drop.empty()) {
    b.drop = BombSchedule::Drop::kAbove;
  } else if (drop == "ahead") {
    b.drop = BombSchedule::Drop::kAhead;
  } else {
    return Error{"bombs: \"drop\" is \"" + drop + "\", expected \"above\" or \"ahead\""};
  }
  return {};
}

Status read_floor(const Json& j, std::vector<std::string>* w, FloorSchedule& f) {
  if (!j.is_object()) return Error{"\"floor\" must be an object"};
  ObjectReader r(j, "floor: ", w);
  if (Status s = r.integer("warning_steps", f.warning_steps); !s) return s;
  const Json* tiles = r.find("tiles");
  if (!tiles) return {};
  if (!tiles->is_array()) return Error{"floor: \"tiles\" must be an array"};
  for (size_t i = 0; i < tiles->size(); ++i) {
    const std::string where = "floor: tiles[" + std::to_string(i) + "]: ";
    const Json& t = (*tiles)[i];
    if (!t.is_object()) return Error{where + "must be an object"};
    ObjectReader tr(t, where, w);
    FallingTile tile;
    tile.name = "tile " + std::to_string(i);
    for (Status s : {tr.pair("min", tile.min_x, tile.min_z, true),
                     tr.pair("max", tile.max_x, tile.max_z, true), tr.string("name", tile.name)}) {
      if (!s) return s;
    }
    if (!tr.find("fall_step")) return Error{where + "missing \"fall_step\""};
    if (Status s = tr.integer("fall_step", tile.fall_step); !s) return s;
    f.tiles.push_back(tile);
  }
  return {};
}

Status read_starts(const Json& list, std::vector<std::string>* w, Environment& env) {
  if (!list.is_array()) return Error{"\"starts\" must be an array"};
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string where = "starts[" + std::to_string(i) + "]: ";
    if (!list[i].is_object()) return Error{where + "must be an object"};
    ObjectReader r(list[i], where, w);
    StartPose p;
    for (Status s :
         {r.string("clip", p.clip), r.number("x", p.x), r.number("z", p.z),
          r.number("heading_deg", p.heading_deg), r.number("direction_deg", p.direction_deg)}) {
      if (!s) return s;
    }
    env.starts.push_back(p);
  }
  return {};
}

Status read_nested(ObjectReader& top, std::vector<std::string>* w, Environment& env) {
  if (const Json* d = top.find("discretization")) {
    if (!d->is_object()) return Error{"\"discretization\" must be an object"};
    ObjectReader r(*d, "discretization: ", w);
    for (Status s :
         {r.number("cell_m", env.grid.cell_m), r.integer("heading_slots", env.grid.heading_slots),
          r.integer("direction_slots", env.grid.direction_slots)}) {
      if (!s) return s;
    }
  }
  if (const Json* c = top.find("clips")) {
    if (!c->is_object()) return Error{"\"clips\" must be an object"};
    ObjectReader r(*c, "clips: ", w);
    for (Status s : {r.strings("takes", env.clips.takes), r.strings("tags", env.clips.tags),
                     r.strings("exclude_tags", env.clips.exclude_tags)}) {
      if (!s) return s;
    }
  }
  if (const Json* o = top.find("obstacles")) {
    if (Status s = read_obstacles(*o, w, env); !s) return s;
  }
  if (const Json* g = top.find("goal")) {
    Region goal;
    if (Status s =
            read_box(*g, "goal: ", w, goal.min_x, goal.min_z, goal.max_x, goal.max_z, nullptr);
        !s) {
      return s;
    }
    env.goal = goal;
  }
  if (const Json* b = top.find("bombs")) {
    if (Status s = read_bombs(*b, w, env.bombs); !s) return s;
  }
  if (const Json* f = top.find("floor")) {
    if (Status s = read_floor(*f, w, env.floor); !s) return s;
  }
  if (const Json* s = top.find("starts")) return read_starts(*s, w, env);
  return {};
}

Status read_environment(const Json& j, std::vector<std::string>* w, Environment& env) {
  if (!j.is_object()) return Error{"the top level must be an object"};
  ObjectReader top(j, "", w);
  std::string format, kind;
  if (Status s = top.string("format", format); !s) return s;
  if (format.empty()) {
    return Error{std::string("missing \"format\" (expected \"format\": \"") + kEnvironmentFormat +
                 "\")"};
  }
  if (format != kEnvironmentFormat) {
    return Error{"\"format\" is \"" + format + "\", expected \"" + kEnvironmentFormat + "\""};
  }
  if (Status s = top.string("scenario", kind); !s) return s;
  const std::optional<ScenarioKind> k = parse_scenario_kind(kind);
  if (!k) {
    return Error{"\"scenario\" is \"" + kind +
                 "\", expected \"navigation\", \"map\", \"bombardment\" or \"floor\""};
  }
  env.kind = *k;
  for (Status s : {top.string("name", env.name), top.number("gamma", env.gamma),
                   top.number("character_radius_m", env.character_radius_m),
                   top.number("jump_clearance_m", env.jump_clearance_m)}) {
    if (!s) return s;
  }
  top.find("description");  // free text for people
  if (Status s = top.pair("size_m", env.size_x, env.size_z, env.kind != ScenarioKind::kNavigation);
      !s) {
    return s;
  }
  return read_nested(top, w, env);
}

}  // namespace

Result<Environment> parse_environment(const std::string& text, const std::string& source,
                                      std::vector<std::string>* warnings) {
  const std::string prefix = source + ": ";
  Result<Json> parsed = scenario_detail::parse_json_text(text, prefix);
  if (!parsed) return Error{parsed.error()};
  Json& j = *parsed;
  std::vector<std::string> local;
  Environment env;
  Status s = read_environment(j, &local, env);
  if (warnings) {
    for (const std::string& m : local) warnings->push_back(prefix + m);
  }
  if (!s) return Error{prefix + s.error()};
  if (env.name.empty()) env.name = std::filesystem::path(source).stem().string();
  if (Status v = env.validate(); !v) return Error{prefix + v.error()};
  return env;
}

Result<Environment> load_environment(const std::string& path, std::vector<std::string>* warnings) {
  Result<std::string> text = scenario_detail::read_text_file(
      path, kMaxEnvironmentBytes, "the 16 MiB an environment file may be");
  if (!text) return Error{text.error()};
  return parse_environment(*text, path, warnings);
}

namespace {

Json box_json(double x0, double z0, double x1, double z1) {
  return Json{{"min", {x0, z0}}, {"max", {x1, z1}}};
}

}  // namespace

std::string environment_to_json(const Environment& env) {
  Json j;
  j["format"] = kEnvironmentFormat;
  j["name"] = env.name;
  j["scenario"] = scenario_kind_name(env.kind);
  j["gamma"] = env.gamma;
  if (env.kind != ScenarioKind::kNavigation) j["size_m"] = {env.size_x, env.size_z};
  if (env.kind == ScenarioKind::kBombardment) {
    const BombSchedule& b = env.bombs;
    j["bombs"] = {{"period_steps", b.period_steps},
                  {"fuse_steps", b.fuse_steps},
                  {"blast_radius_m", b.blast_radius_m},
                  {"cell_m", b.cell_m},
                  {"drop", b.drop == BombSchedule::Drop::kAhead ? "ahead" : "above"},
                  {"ahead_m", b.ahead_m}};
  }
  if (env.kind == ScenarioKind::kFloor) {
    Json tiles = Json::array();
    for (const FallingTile& t : env.floor.tiles) {
      Json b = box_json(t.min_x, t.min_z, t.max_x, t.max_z);
      b["name"] = t.name;
      b["fall_step"] = t.fall_step;
      tiles.push_back(b);
    }
    j["floor"] = {{"warning_steps", env.floor.warning_steps}, {"tiles", tiles}};
  }
  j["discretization"] = {{"cell_m", env.grid.cell_m},
                         {"heading_slots", env.grid.heading_slots},
                         {"direction_slots", env.grid.direction_slots}};
  j["clips"] = {{"takes", env.clips.takes},
                {"tags", env.clips.tags},
                {"exclude_tags", env.clips.exclude_tags}};
  j["character_radius_m"] = env.character_radius_m;
  j["jump_clearance_m"] = env.jump_clearance_m;
  Json obstacles = Json::array();
  for (const Obstacle& o : env.obstacles) {
    Json b = box_json(o.min_x, o.min_z, o.max_x, o.max_z);
    b["name"] = o.name;
    b["height_m"] = o.height_m;
    obstacles.push_back(b);
  }
  j["obstacles"] = obstacles;
  if (env.goal)
    j["goal"] = box_json(env.goal->min_x, env.goal->min_z, env.goal->max_x, env.goal->max_z);
  Json starts = Json::array();
  for (const StartPose& s : env.starts) {
    Json p{{"clip", s.clip}};
    if (env.kind != ScenarioKind::kNavigation) {
      p["x"] = s.x;
      p["z"] = s.z;
      p["heading_deg"] = s.heading_deg;
    } else {
      p["direction_deg"] = s.direction_deg;
    }
    starts.push_back(p);
  }
  j["starts"] = starts;
  return j.dump(2) + "\n";
}

Status save_environment(const Environment& env, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) return Error{path + ": cannot open for writing"};
  out << environment_to_json(env);
  out.close();
  if (!out) return Error{path + ": writing failed"};
  return {};
}

}  // namespace styleirl
