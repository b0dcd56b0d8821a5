// The `export` and `controller run` commands on a project the tests write: each file read back
// and held against what it came from (the weights against the project's style and the MDP's
// features; the controller, run from every start, against the solver's own rollout; the motion
// against the baked ClipPath), and their errors.

#include <catch2/catch.hpp>

#include <cmath>

#include "core/export/controller_file.h"
#include "core/export/style_weights.h"
#include "core/motion/io/motion_import.h"
#include "tests/cli/cli_run.h"
#include "tests/cli/project_fixture.h"

using nlohmann::json;
using namespace styleirl;

namespace {

using styleirl::testing::CliRun;
using styleirl::testing::run_cli;

TEST_CASE("export weights: features with formulas, weights, priority, gamma, sources", "[export]") {
  testing::TempDir dir;
  const std::string project = testing::write_project(dir, testing::project_json());
  const std::string file = dir.file("goal.weights.json");
  const CliRun r =
      run_cli({"export", "weights", "--project", project, "--style", "goal", "--out", file});
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(json::parse(r.out)["out"] == file);
  Result<StyleWeights> w = parse_style_weights(testing::read_file(file), file);
  INFO((w ? "" : w.error()));
  REQUIRE(w.ok());
  const ScenarioMdp& m = *testing::small_map_mdp();
  CHECK(w->style == "goal");
  CHECK(w->scenario == ScenarioKind::kMap);
  REQUIRE(w->features.size() == m.features().size());
  for (size_t k = 0; k < w->features.size(); ++k) {
    CHECK(w->features[k].name == m.features()[k].name);
    CHECK(w->features[k].formula == m.features()[k].formula);
    CHECK_FALSE(w->features[k].formula.empty());
  }
  CHECK(w->weights == testing::goal_weights());
  CHECK(w->priority == std::vector<std::string>{"in_goal", "moving_s", "jump_over", "sidestep",
                                                "jump", "near_0.5m", "near_1m", "face_obstacle"});
  CHECK(w->gamma == m.environment().gamma);
  CHECK(w->environments == std::vector<std::string>{"small_map"});
  CHECK(w->examples == std::vector<std::string>{"to the goal 0", "to the goal 1"});
  // A file that says otherwise is refused.
  json j = json::parse(testing::read_file(file));
  j["priority"].erase(0);
  CHECK_THAT(parse_style_weights(j.dump(), "w.json").error(),
             Catch::Contains("\"priority\" must name every feature once"));
}

TEST_CASE("export weights: where the style came from, as the studio's learner writes it",
          "[export]") {
  testing::TempDir dir;
  json p = testing::project_json();
  p["styles"][0].erase("trained_on");
  p["styles"][0].erase("examples");
  p["styles"][0]["learned_from"] = {
      {"algorithm", "convex"}, {"environments", {"small_map"}}, {"examples", {"to the goal 1"}}};
  const std::string file = dir.file("w.json");
  const CliRun r = run_cli({"export", "weights", "--project", testing::write_project(dir, p),
                            "--style", "goal", "--out", file});
  INFO(r.err);
  REQUIRE(r.code == 0);
  Result<StyleWeights> w = parse_style_weights(testing::read_file(file), file);
  REQUIRE(w.ok());
  CHECK(w->environments == std::vector<std::string>{"small_map"});
  CHECK(w->examples == std::vector<std::string>{"to the goal 1"});
  p["styles"][0]["learned_from"] = 3;
  const CliRun bad = run_cli({"project", "check", testing::write_project(dir, p, "bad.styleirl")});
  CHECK(bad.code == 1);
  CHECK_THAT(bad.err, Catch::Contains("style 'goal': \"learned_from\" must be an object"));
}

TEST_CASE("export controller: the file alone replays the solver's path from every start",
          "[export]") {
  testing::TempDir dir;
  const std::string project = testing::write_project(dir, testing::project_json());
  const std::string file = dir.file("goal.controller.json");
  const CliRun r =
      run_cli({"export", "controller", "--project", project, "--style", "goal", "--out", file});
  INFO(r.err);
  REQUIRE(r.code == 0);
  const ScenarioMdp& m = *testing::small_map_mdp();
  CHECK(json::parse(r.out)["states"] == m.mdp().num_states());
  Result<Controller> c = load_controller(file);
  INFO((c ? "" : c.error()));
  REQUIRE(c.ok());
  CHECK(c->environment.name == "small_map");
  REQUIRE(c->clips.size() == static_cast<size_t>(m.num_clips()));
  for (int k = 0; k < m.num_clips(); ++k) CHECK(c->clips[k] == m.clip(k).name);
  Result<Solution> s = solve(m.mdp(), testing::goal_weights());
  REQUIRE(s.ok());
  REQUIRE(c->starts.size() == m.mdp().start_states().size());
  for (size_t k = 0; k < c->starts.size(); ++k) {
    const Trajectory t = record_policy(m.mdp(), s->policy, m.mdp().start_states()[k], 40);
    const std::vector<WorldPose> poses = m.poses(t);
    const ControllerRun run = run_controller(*c, k, 40);
    CHECK(run.goal_reached);
    REQUIRE(run.poses.size() == poses.size());
    for (size_t i = 0; i < poses.size(); ++i) {
      CHECK(run.states[i] == t.steps[i].state);
      CHECK(std::abs(run.poses[i].x - poses[i].x) < 1e-9);
      CHECK(std::abs(run.poses[i].z - poses[i].z) < 1e-9);
      CHECK(std::abs(run.poses[i].heading - poses[i].heading) < 1e-9);
      if (i + 1 < poses.size()) {
        CHECK(run.clips[i] == m.clip(m.action_clip(t.steps[i].state, t.steps[i].action)).name);
      }
    }
    // A game finds the start's row from the state's description alone.
    const ScenarioState d = m.decode(m.mdp().start_states()[k]);
    CHECK(c->find({d.clip, d.cell_x, d.cell_z, d.heading, d.scenario, 0, 0}) == c->starts[k]);
  }
  // `controller run` prints the same path as `scenario play` does for these weights.
  const std::string env = dir.file("small_map.json");
  REQUIRE(save_environment(testing::small_map(), env).ok());
  const CliRun ran = run_cli({"controller", "run", "--controller", file, "--start", "1"});
  const CliRun played =
      run_cli({"scenario", "play", "--environment", env, "--weights", "-1,20,0,0,0,-1,-0.2,0",
               "--start", "1", "--out", dir.file("take.bvh")});
  INFO(ran.err << played.err);
  REQUIRE(ran.code == 0);
  REQUIRE(played.code == 0);
  CHECK(json::parse(ran.out)["path"] == json::parse(played.out)["path"]);
  CHECK(json::parse(ran.out)["clips"] == json::parse(played.out)["clips"]);
}

TEST_CASE("controller files: each damaged part is refused, naming it", "[export]") {
  const ScenarioMdp& m = *testing::small_map_mdp();
  Result<Solution> s = solve(m.mdp(), testing::goal_weights());
  REQUIRE(s.ok());
  const json good =
      json::parse(controller_to_json(make_controller(m, s->policy, testing::goal_weights(), "g")));
  REQUIRE(parse_controller(good.dump(), "c.json").ok());
  const auto refused = [&](const std::function<void(json&)>& edit) {
    json j = good;
    edit(j);
    Result<Controller> c = parse_controller(j.dump(), "c.json");
    REQUIRE_FALSE(c.ok());
    return c.error();
  };
  using Catch::Contains;
  const int64_t n = m.mdp().num_states();
  CHECK_THAT(refused([](json& j) { j["format"] = "styleirl-controller/2"; }),
             Contains("c.json: \"format\" must be \"styleirl-controller/1\""));
  CHECK_THAT(refused([](json& j) { j.erase("states"); }), Contains("missing \"states\""));
  CHECK_THAT(refused([&](json& j) { j["states"][3][6] = n; }),
             Contains("state 3: next is " + std::to_string(n)));
  CHECK_THAT(refused([&](json& j) { j["states"][2][5] = j["landings"].size(); }),
             Contains("state 2: landing is"));
  CHECK_THAT(refused([](json& j) { j["states"][1][0] = 999; }), Contains("state 1: clip is 999"));
  CHECK_THAT(refused([](json& j) { std::swap(j["states"][4], j["states"][5]); }),
             Contains("state 5: the states are not in increasing key order"));
  CHECK_THAT(refused([](json& j) { j["states"][0][5] = -1; }),
             Contains("state 0: only the goal may have no landing"));
  CHECK_THAT(refused([](json& j) { j["landings"][0][0] = -2; }), Contains("landing 0: the clip"));
  CHECK_THAT(refused([](json& j) { j["landings"][0][1] = "x"; }),
             Contains("landing 0: dx, dz and dtheta must be finite numbers"));
  CHECK_THAT(refused([&](json& j) { j["starts"][0] = n + 5; }), Contains("start 0 is"));
  CHECK_THAT(refused([](json& j) { j["encoding"]["cells"][0] = 3; }),
             Contains("\"encoding\".cells[0] is 3"));
  CHECK_THAT(refused([](json& j) { j["environment"]["gamma"] = 2; }), Contains("environment: "));
  CHECK_THAT(refused([](json& j) { j["weights"].erase(0); }),
             Contains("\"weights\" has 7 numbers for 8 features"));
  CHECK_THAT(parse_controller("{\"format\": ", "c.json").error(), Contains("not valid JSON"));
  CHECK_THAT(load_controller("/nonexistent/c.json").error(), Contains("cannot open"));
}

TEST_CASE("export motion: BVH, glTF and GLB read back as the baked take", "[export]") {
  testing::TempDir dir;
  const std::string project = testing::write_project(dir, testing::project_json());
  std::vector<Motion> takes;
  for (const char* name : {"take.bvh", "take.gltf", "take.glb"}) {
    const std::string file = dir.file(name);
    const CliRun r = run_cli({"export", "motion", "--project", project, "--style", "goal",
                              "--start", "1", "--out", file});
    INFO(r.err);
    REQUIRE(r.code == 0);
    const json j = json::parse(r.out);
    Result<Motion> back = load_motion(file);
    INFO((back ? "" : back.error()));
    REQUIRE(back.ok());
    CHECK(back->num_frames == j["frames"].get<int>());
    CHECK(std::abs(back->seconds() - j["seconds"].get<double>()) < 1e-6);
    takes.push_back(std::move(*back));
  }
  // The same root path in every format (BVH rounds to 4 decimals, glTF stores floats).
  for (size_t k = 1; k < takes.size(); ++k) {
    REQUIRE(takes[k].num_frames == takes[0].num_frames);
    double worst = 0;
    for (int f = 0; f < takes[0].num_frames; ++f) {
      worst =
          std::max(worst, (takes[k].root_translations[f] - takes[0].root_translations[f]).norm());
    }
    CHECK(worst < 1e-3);
  }
  // The end reaches the goal region of the small map (z 2.6 to 3.2).
  CHECK(takes[0].root_translations.back().z() > 2.4);
}

TEST_CASE("export commands: errors name the option or the item", "[export]") {
  testing::TempDir dir;
  const std::string project = testing::write_project(dir, testing::project_json());
  using Catch::Contains;
  CliRun r = run_cli(
      {"export", "weights", "--project", project, "--style", "glee", "--out", dir.file("w.json")});
  CHECK(r.code == 1);
  CHECK_THAT(r.err, Contains("the project has no style called 'glee' (it has: goal)"));
  r = run_cli({"export", "controller", "--project", project, "--style", "goal", "--environment",
               "Nowhere", "--out", dir.file("c.json")});
  CHECK(r.code == 1);
  CHECK_THAT(r.err, Contains("no environment called 'Nowhere' (the project has: small_map)"));
  r = run_cli({"export", "controller", "--project", project, "--style", "goal"});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains("--out"));
  r = run_cli(
      {"export", "motion", "--project", project, "--style", "goal", "--out", dir.file("take.mp4")});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains("--out: name a .bvh, .gltf or .glb file"));
  r = run_cli({"export", "weights", "--project", project, "--style", "goal", "--out",
               "/nonexistent/dir/w.json"});
  CHECK(r.code == 1);
  CHECK_THAT(r.err, Contains("/nonexistent/dir/w.json: cannot open for writing"));
  r = run_cli({"controller", "run", "--controller", dir.file("missing.json")});
  CHECK(r.code == 1);
  r = run_cli({"controller", "run"});
  CHECK(r.code == 2);
}

}  // namespace

namespace {

TEST_CASE("bench blend: a sweep of warm re-solves, one JSON line", "[export]") {
  testing::TempDir dir;
  const std::string env = dir.file("small_map.json");
  REQUIRE(save_environment(testing::small_map(), env).ok());
  const std::string a = dir.write("a.json", R"({"weights": [-1, 20, 0, 0, 0, -1, -0.2, 0]})");
  const std::string b = dir.write("b.json", R"({"weights": [-1, 20, 2, 0, 1, 0, 0, 0]})");
  CliRun r =
      run_cli({"bench", "blend", "--environment", env, "--styles", a + "," + b, "--sweep", "4"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  const std::vector<json> lines = testing::json_lines(r.out);
  REQUIRE(lines.size() == 1);
  const json& j = lines[0];
  CHECK(j["states"] == testing::small_map_mdp()->mdp().num_states());
  CHECK(j["resolves"] == 9);  // two sliders, 5 values each, the first solved cold
  CHECK(j["resolve_seconds_p50"].get<double>() > 0);
  CHECK(j["resolve_seconds_max"].get<double>() >= j["resolve_seconds_p50"].get<double>());
  CHECK(j["policy_changes"].get<int>() > 0);  // the jumping style takes over on the way
  r = run_cli({"bench", "blend", "--environment", env, "--styles", a});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("--styles: name at least two style files"));
  const std::string bad = dir.write("bad.json", R"({"weights": [1, 2]})");
  r = run_cli({"bench", "blend", "--environment", env, "--styles", a + "," + bad});
  CHECK(r.code == 1);
  CHECK_THAT(r.err, Catch::Contains("bad.json: 2 weights for 8 features"));
}

}  // namespace
