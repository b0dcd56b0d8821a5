// Stored examples: the file round trip, replaying against a rebuilt MDP, the report when one no
// longer replays, and playback landing where the MDP says.

#include <catch2/catch.hpp>

#include <cmath>

#include "core/scenario/examples.h"
#include "core/solve/optimal_policy.h"
#include "core/solve/rollout.h"
#include "tests/core/mdp/temp_dir.h"
#include "tests/core/scenario/scenario_test_util.h"

namespace styleirl {
namespace {

std::shared_ptr<const ScenarioMdp> build(const Environment& env) {
  Result<std::shared_ptr<const ScenarioMdp>> m = build_scenario(env, testing::starter_clips());
  INFO((m.ok() ? "" : m.error()));
  REQUIRE(m.ok());
  return *m;
}

ScenarioExample example(const std::string& name, const std::string& env, const std::string& clip,
                        double x, double z, double heading, double direction,
                        std::vector<std::string> clips) {
  ScenarioExample ex;
  ex.name = name;
  ex.environment = env;
  ex.start.clip = clip;
  ex.start.x = x;
  ex.start.z = z;
  ex.start.heading_deg = heading;
  ex.start.direction_deg = direction;
  ex.clips = std::move(clips);
  return ex;
}

// The goal-seeking controller's path from start 0.
Trajectory to_goal(const ScenarioMdp& m) {
  const std::vector<double> w = {-1, 20, 0, 0, 0, -1, -0.2, 0};
  Result<Solution> s = solve(m.mdp(), w);
  REQUIRE(s.ok());
  return record_policy(m.mdp(), s->policy, m.mdp().start_states()[0], 30);
}

TEST_CASE("examples: written and read back equal, unknown keys warned", "[scenario]") {
  ExampleSet set;
  set.style = "normal";
  set.examples.push_back(example("one", "small_map", "stand_idle:0", 1.7, 0.5, 22.5, 0,
                                 {"walk_start:0", "walk_start:1"}));
  set.examples.push_back(example("two", "nav", "walk:1", 0, 0, 0, 90, {"walk:0"}));
  testing::TempDir dir;
  REQUIRE(save_examples(set, dir.file("ex.json")).ok());
  Result<ExampleSet> back = load_examples(dir.file("ex.json"));
  REQUIRE(back.ok());
  CHECK(back->style == "normal");
  CHECK(back->examples == set.examples);
  std::vector<std::string> w;
  Result<ExampleSet> typo = parse_examples(
      R"({"format": "styleirl-scenario-examples/1", "examples": [{"start": {"clip": "a", "hedding_deg": 3}, "clips": ["b"]}]})",
      "ex.json", &w);
  REQUIRE(typo.ok());
  REQUIRE(w.size() == 1);
  CHECK(w[0] == "ex.json: examples[0]: start: unknown key \"hedding_deg\" (ignored)");
  Result<ExampleSet> bad = parse_examples(
      R"({"format": "styleirl-scenario-examples/1", "examples": [{"start": {}, "clips": []}]})",
      "ex.json");
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.error() == "ex.json: examples[0]: \"clips\" is empty");
}

TEST_CASE("examples: a folder, an empty file, a file past 64 MiB and bad JSON are refused",
          "[scenario]") {
  testing::TempDir dir;
  auto error_of = [](const std::string& path) {
    Result<ExampleSet> r = load_examples(path);
    REQUIRE_FALSE(r.ok());
    return r.error();
  };
  CHECK(error_of(dir.path().string()) == dir.path().string() + ": is a directory, not a file");
  CHECK(error_of(dir.write("empty.json", "")) == dir.file("empty.json") + ": the file is empty");
  CHECK(error_of(dir.file("missing.json")) ==
        dir.file("missing.json") + ": cannot open for reading");
  CHECK(error_of(dir.write("big.json", std::string(kMaxExamplesBytes + 1, ' '))) ==
        dir.file("big.json") + ": larger than the 64 MiB an examples file may be");
  CHECK(error_of(dir.write("bad.json", "{\"format\": "))
            .rfind(dir.file("bad.json") + ": not valid JSON: ", 0) == 0);
}

TEST_CASE("examples: one recorded in an MDP replays in a rebuilt one", "[scenario]") {
  const auto m = build(testing::small_map());
  const Trajectory t = to_goal(*m);
  const ScenarioExample ex = decode_trajectory(*m, t, "to the goal");
  REQUIRE(!ex.clips.empty());
  CHECK(ex.clips.size() < t.steps.size());  // the goal's stay steps play no clip
  const auto rebuilt = build(testing::small_map());
  Result<Trajectory> again = encode_example(*rebuilt, ex);
  REQUIRE(again.ok());
  // The clips, then the goal's stay action while gamma^t >= 1e-4.
  REQUIRE(again->steps.size() == ex.clips.size() + 180);  // ceil(log 1e-4 / log 0.95)
  for (size_t k = 0; k < again->steps.size(); ++k) {
    CHECK(again->steps[k] == (k < t.steps.size() ? t.steps[k] : t.steps.back()));
  }
}

TEST_CASE("examples: those that no longer replay are reported with the step", "[scenario]") {
  const auto m = build(testing::small_map());
  const Trajectory path = to_goal(*m);
  const ScenarioExample ex = decode_trajectory(*m, path, "to the goal");
  // A new pillar where the third clip lands.
  const WorldPose at = m->poses(path)[3];
  Environment changed = testing::small_map();
  changed.obstacles.push_back(
      {"new pillar", at.x - 0.05, at.z - 0.05, at.x + 0.05, at.z + 0.05, 2});
  const auto m2 = build(changed);
  Result<Trajectory> t = encode_example(*m2, ex);
  REQUIRE_FALSE(t.ok());
  CHECK(t.error().find("example 'to the goal', step ") == 0);
  CHECK(t.error().find("is not offered here") != std::string::npos);

  ScenarioExample unknown = ex;
  unknown.clips[1] = "moonwalk:0";
  Result<Trajectory> u = encode_example(*m, unknown);
  REQUIRE_FALSE(u.ok());
  CHECK(u.error() ==
        "example 'to the goal', step 1: clip \"moonwalk:0\" is not in the motion library");
  ScenarioExample cannot = ex;
  cannot.start.clip = "stand_idle:0";
  cannot.clips = {"walk:0"};  // a walk cannot follow standing without its start
  Result<Trajectory> c = encode_example(*m, cannot);
  REQUIRE_FALSE(c.ok());
  CHECK(c.error() ==
        "example 'to the goal', step 0: clip \"walk:0\" is not offered here: it "
        "cannot follow \"stand_idle:0\" in the motion graph");

  const std::vector<ScenarioExample> list = {
      ex, unknown, example("elsewhere", "other", "", 0, 0, 0, 0, {"walk:0"})};
  const EncodedExamples enc = encode_examples(*m, list);
  CHECK(enc.considered == 2);
  CHECK(enc.demos.trajectories.size() == 1);
  REQUIRE(enc.problems.size() == 1);
  CHECK(enc.problems[0].find("small_map: example 'to the goal', step 1") == 0);
}

TEST_CASE("playback: the baked take ends where the MDP says", "[scenario]") {
  const auto m = build(testing::small_map());
  const Trajectory t = to_goal(*m);
  const std::vector<WorldPose> poses = m->poses(t);
  Result<ClipPath> path = m->play(t);
  REQUIRE(path.ok());
  const ScenarioMdp::Playback p = m->playback(t);
  CHECK(path->num_clips() == static_cast<int>(p.clips.size()));
  const Eigen::Vector3d start = path->motion().root_translations.front();
  CHECK(std::hypot(start.x() - poses[0].x, start.z() - poses[0].z) < 1e-9);
  const Eigen::Vector3d end = path->motion().root_translations.back();
  CHECK(std::hypot(end.x() - poses.back().x, end.z() - poses.back().z) < 0.1);
  CHECK(m->environment().goal->contains(poses.back().x, poses.back().z));
}

}  // namespace
}  // namespace styleirl
