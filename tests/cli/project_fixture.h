#pragma once
// Shared by the project and export command tests: a project of their own, written to a temp
// folder, that points at the bundled motion library by absolute path. It holds the small map
// (tests/core/scenario), two examples recorded there by a goal-seeking controller (so they
// replay), and that controller's weights as a style.

#include <nlohmann/json.hpp>
#include <string>

#include "core/scenario/environment_json.h"
#include "core/scenario/examples.h"
#include "core/solve/optimal_policy.h"
#include "core/solve/rollout.h"
#include "tests/core/mdp/temp_dir.h"
#include "tests/core/scenario/scenario_test_util.h"

namespace styleirl::testing {

inline const std::vector<double>& goal_weights() {
  static const std::vector<double> w = {-1, 20, 0, 0, 0, -1, -0.2, 0};
  return w;
}

inline std::shared_ptr<const ScenarioMdp> small_map_mdp() {
  static const std::shared_ptr<const ScenarioMdp> m = [] {
    Result<std::shared_ptr<const ScenarioMdp>> built = build_scenario(small_map(), starter_clips());
    return built ? *built : nullptr;
  }();
  return m;
}

// The project's JSON: environments, examples and styles as the file holds them.
inline nlohmann::json project_json() {
  using nlohmann::json;
  const std::shared_ptr<const ScenarioMdp> m = small_map_mdp();
  json env = json::parse(environment_to_json(small_map()));
  json examples = json::array();
  Result<Solution> s = solve(m->mdp(), goal_weights());
  for (size_t k = 0; k < m->mdp().start_states().size() && s; ++k) {
    const Trajectory t = record_policy(m->mdp(), s->policy, m->mdp().start_states()[k], 30);
    const ScenarioExample ex = decode_trajectory(*m, t, "to the goal " + std::to_string(k));
    ExampleSet set{"goal", {ex}};
    examples.push_back(json::parse(examples_to_json(set))["examples"][0]);
  }
  std::vector<std::string> names;
  for (const FeatureInfo& f : m->features()) names.push_back(f.name);
  json style = {{"name", "goal"},
                {"scenario", "map"},
                {"features", names},
                {"weights", goal_weights()},
                {"priority", {"in_goal", "moving_s"}},
                {"trained_on", {"small_map"}},
                {"examples", {"to the goal 0", "to the goal 1"}}};
  return {{"format", "styleirl-project/1"},
          {"name", "Test project"},
          {"motion_library", {{"path", std::string(STYLEIRL_SOURCE_DIR) + "/assets/motions"}}},
          {"environments", {env}},
          {"examples", examples},
          {"styles", {style}}};
}

// Writes the project to dir as name and returns its path.
inline std::string write_project(const TempDir& dir, const nlohmann::json& project,
                                 const std::string& name = "test.styleirl") {
  return dir.write(name, project.dump(1));
}

}  // namespace styleirl::testing
