// The bombardment's and the floor's keys in styleirl-environment/1: a file reads every field,
// round-trips, warns on unknown keys, and each bad value is one message naming it.

#include <catch2/catch.hpp>

#include "core/scenario/environment_json.h"

namespace styleirl {
namespace {

const char* kCorridor = R"({
  "format": "styleirl-environment/1", "name": "c", "scenario": "bombardment",
  "size_m": [1.6, 6], "discretization": {"cell_m": 0.2, "heading_slots": 8},
  "bombs": {"period_steps": 4, "fuse_steps": 7, "blast_radius_m": 1.5, "cell_m": 0.4,
            "drop": "ahead", "ahead_m": 1.0},
  "starts": [{"clip": "stand_idle:0", "x": 0.8, "z": 3, "heading_deg": 0}]
})";

const char* kFloor = R"({
  "format": "styleirl-environment/1", "name": "f", "scenario": "floor", "size_m": [2, 2],
  "floor": {"warning_steps": 4, "tiles": [
    {"name": "west", "min": [0, 0], "max": [1, 2], "fall_step": 5},
    {"min": [1, 0], "max": [2, 1], "fall_step": 9}]},
  "starts": [{"x": 1.5, "z": 1.5, "heading_deg": 0}]
})";

std::string edited(const char* text, const std::string& from, const std::string& to) {
  std::string s = text;
  const size_t at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}

std::string error_of(const std::string& text) {
  Result<Environment> env = parse_environment(text, "env.json");
  REQUIRE_FALSE(env.ok());
  return env.error();
}

TEST_CASE("environment: a corridor and a floor read every field and round-trip", "[scenario]") {
  std::vector<std::string> warnings;
  Result<Environment> c = parse_environment(kCorridor, "c.json", &warnings);
  REQUIRE(c.ok());
  CHECK(warnings.empty());
  CHECK(c->kind == ScenarioKind::kBombardment);
  CHECK(c->bombs.period_steps == 4);
  CHECK(c->bombs.fuse_steps == 7);
  CHECK(c->bombs.blast_radius_m == 1.5);
  CHECK(c->bombs.cell_m == 0.4);
  CHECK(c->bombs.drop == BombSchedule::Drop::kAhead);
  CHECK(c->bombs.ahead_m == 1.0);
  Result<Environment> f = parse_environment(kFloor, "f.json", &warnings);
  REQUIRE(f.ok());
  CHECK(warnings.empty());
  REQUIRE(f->floor.tiles.size() == 2);
  CHECK(f->floor.warning_steps == 4);
  CHECK(f->floor.tiles[0].name == "west");
  CHECK(f->floor.tiles[1].name == "tile 1");
  CHECK(f->floor.tiles[1].fall_step == 9);
  for (const Environment& env : {*c, *f}) {
    Result<Environment> back = parse_environment(environment_to_json(env), "back.json");
    REQUIRE(back.ok());
    CHECK(environment_to_json(*back) == environment_to_json(env));
  }
}

TEST_CASE("environment: unknown corridor and floor keys warn by name", "[scenario]") {
  std::vector<std::string> warnings;
  REQUIRE(
      parse_environment(edited(kCorridor, "\"fuse_steps\"", "\"fuse_step\""), "e.json", &warnings)
          .ok());
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0] == "e.json: bombs: unknown key \"fuse_step\" (ignored)");
  warnings.clear();
  REQUIRE(parse_environment(edited(kFloor, "\"name\": \"west\"", "\"nmae\": \"west\""), "e.json",
                            &warnings)
              .ok());
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0] == "e.json: floor: tiles[0]: unknown key \"nmae\" (ignored)");
}

TEST_CASE("environment: each bad corridor or floor value is one message naming it", "[scenario]") {
  CHECK(error_of(edited(kCorridor, "\"fuse_steps\": 7", "\"fuse_steps\": 9")) ==
        "env.json: bombs: \"fuse_steps\" is 9, expected more than \"period_steps\" and at most "
        "twice it (at most two bombs live)");
  CHECK(error_of(edited(kCorridor, "\"fuse_steps\": 7", "\"fuse_steps\": 4")) ==
        "env.json: bombs: \"fuse_steps\" is 4, expected more than \"period_steps\" and at most "
        "twice it (at most two bombs live)");
  CHECK(error_of(edited(kCorridor, "\"period_steps\": 4", "\"period_steps\": 0")) ==
        "env.json: bombs: \"period_steps\" is 0, expected 1 to 20");
  CHECK(error_of(edited(kCorridor, "\"blast_radius_m\": 1.5", "\"blast_radius_m\": 0")) ==
        "env.json: bombs: \"blast_radius_m\" is 0, expected more than 0 and at most 10 metres");
  CHECK(error_of(edited(kCorridor, "\"cell_m\": 0.4", "\"cell_m\": 0.1")) ==
        "env.json: bombs: \"cell_m\" is 0.1, expected the grid's cell (0.2 m) to 5 metres");
  CHECK(error_of(edited(kCorridor, "\"drop\": \"ahead\"", "\"drop\": \"below\"")) ==
        "env.json: bombs: \"drop\" is \"below\", expected \"above\" or \"ahead\"");
  CHECK(error_of(edited(kCorridor, "\"ahead_m\": 1.0", "\"ahead_m\": -1")) ==
        "env.json: bombs: \"ahead_m\" is -1, expected 0 to 10 metres");
  CHECK(error_of(edited(kCorridor, "\"bombs\": {", "\"bombs\": 3, \"x\": {")) ==
        "env.json: \"bombs\" must be an object");
  CHECK(error_of(edited(kCorridor, "\"size_m\": [1.6, 6],", "")) == "env.json: missing \"size_m\"");
  CHECK(error_of(edited(kCorridor, "\"x\": 0.8", "\"x\": 2")) ==
        "env.json: start 0: (2, 3) is outside the map");
  CHECK(error_of(edited(kFloor, "\"fall_step\": 5", "\"fall_step\": 0")) ==
        "env.json: tile 'west': \"fall_step\" is 0, expected 1 to 200");
  CHECK(error_of(edited(kFloor, ", \"fall_step\": 9", "")) ==
        "env.json: floor: tiles[1]: missing \"fall_step\"");
  CHECK(error_of(edited(kFloor, "\"min\": [1, 0]", "\"min\": [0.5, 0]")) ==
        "env.json: tile 'tile 1' overlaps tile 'west'");
  CHECK(error_of(edited(kFloor, "\"max\": [2, 1]", "\"max\": [3, 1]")) ==
        "env.json: tile 'tile 1': [1, 0] - [3, 1] is outside the map [0, 0] - [2, 2]");
  CHECK(error_of(edited(kFloor, "\"warning_steps\": 4", "\"warning_steps\": 0")) ==
        "env.json: floor: \"warning_steps\" is 0, expected 1 to 50");
  CHECK(error_of(edited(kFloor, "\"fall_step\": 5", "\"fall_step\": 2.5")) ==
        "env.json: floor: tiles[0]: \"fall_step\" must be a whole number");
  const std::string no_tiles = R"({"format": "styleirl-environment/1", "scenario": "floor",
    "size_m": [2, 2], "starts": [{"x": 1, "z": 1}]})";
  CHECK(error_of(no_tiles) == "env.json: floor: no \"tiles\": at least one falling tile is needed");
}

}  // namespace
}  // namespace styleirl
