// `styleirl project info` and `project check` on projects the tests write: what info reports
// (replaying examples, styles' weights), and every kind of invalid item check refuses, one by
// one, with a message naming it.

#include <catch2/catch.hpp>

#include <algorithm>
#include <functional>

#include "tests/cli/cli_run.h"
#include "tests/cli/project_fixture.h"

using nlohmann::json;
using namespace styleirl;

namespace {

using styleirl::testing::CliRun;
using styleirl::testing::run_cli;

// check's one-line refusal of a project changed by edit.
std::string refusal(const std::function<void(json&)>& edit) {
  testing::TempDir dir;
  json p = testing::project_json();
  edit(p);
  const CliRun r = run_cli({"project", "check", testing::write_project(dir, p)});
  CHECK(r.code == 1);
  CHECK(r.out.empty());
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  return r.err;
}

TEST_CASE("project info: environments, replaying examples and styles", "[project]") {
  testing::TempDir dir;
  const CliRun r =
      run_cli({"project", "info", testing::write_project(dir, testing::project_json())});
  INFO(r.err);
  REQUIRE(r.code == 0);
  const std::vector<json> lines = testing::json_lines(r.out);
  REQUIRE(lines.size() == 1);
  const json& j = lines[0];
  CHECK(j["environments"] == json({"small_map"}));
  REQUIRE(j["examples"].size() == 2);
  for (const json& e : j["examples"]) {
    CHECK(e["environment"] == "small_map");
    CHECK(e["replays"] == true);
    CHECK(e["steps"].get<int>() > 3);
    CHECK_FALSE(e.contains("problem"));
  }
  CHECK(j["examples"][0]["name"] == "to the goal 0");
  REQUIRE(j["styles"].size() == 1);
  CHECK(j["styles"][0]["name"] == "goal");
  CHECK(j["styles"][0]["scenario"] == "map");
  CHECK(j["styles"][0]["weights"].get<std::vector<double>>() == testing::goal_weights());
  CHECK(j["problems"].empty());
  CHECK(j["warnings"].empty());
}

TEST_CASE("project info and check: an example that no longer replays", "[project]") {
  testing::TempDir dir;
  json p = testing::project_json();
  // A pillar where example 0 walks round the crate: its recorded clips now collide there;
  // example 1 takes another way.
  p["environments"][0]["obstacles"].push_back(
      {{"name", "new crate"}, {"min", {0.35, 0.9}}, {"max", {0.75, 1.3}}, {"height_m", 2.0}});
  const std::string path = testing::write_project(dir, p);
  const CliRun info = run_cli({"project", "info", path});
  INFO(info.err << info.out);
  REQUIRE(info.code == 0);
  const json j = json::parse(info.out);
  CHECK(j["examples"][0]["replays"] == false);
  CHECK(j["examples"][1]["replays"] == true);
  REQUIRE(j["examples"][0]["problem"].is_string());
  const std::string problem = j["examples"][0]["problem"];
  CHECK_THAT(problem, Catch::StartsWith("small_map: example 'to the goal 0', step"));
  CHECK(j["problems"] == json({problem}));
  const CliRun check = run_cli({"project", "check", path});
  CHECK(check.code == 1);
  CHECK(check.err == "styleirl project check: " + path + ": " + problem + "\n");
}

TEST_CASE("project check: a valid project", "[project]") {
  testing::TempDir dir;
  const CliRun r =
      run_cli({"project", "check", testing::write_project(dir, testing::project_json())});
  INFO(r.err);
  REQUIRE(r.code == 0);
  const json j = json::parse(r.out);
  CHECK(j["valid"] == true);
  CHECK(j["environments"] == 1);
  CHECK(j["examples"] == 2);
  CHECK(j["styles"] == 1);
}

// The bundled demo holds every scenario kind (map, navigation, bombardment, floor): each
// environment is built and each example replayed, and the styles are checked per kind.
TEST_CASE("project check: the bundled demo project, every scenario kind", "[project]") {
  const CliRun r = run_cli(
      {"project", "check", std::string(STYLEIRL_SOURCE_DIR) + "/assets/projects/demo.styleirl"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  const json j = json::parse(r.out);
  CHECK(j["valid"] == true);
  CHECK(j["environments"] == 13);
  CHECK(j["styles"] == 9);
}

TEST_CASE("project check: each invalid item is refused, naming it", "[project]") {
  using Catch::Contains;
  CHECK_THAT(refusal([](json& p) { p["environments"][0]["discretization"]["heading_slots"] = 3; }),
             Contains("environment 'small_map': \"heading_slots\" is 3, expected 4 to 64"));
  CHECK_THAT(refusal([](json& p) { p["environments"][0]["starts"][0]["clip"] = "moonwalk:0"; }),
             Contains("environment 'small_map': "));
  CHECK_THAT(refusal([](json& p) { p["examples"][0]["environment"] = "Atlantis"; }),
             Contains("example 'to the goal 0': its environment 'Atlantis' is not in the project"));
  CHECK_THAT(refusal([](json& p) { p["examples"][1]["clips"][1] = "moonwalk:0"; }),
             Contains("example 'to the goal 1', step 1: clip \"moonwalk:0\" is not in the motion "
                      "library"));
  CHECK_THAT(refusal([](json& p) { p["examples"][0].erase("start"); }),
             Contains("example 'to the goal 0': missing \"start\""));
  CHECK_THAT(refusal([](json& p) { p["examples"][0]["style"] = 3; }),
             Contains("example 'to the goal 0': \"style\" must be a string"));
  CHECK_THAT(refusal([](json& p) { p["styles"][0]["scenario"] = "maze"; }),
             Contains("style 'goal': \"scenario\" must be \"navigation\" or \"map\""));
  CHECK_THAT(refusal([](json& p) {
               p["styles"][0]["weights"] = {1, "x"};
             }),
             Contains("style 'goal': \"weights\" must be a non-empty array of finite numbers"));
  CHECK_THAT(refusal([](json& p) { p["styles"][0]["weights"] = {0, 0, 0, 0, 0, 0, 0, 0}; }),
             Contains("style 'goal': \"weights\" are all zero"));
  CHECK_THAT(refusal([](json& p) {
               p["styles"][0].erase("features");
               p["styles"][0]["weights"] = {1, 2, 3};
             }),
             Contains("style 'goal': 3 weights, but the map scenario has 8 features (moving_s"));
  CHECK_THAT(refusal([](json& p) { p["styles"][0]["features"][0] = "speed"; }),
             Contains("style 'goal': its features are (speed, in_goal"));
  CHECK_THAT(refusal([](json& p) { p["styles"][0]["priority"] = {"glee"}; }),
             Contains("style 'goal': \"priority\" names \"glee\", not a feature"));
  CHECK_THAT(refusal([](json& p) { p["styles"][0]["examples"] = {"lost"}; }),
             Contains("style 'goal': it was learned from example 'lost', not in the project"));
  CHECK_THAT(refusal([](json& p) { p["motion_library"]["path"] = "/nonexistent/motions"; }),
             Contains("motion library /nonexistent/motions"));
  CHECK_THAT(refusal([](json& p) { p["format"] = "styleirl-project/2"; }),
             Contains("written by a newer StyleIRL"));
}

TEST_CASE("project check: a file that is not a project, and bad usage", "[project]") {
  testing::TempDir dir;
  const std::string broken = dir.write("broken.styleirl", "{\"format\": ");
  CliRun r = run_cli({"project", "check", broken});
  CHECK(r.code == 1);
  CHECK_THAT(r.err, Catch::StartsWith("styleirl project check: " + broken + ": not valid JSON"));
  r = run_cli({"project", "info", dir.file("missing.styleirl")});
  CHECK(r.code == 1);
  CHECK_THAT(r.err, Catch::Contains("missing.styleirl: cannot be read"));
  r = run_cli({"project", "check"});
  CHECK(r.code == 2);
  CHECK(r.err == "styleirl project check: name the project file\n");
  r = run_cli({"project", "info", broken, broken});
  CHECK(r.code == 2);
  r = run_cli({"project", "info", "--verbose"});
  CHECK(r.code == 2);
}

}  // namespace
