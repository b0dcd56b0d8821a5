// The `scenario` commands, run in-process: list the shipped environments, build one (small, to
// stay quick) and play a controller on it into a BVH file; and their errors.

#include <catch2/catch.hpp>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cli/cli.h"
#include "core/mdp/mdp_json.h"
#include "core/motion/graph/motion_library.h"
#include "core/scenario/environment_json.h"
#include "core/scenario/examples.h"
#include "tests/cli/cli_run.h"
#include "tests/core/mdp/temp_dir.h"
#include "tests/core/scenario/scenario_test_util.h"

using nlohmann::json;
using namespace styleirl;

namespace {

using Run = styleirl::testing::CliRun;

Run run(const std::vector<std::string>& args) { return styleirl::testing::run_cli(args); }

std::vector<json> lines(const std::string& text) { return styleirl::testing::json_lines(text); }

const std::string kAssets = std::string(STYLEIRL_SOURCE_DIR) + "/assets";

TEST_CASE("scenario list: one line per shipped environment, each one loads", "[scenario]") {
  const Run r = run({"scenario", "list"});
  REQUIRE(r.code == 0);
  const std::vector<json> envs = lines(r.out);
  REQUIRE(envs.size() >= 10);
  int maps = 0, navigation = 0, bombardment = 0, floor = 0;
  for (const json& e : envs) {
    const std::string file = e["file"];
    REQUIRE(std::filesystem::path(file).stem().string() == e["environment"].get<std::string>());
    std::vector<std::string> warnings;
    REQUIRE(load_environment(file, &warnings).ok());
    CHECK(warnings.empty());
    maps += e["scenario"] == "map";
    navigation += e["scenario"] == "navigation";
    bombardment += e["scenario"] == "bombardment";
    floor += e["scenario"] == "floor";
  }
  CHECK(maps == 9);
  CHECK(navigation == 1);
  CHECK(bombardment == 2);  // the paper's sequence and one dropped ahead
  CHECK(floor == 1);
}

TEST_CASE("scenario build: sizes, features and the MDP file", "[scenario]") {
  testing::TempDir dir;
  const std::string env = dir.file("small_map.json");
  REQUIRE(save_environment(testing::small_map(), env).ok());
  const Run r = run({"scenario", "build", "--environment", env, "--out", dir.file("mdp.json")});
  INFO(r.err);
  REQUIRE(r.code == 0);
  const json j = json::parse(r.out);
  CHECK(j["scenario"] == "map");
  CHECK(j["environment"] == "small_map");
  CHECK(j["states_bound"] == 20 * 16 * 16 * 16 + 1);
  CHECK(j["states"].get<int64_t>() > 1000);
  CHECK(j["states"].get<int64_t>() < j["states_bound"].get<int64_t>());
  CHECK(j["features"].size() == 8);
  CHECK(j["features"][7] == "face_obstacle");
  CHECK(j["actions_dropped"]["blocked"].get<int64_t>() > 0);
  Result<Mdp> mdp = load_mdp_json(dir.file("mdp.json"));
  REQUIRE(mdp.ok());
  CHECK(mdp->num_states() == j["states"].get<int64_t>());
  CHECK(mdp->num_edges() == j["actions"].get<int64_t>());
}

TEST_CASE("scenario build: the navigation environment as shipped", "[scenario]") {
  const Run r =
      run({"scenario", "build", "--environment", kAssets + "/environments/navigation.json"});
  REQUIRE(r.code == 0);
  const json j = json::parse(r.out);
  CHECK(j["states"] == j["states_bound"]);  // clip x 60 directions, all reachable
  CHECK(j["states"].get<int>() % 60 == 0);
  CHECK(j["features"].size() == 10);
}

TEST_CASE("scenario play: a goal-seeking controller reaches the goal, as BVH", "[scenario]") {
  testing::TempDir dir;
  const std::string env = dir.file("small_map.json");
  REQUIRE(save_environment(testing::small_map(), env).ok());
  const std::string style = dir.write(
      "goal.json",
      R"({"features": ["moving_s", "in_goal", "jump_over", "sidestep", "jump", "near_0.5m",
                       "near_1m", "face_obstacle"], "weights": [-1, 20, 0, 0, 0, -1, -0.2, 0]})");
  const Run r = run({"scenario", "play", "--environment", env, "--style-file", style, "--steps",
                     "40", "--out", dir.file("take.bvh")});
  INFO(r.err);
  REQUIRE(r.code == 0);
  const json j = json::parse(r.out);
  CHECK(j["goal_reached"] == true);
  CHECK(j["steps"].get<int>() == static_cast<int>(j["clips"].size()));
  CHECK(j["drift_m"].get<double>() < 0.1);
  const json last = j["path"].back();
  CHECK(last[1].get<double>() > 2.6);  // inside the goal's z range
  Result<Motion> take = load_motion(dir.file("take.bvh"));
  REQUIRE(take.ok());
  CHECK(take->num_frames == j["frames"].get<int>());
}

TEST_CASE("scenario commands: errors are one line naming the problem", "[scenario]") {
  testing::TempDir dir;
  Run r = run({"scenario", "build", "--environment", dir.file("none.json")});
  CHECK(r.code == 1);
  CHECK(r.err ==
        "styleirl scenario build: " + dir.file("none.json") + ": cannot open for reading\n");
  const std::string env = dir.file("small_map.json");
  REQUIRE(save_environment(testing::small_map(), env).ok());
  r = run(
      {"scenario", "play", "--environment", env, "--weights", "1,2", "--out", dir.file("t.bvh")});
  CHECK(r.code == 1);
  CHECK(r.err.find("the style has 2 weights, the scenario 8 features") != std::string::npos);
  r = run({"scenario", "build", "--environment", env, "--motions", dir.file("nowhere")});
  CHECK(r.code == 1);
  CHECK(r.err.find("--motions: ") != std::string::npos);
  const std::string bad = dir.write(
      "bad.json", R"({"format": "styleirl-environment/1", "scenario": "map", "size_m": [2, 2],
    "goal": {"min": [0, 0], "max": [1, 1]}, "obstacles": [{"min": [0.5, 0.5], "max": [1.5, 1.5]}],
    "starts": [{"x": 1.8, "z": 1.8}]})");
  r = run({"scenario", "build", "--environment", bad});
  CHECK(r.code == 1);
  CHECK(r.err == "styleirl scenario build: " + bad + ": the goal overlaps obstacle 'obstacle 0'\n");
}

}  // namespace

namespace {

TEST_CASE("learn: from stored scenario examples, and refusing those that do not replay",
          "[scenario]") {
  const std::string nav = kAssets + "/environments/navigation.json";
  const std::string examples = kAssets + "/styles/navigation_backward.examples.json";
  Run r = run({"learn", "--environment", nav, "--examples", examples, "--max-iter", "8"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  const json j = json::parse(r.out);
  CHECK(j["examples"] == 6);
  CHECK(j["feature_names"][0] == "toward");
  CHECK(j["weights"].size() == 10);

  testing::TempDir dir;
  const std::string env = dir.file("small_map.json");
  REQUIRE(save_environment(testing::small_map(), env).ok());
  r = run({"learn", "--environment", env, "--examples", examples});
  CHECK(r.code == 1);
  CHECK(r.err.find("was recorded in \"navigation\", which no --environment gives") !=
        std::string::npos);
  const std::string broken = dir.write(
      "broken.json",
      R"({"format": "styleirl-scenario-examples/1", "examples": [{"name": "e", "environment": "navigation",
          "start": {"clip": "stand_idle:0"}, "clips": ["walk:0"]}]})");
  r = run({"learn", "--environment", nav, "--examples", broken});
  CHECK(r.code == 1);
  CHECK(r.err.find("example 'e', step 0: clip \"walk:0\" is not offered here: it cannot follow "
                   "\"stand_idle:0\"") != std::string::npos);
}

// Share of backward clips and mean ground speed of a shipped style's controller from a start.
std::pair<double, double> signature(const std::string& style, int start) {
  testing::TempDir dir;
  const Run r =
      run({"scenario", "play", "--environment", kAssets + "/environments/navigation.json",
           "--style-file", kAssets + "/styles/navigation_" + style + ".style.json", "--start",
           std::to_string(start), "--steps", "20", "--out", dir.file("t.bvh")});
  INFO(r.err);
  REQUIRE(r.code == 0);
  const json j = json::parse(r.out);
  double backward = 0;
  for (const json& c : j["clips"]) {
    backward += c.get<std::string>().find("backward") != std::string::npos;
  }
  const json& path = j["path"];
  double metres = 0;
  for (size_t k = 1; k < path.size(); ++k) {
    metres += std::hypot(path[k][0].get<double>() - path[k - 1][0].get<double>(),
                         path[k][1].get<double>() - path[k - 1][1].get<double>());
  }
  return {backward / static_cast<double>(j["clips"].size()), metres / j["seconds"].get<double>()};
}

TEST_CASE("shipped navigation styles keep their signatures", "[scenario]") {
  for (int start : {0, 2, 3}) {  // desired direction ahead, behind, to the right
    INFO("start " << start);
    const auto walk = signature("walk", start), back = signature("backward", start),
               fast = signature("run", start);
    CHECK(back.first > walk.first);
    CHECK(back.first > fast.first);
    CHECK(back.first > 0.5);
    CHECK(fast.second > walk.second);
    CHECK(fast.second > back.second);
  }
}

}  // namespace

namespace {

// A shipped map style played on the small test map (no example came from it).
json play_map(const std::string& style, int start) {
  testing::TempDir dir;
  const std::string env = dir.file("small_map.json");
  REQUIRE(save_environment(testing::small_map(), env).ok());
  const Run r = run({"scenario", "play", "--environment", env, "--style-file",
                     kAssets + "/styles/map_" + style + ".style.json", "--start",
                     std::to_string(start), "--steps", "80", "--out", dir.file("t.bvh")});
  INFO(r.err);
  REQUIRE(r.code == 0);
  return json::parse(r.out);
}

TEST_CASE("shipped map styles keep their signatures on a map they were not trained on",
          "[scenario]") {
  double jumps[3] = {0, 0, 0};
  const char* styles[3] = {"normal", "playful", "watchful"};
  for (int start : {0, 1}) {
    for (int k = 0; k < 3; ++k) {
      INFO(styles[k] << " from start " << start);
      const json j = play_map(styles[k], start);
      CHECK(j["goal_reached"] == true);
      jumps[k] += j["feature_totals"][2].get<double>();
    }
  }
  CHECK(jumps[0] == 0);        // the normal style goes around
  CHECK(jumps[1] > jumps[0]);  // the playful one jumps over
  // Not yet: the learned watchful style does not face obstacles more than the normal one here
  // (its policy on this map is the normal one's); see docs/scenarios.md.
}

}  // namespace

namespace {

TEST_CASE("scenario examples: remakes examples and weights that load and replay", "[scenario]") {
  testing::TempDir dir;
  const Run r = run({"scenario", "examples", "--scenario", "navigation", "--out",
                     dir.path().string(), "--max-iter", "3"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  const std::vector<json> styles = lines(r.out);
  REQUIRE(styles.size() == 3);
  for (const json& s : styles) {
    CHECK(s["examples"] == 6);
    CHECK(s["iterations"].get<int>() <= 3);
    Result<ExampleSet> set = load_examples(s["examples_file"]);
    REQUIRE(set.ok());
    CHECK(set->style == s["style"]);
    const Run learn = run({"learn", "--environment", kAssets + "/environments/navigation.json",
                           "--examples", s["examples_file"], "--max-iter", "1"});
    CHECK(learn.code == 0);
    CHECK(std::filesystem::exists(s["style_file"].get<std::string>()));
  }
  const Run bad =
      run({"scenario", "examples", "--scenario", "floor", "--out", dir.path().string()});
  CHECK(bad.code == 1);
  CHECK(bad.err ==
        "styleirl scenario examples: --scenario must be navigation, map or bombardment, got "
        "'floor'\n");
}

}  // namespace

namespace {

std::map<std::string, json> by_style(const std::vector<json>& rows) {
  std::map<std::string, json> out;
  for (const json& r : rows) out[r["style"]] = r;
  return out;
}

TEST_CASE("scenario evaluate: shipped navigation styles and their statistics", "[scenario]") {
  const Run r = run({"scenario", "evaluate", "--shipped", "--scenario", "navigation"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  const std::vector<json> rows = lines(r.out);
  REQUIRE(rows.size() == 3);
  std::map<std::string, json> s = by_style(rows);
  for (const auto& [style, row] : s) {
    CHECK(row["scenario"] == "navigation");
    CHECK(row["environment"] == "navigation");
    CHECK(row["trained_on"] == true);
    CHECK(row["steps"].get<int>() > 0);
  }
  CHECK(s["backward"]["backward_share"].get<double>() > s["walk"]["backward_share"].get<double>());
  CHECK(s["backward"]["backward_share"].get<double>() > s["run"]["backward_share"].get<double>());
  CHECK(s["run"]["mean_speed_mps"].get<double>() > s["walk"]["mean_speed_mps"].get<double>());
  CHECK(s["walk"]["direction_error_deg"].get<double>() < 30);
}

TEST_CASE("scenario evaluate: shipped bombardment styles on a corridor they were not trained on",
          "[scenario]") {
  testing::TempDir dir;
  const std::string env = dir.file("small_corridor.json");
  REQUIRE(save_environment(testing::small_corridor(), env).ok());
  const Run r = run({"scenario", "evaluate", "--shipped", "--environment", env});
  INFO(r.err);
  REQUIRE(r.code == 0);
  std::map<std::string, json> s = by_style(lines(r.out));
  REQUIRE(s.size() == 3);
  for (const auto& [style, row] : s) {
    CHECK(row["scenario"] == "bombardment");
    CHECK(row["environment"] == "small_corridor");
    CHECK(row["trained_on"] == false);
    CHECK(row.contains("damage_count"));
  }
  const double lazy = s["procrastinating"]["moving_share"].get<double>();
  CHECK(lazy < s["relaxed"]["moving_share"].get<double>());
  CHECK(lazy < s["scared"]["moving_share"].get<double>());
  const double scared = s["scared"]["mean_bomb_distance_m"].get<double>();
  CHECK(scared > s["relaxed"]["mean_bomb_distance_m"].get<double>());
  CHECK(scared > s["procrastinating"]["mean_bomb_distance_m"].get<double>());
}

TEST_CASE("scenario evaluate: bad options are one line", "[scenario]") {
  const Run bad = run({"scenario", "evaluate", "--scenario", "maze"});
  CHECK(bad.code == 1);
  CHECK(bad.err ==
        "styleirl scenario evaluate: --scenario must be navigation, map, bombardment or floor, "
        "got 'maze'\n");
  const Run missing = run({"scenario", "evaluate", "--shipped", "--styles", "/nonexistent",
                           "--scenario", "navigation"});
  CHECK(missing.code == 1);
  CHECK(missing.err.find("/nonexistent/navigation_walk.style.json") != std::string::npos);
}

}  // namespace
