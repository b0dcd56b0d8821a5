// The styleirl-environment/1 reader: a valid file, the round trip, unknown keys warned by
// name, and every invalid input one by one with the message naming the item.

#include <catch2/catch.hpp>

#include "core/scenario/environment_json.h"
#include "tests/core/mdp/temp_dir.h"
#include "tests/core/scenario/scenario_test_util.h"

namespace styleirl {
namespace {

const char* kMap = R"({
  "format": "styleirl-environment/1", "name": "m", "scenario": "map", "size_m": [4, 3],
  "gamma": 0.9, "discretization": {"cell_m": 0.25, "heading_slots": 8},
  "clips": {"tags": ["walk", "stand"], "exclude_tags": ["run"]},
  "obstacles": [{"name": "box", "min": [1, 1], "max": [2, 1.5], "height_m": 0.3}],
  "goal": {"min": [3, 2], "max": [4, 3]},
  "starts": [{"clip": "walk:0", "x": 0.5, "z": 0.5, "heading_deg": 90}]
})";

// kMap with `from` replaced by `to` (which must occur).
std::string edited(const std::string& from, const std::string& to) {
  std::string s = kMap;
  const size_t at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}

std::string error_of(const std::string& text) {
  Result<Environment> env = parse_environment(text, "env.json");
  REQUIRE_FALSE(env.ok());
  return env.error();
}

TEST_CASE("environment: a map file reads every field", "[scenario]") {
  std::vector<std::string> warnings;
  Result<Environment> env = parse_environment(kMap, "env.json", &warnings);
  REQUIRE(env.ok());
  CHECK(warnings.empty());
  CHECK(env->kind == ScenarioKind::kMap);
  CHECK(env->size_x == 4);
  CHECK(env->size_z == 3);
  CHECK(env->gamma == 0.9);
  CHECK(env->grid.cell_m == 0.25);
  CHECK(env->grid.heading_slots == 8);
  CHECK(env->clips.tags == std::vector<std::string>{"walk", "stand"});
  CHECK(env->clips.exclude_tags == std::vector<std::string>{"run"});
  REQUIRE(env->obstacles.size() == 1);
  CHECK(env->obstacles[0].name == "box");
  CHECK(env->obstacles[0].height_m == 0.3);
  CHECK(env->goal->max_x == 4);
  REQUIRE(env->starts.size() == 1);
  CHECK(env->starts[0].heading_deg == 90);
  CHECK(env->starts[0].clip == "walk:0");
}

TEST_CASE("environment: written and read back equal", "[scenario]") {
  const Environment env = testing::small_map();
  Result<Environment> back = parse_environment(environment_to_json(env), "x.json");
  REQUIRE(back.ok());
  CHECK(environment_to_json(*back) == environment_to_json(env));
  testing::TempDir dir;
  REQUIRE(save_environment(testing::small_navigation(), dir.file("nav.json")).ok());
  Result<Environment> nav = load_environment(dir.file("nav.json"));
  REQUIRE(nav.ok());
  CHECK(nav->kind == ScenarioKind::kNavigation);
  CHECK(nav->starts[1].direction_deg == 180);
}

TEST_CASE("environment: unknown keys warn naming the key and where", "[scenario]") {
  std::vector<std::string> w;
  Result<Environment> env = parse_environment(
      edited("\"height_m\": 0.3", "\"heigth_m\": 0.3").replace(1, 0, "\"colour\": 1, "), "env.json",
      &w);
  REQUIRE(env.ok());
  REQUIRE(w.size() == 2);
  CHECK(w[0] == "env.json: obstacles[0]: unknown key \"heigth_m\" (ignored)");
  CHECK(w[1] == "env.json: unknown key \"colour\" (ignored)");
  CHECK(env->obstacles[0].height_m == 1);  // the default, since the key was misspelt
}

TEST_CASE("environment: each bad input gives one message naming the problem", "[scenario]") {
  CHECK(error_of("{").find("env.json: not valid JSON") == 0);
  CHECK(error_of("[1]") == "env.json: the top level must be an object");
  CHECK(error_of(edited("environment/1", "environment/9")) ==
        "env.json: \"format\" is \"styleirl-environment/9\", expected \"styleirl-environment/1\"");
  CHECK(error_of(edited("\"map\"", "\"maze\"")) ==
        "env.json: \"scenario\" is \"maze\", expected \"navigation\", \"map\", \"bombardment\" or "
        "\"floor\"");
  CHECK(error_of(edited("[4, 3]", "[4]")) == "env.json: \"size_m\" must be two numbers [x, z]");
  CHECK(error_of(edited("\"gamma\": 0.9", "\"gamma\": 1")) ==
        "env.json: \"gamma\" is 1, expected a number in (0, 1)");
  CHECK(error_of(edited("\"heading_slots\": 8", "\"heading_slots\": 3")) ==
        "env.json: \"heading_slots\" is 3, expected 4 to 64");
  CHECK(error_of(edited("\"max\": [2, 1.5]", "\"max\": [5, 1.5]")) ==
        "env.json: obstacle 'box': [1, 1] - [5, 1.5] is outside the map [0, 0] - [4, 3]");
  CHECK(error_of(edited("\"max\": [2, 1.5]", "\"max\": [0.5, 1.5]")) ==
        "env.json: obstacle 'box': \"max\" must be larger than \"min\" on both axes (it is empty)");
  CHECK(error_of(edited("\"height_m\": 0.3}",
                        "\"height_m\": 0.3}, {\"min\": [1.5, 1.2], "
                        "\"max\": [2.5, 2]}")) ==
        "env.json: obstacle 'obstacle 1' overlaps obstacle 'box'");
  CHECK(error_of(edited("\"min\": [3, 2]", "\"min\": [1.5, 1.2]")) ==
        "env.json: the goal overlaps obstacle 'box'");
  CHECK(error_of(edited("\"x\": 0.5, \"z\": 0.5", "\"x\": 1.5, \"z\": 0.9")) ==
        "env.json: start 0: (1.5, 0.9) is blocked by obstacle 'box' (closer than the "
        "character's radius)");
  CHECK(error_of(edited("\"x\": 0.5", "\"x\": -1")) ==
        "env.json: start 0: (-1, 0.5) is outside the map");
  CHECK(error_of(edited("\"goal\": {\"min\": [3, 2], \"max\": [4, 3]},", "")) ==
        "env.json: a map needs a \"goal\" region");
  CHECK(error_of(edited("[{\"clip\": \"walk:0\", \"x\": 0.5, \"z\": 0.5, \"heading_deg\": 90}]",
                        "[]")) == "env.json: no \"starts\": at least one start pose is needed");
  CHECK(error_of(edited("\"tags\": [\"walk\", \"stand\"]", "\"tags\": \"walk\"")) ==
        "env.json: clips: \"tags\" must be an array of strings");
}

TEST_CASE("environment: files that cannot be read", "[scenario]") {
  testing::TempDir dir;
  Result<Environment> missing = load_environment(dir.file("none.json"));
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.error() == dir.file("none.json") + ": cannot open for reading");
  Result<Environment> empty = load_environment(dir.write("empty.json", ""));
  REQUIRE_FALSE(empty.ok());
  CHECK(empty.error() == dir.file("empty.json") + ": the file is empty");
  Result<Environment> folder = load_environment(dir.path().string());
  REQUIRE_FALSE(folder.ok());
  CHECK(folder.error().find("is a directory") != std::string::npos);
}

}  // namespace
}  // namespace styleirl
