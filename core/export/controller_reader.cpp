// Reading `styleirl-controller/1` (controller_file.h): every index a game would follow is
// checked, so a damaged or hostile file is refused with one line instead of sending a run out
// of its tables.

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/export/controller_file.h"
#include "core/scenario/environment_json.h"

namespace styleirl {

namespace {

using Json = nlohmann::json;

// An integer in [lo, hi] or an error naming where.
Result<int64_t> integer(const Json& j, int64_t lo, int64_t hi, const std::string& where) {
  if (!j.is_number_integer()) return Error{where + " must be a whole number"};
  const int64_t v = j.get<int64_t>();
  if (v < lo || v > hi) {
    return Error{where + " is " + std::to_string(v) + ", expected " + std::to_string(lo) + " to " +
                 std::to_string(hi)};
  }
  return v;
}

Status read_header(const Json& j, Controller& c) {
  if (!j.is_object()) return Error{"the top level must be an object"};
  if (!j.contains("format") || j["format"] != kControllerFormat) {
    return Error{std::string("\"format\" must be \"") + kControllerFormat + "\""};
  }
  for (const char* key : {"style", "features", "weights", "environment", "encoding", "clips",
                          "landings", "starts", "states"}) {
    if (!j.contains(key)) return Error{std::string("missing \"") + key + "\""};
  }
  try {
    c.style = j["style"].get<std::string>();
    c.features = j["features"].get<std::vector<std::string>>();
    c.weights = j["weights"].get<std::vector<double>>();
    c.clips = j["clips"].get<std::vector<std::string>>();
  } catch (const Json::exception&) {
    return Error{
        "\"style\", \"features\", \"weights\" and \"clips\" must be a string, strings, "
        "numbers and strings"};
  }
  if (c.weights.size() != c.features.size()) {
    return Error{"\"weights\" has " + std::to_string(c.weights.size()) + " numbers for " +
                 std::to_string(c.features.size()) + " features"};
  }
  if (c.clips.empty()) return Error{"\"clips\" is empty"};
  Result<Environment> env = parse_environment(j["environment"].dump(), "environment");
  if (!env) return Error{env.error()};
  c.environment = std::move(*env);
  return {};
}

Status read_encoding(const Json& e, Controller& c) {
  if (!e.is_object() || !e.contains("cells") || !e["cells"].is_array() || e["cells"].size() != 2 ||
      !e.contains("slots") || !e.contains("scenario")) {
    return Error{"\"encoding\" must be {\"scenario\", \"cells\": [x, z], \"slots\"}"};
  }
  if (e["scenario"] != scenario_kind_name(c.environment.kind)) {
    return Error{"\"encoding\": the scenario is not the environment's"};
  }
  const Environment& env = c.environment;
  const bool map = env.kind == ScenarioKind::kMap;
  const auto cells = [](double size, double cell) {
    return std::max(1, static_cast<int>(std::floor(size / cell + 1e-9)));
  };
  const int64_t want_x = map ? cells(env.size_x, env.grid.cell_m) : 1;
  const int64_t want_z = map ? cells(env.size_z, env.grid.cell_m) : 1;
  const int64_t want_slots = map ? env.grid.heading_slots : env.grid.direction_slots;
  Result<int64_t> x = integer(e["cells"][0], want_x, want_x, "\"encoding\".cells[0]");
  if (!x) return Error{x.error() + " (the environment's grid)"};
  Result<int64_t> z = integer(e["cells"][1], want_z, want_z, "\"encoding\".cells[1]");
  if (!z) return Error{z.error() + " (the environment's grid)"};
  Result<int64_t> s = integer(e["slots"], want_slots, want_slots, "\"encoding\".slots");
  if (!s) return Error{s.error() + " (the environment's slots)"};
  c.cells_x = static_cast<int>(*x);
  c.cells_z = static_cast<int>(*z);
  c.slot_count = static_cast<int>(*s);
  return {};
}

Status read_landings(const Json& j, Controller& c) {
  if (!j.is_array()) return Error{"\"landings\" must be an array"};
  const int64_t num_clips = static_cast<int64_t>(c.clips.size());
  for (size_t i = 0; i < j.size(); ++i) {
    const std::string where = "landing " + std::to_string(i);
    const Json& l = j[i];
    if (!l.is_array() || l.size() != 4) return Error{where + " must be [clip, dx, dz, dtheta]"};
    Result<int64_t> clip = integer(l[0], 0, num_clips - 1, where + ": the clip");
    if (!clip) return Error{clip.error()};
    ControllerLanding out{static_cast<int>(*clip), 0, 0, 0};
    double* fields[] = {&out.dx, &out.dz, &out.dtheta};
    for (int k = 0; k < 3; ++k) {
      if (!l[k + 1].is_number() || !std::isfinite(l[k + 1].get<double>())) {
        return Error{where + ": dx, dz and dtheta must be finite numbers"};
      }
      *fields[k] = l[k + 1].get<double>();
    }
    c.landings.push_back(out);
  }
  return {};
}

// One state row; its description must fit the encoding.
Result<ControllerState> read_state(const Json& r, const Controller& c, int64_t num_states,
                                   const std::string& where) {
  if (!r.is_array() || r.size() != 7) {
    return Error{where + " must be [clip, cell_x, cell_z, heading, scenario, landing, next]"};
  }
  const bool map = c.environment.kind == ScenarioKind::kMap;
  const int64_t nc = static_cast<int64_t>(c.clips.size());
  const int64_t bounds[7][2] = {{map ? -1 : 0, nc - 1},
                                {0, c.cells_x - 1},
                                {0, c.cells_z - 1},
                                {0, map ? c.slot_count - 1 : 0},
                                {0, map ? 1 : c.slot_count - 1},
                                {-1, static_cast<int64_t>(c.landings.size()) - 1},
                                {0, num_states - 1}};
  const char* names[7] = {"clip", "cell_x", "cell_z", "heading", "scenario", "landing", "next"};
  int64_t v[7];
  for (int k = 0; k < 7; ++k) {
    Result<int64_t> x = integer(r[k], bounds[k][0], bounds[k][1], where + ": " + names[k]);
    if (!x) return Error{x.error()};
    v[k] = *x;
  }
  const ControllerState s{static_cast<int>(v[0]),     static_cast<int>(v[1]),
                          static_cast<int>(v[2]),     static_cast<int>(v[3]),
                          static_cast<int>(v[4]),     static_cast<int>(v[5]),
                          static_cast<uint32_t>(v[6])};
  if (map && (s.clip < 0) != (s.scenario == 1)) {
    return Error{where + ": the goal state has clip -1 and scenario 1, and only it"};
  }
  if (s.landing < 0 && !(map && s.clip < 0)) {
    return Error{where + ": only the goal may have no landing"};
  }
  return s;
}

Status read_states(const Json& j, const Json& starts, Controller& c) {
  if (!j.is_array() || j.empty()) return Error{"\"states\" must be a non-empty array"};
  if (j.size() > std::numeric_limits<uint32_t>::max()) return Error{"too many states"};
  const int64_t n = static_cast<int64_t>(j.size());
  c.states.reserve(j.size());
  for (int64_t i = 0; i < n; ++i) {
    const std::string where = "state " + std::to_string(i);
    Result<ControllerState> s = read_state(j[static_cast<size_t>(i)], c, n, where);
    if (!s) return Error{s.error()};
    if (!c.states.empty() && c.key(*s) <= c.key(c.states.back())) {
      return Error{where + ": the states are not in increasing key order"};
    }
    c.states.push_back(*s);
  }
  if (!starts.is_array() || starts.empty()) return Error{"\"starts\" must be a non-empty array"};
  for (size_t i = 0; i < starts.size(); ++i) {
    Result<int64_t> s = integer(starts[i], 0, n - 1, "start " + std::to_string(i));
    if (!s) return Error{s.error()};
    c.starts.push_back(static_cast<uint32_t>(*s));
  }
  return {};
}

}  // namespace

Result<Controller> parse_controller(const std::string& text, const std::string& source) {
  const std::string prefix = source + ": ";
  Json j;
  try {
    j = Json::parse(text);
  } catch (const Json::parse_error& e) {
    return Error{prefix + "not valid JSON: " + e.what()};
  }
  Controller c;
  Status s = read_header(j, c);
  if (s) s = read_encoding(j["encoding"], c);
  if (s) s = read_landings(j["landings"], c);
  if (s) s = read_states(j["states"], j["starts"], c);
  if (!s) return Error{prefix + s.error()};
  return c;
}

Result<Controller> load_controller(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return Error{path + ": cannot open for reading"};
  const std::streamoff size = in.tellg();
  if (size < 0) return Error{path + ": cannot be read (a folder?)"};
  if (static_cast<uint64_t>(size) > kMaxControllerBytes) {
    return Error{path + ": larger than the 1 GiB a controller file may be"};
  }
  in.seekg(0);
  std::string text(static_cast<size_t>(size), '\0');
  if (!in.read(text.data(), size)) return Error{path + ": cannot be read"};
  return parse_controller(text, path);
}

}  // namespace styleirl
