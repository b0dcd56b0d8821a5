// `styleirl scenario play --environment FILE (--weights W1,... | --style-file FILE)
// [--motions DIR...] [--start I] [--steps N] --out take.bvh`: solves the scenario for the
// style's weights, rolls the controller out from start state I and writes the motion as BVH.
// Prints one JSON line: the clips played, the features summed over them (undiscounted), the path
// (x, z, heading per step), whether the goal was reached, and how far the baked take's root ends
// from the MDP's pose (drift_m).

#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/cli/cli.h"
#include "app/cli/json_output.h"
#include "app/cli/scenario_options.h"
#include "core/motion/io/bvh_writer.h"
#include "core/solve/optimal_policy.h"
#include "core/solve/rollout.h"

namespace styleirl::cli {

namespace {

Result<std::vector<double>> read_weights(const Options& o, const std::vector<std::string>& names) {
  Result<std::optional<std::string>> text = o.single("weights");
  if (!text) return Error{text.error()};
  Result<std::optional<std::string>> file = o.single("style-file");
  if (!file) return Error{file.error()};
  if (text->has_value() == file->has_value()) return Error{"give --weights or --style-file"};
  Result<std::vector<double>> w =
      text->has_value() ? parse_number_list(**text, "--weights") : read_style_file(**file, names);
  if (!w) return w;
  if (w->size() != names.size()) {
    return Error{"the style has " + std::to_string(w->size()) + " weights, the scenario " +
                 std::to_string(names.size()) + " features " + json_strings(names)};
  }
  return w;
}

}  // namespace

Status run_scenario_play(const std::vector<std::string>& args, std::ostream& out) {
  Result<Options> o = Options::parse(
      args, {"environment", "motions", "weights", "style-file", "start", "steps", "out"});
  if (!o) return Error{o.error()};
  Result<std::string> bvh = o->required("out");
  if (!bvh) return Error{bvh.error()};
  Result<int64_t> steps = o->integer("steps", 40, 1, 100000);
  if (!steps) return Error{steps.error()};
  Result<BuiltScenario> built = build_from_options(*o);
  if (!built) return Error{built.error()};
  const ScenarioMdp& m = *built->mdp;
  const int64_t num_starts = static_cast<int64_t>(m.mdp().start_states().size());
  Result<int64_t> start = o->integer("start", 0, 0, num_starts - 1);
  if (!start) return Error{start.error()};
  Result<std::vector<double>> w = read_weights(*o, m.mdp().feature_names());
  if (!w) return Error{w.error()};
  const auto solve_start = std::chrono::steady_clock::now();
  Result<Solution> solved = solve(m.mdp(), *w);
  if (!solved) return Error{solved.error()};
  const double solve_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - solve_start).count();
  const StateId s0 = m.mdp().start_states()[static_cast<size_t>(*start)];
  const Trajectory t = record_policy(m.mdp(), solved->policy, s0, static_cast<int>(*steps));
  const std::vector<WorldPose> poses = m.poses(t);
  Result<ClipPath> path = m.play(t);
  if (!path) return Error{path.error()};
  Motion take = path->motion();
  take.source = *bvh;
  if (Status s = save_bvh(take, *bvh); !s) return s;
  const Eigen::Vector3d end = take.root_translations.back();
  const WorldPose& last = poses.back();
  bool goal = false;
  std::vector<std::string> clips;
  std::vector<double> totals(m.mdp().num_features(), 0.0);
  for (const Step& step : t.steps) {
    goal = goal || m.is_goal(step.state);
    if (m.is_goal(step.state)) break;
    const std::span<const float> phi = m.mdp().phi(m.mdp().first_edge(step.state) + step.action);
    for (size_t k = 0; k < totals.size(); ++k) totals[k] += phi[k];
    const int c = m.action_clip(step.state, step.action);
    if (c >= 0) clips.push_back(m.clip(c).name);
    goal = goal || m.is_goal(m.mdp().next(m.mdp().first_edge(step.state) + step.action));
  }
  out << "{\"environment\": " << json_string(m.environment().name) << ", \"start\": " << *start
      << ", \"steps\": " << clips.size() << ", \"goal_reached\": " << (goal ? "true" : "false")
      << ", \"clips\": " << json_strings(clips)
      << ", \"feature_totals\": " << json_array<double>(totals) << ", \"path\": [";
  for (size_t k = 0; k < poses.size(); ++k) {
    out << (k ? ", " : "") << "[" << json_number(poses[k].x) << ", " << json_number(poses[k].z)
        << ", " << json_number(poses[k].heading * 180 / M_PI) << "]";
  }
  out << "], \"frames\": " << path->num_frames()
      << ", \"seconds\": " << json_number(path->seconds())
      << ", \"drift_m\": " << json_number(std::hypot(end.x() - last.x, end.z() - last.z))
      << ", \"build_seconds\": " << json_number(m.report().seconds)
      << ", \"solve_seconds\": " << json_number(solve_seconds) << ", \"out\": " << json_string(*bvh)
      << "}\n";
  return {};
}

}  // namespace styleirl::cli
