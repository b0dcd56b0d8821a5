#include "app/project/project_exports.h"

#include <algorithm>
#include <filesystem>

#include "app/project/project_inspection.h"
#include "core/motion/io/bvh_writer.h"
#include "core/motion/io/gltf_writer.h"
#include "core/solve/rollout.h"

namespace styleirl::studio {

namespace {

// The environment named, or the style's default one (see prepare_export).
std::string environment_for(const ProjectContents& c, const ProjectStyle& style,
                            const std::string& given) {
  std::string name = given;
  for (const std::string& e : style.trained_on) {
    if (name.empty() && c.environment(e)) name = e;
  }
  for (const Environment& e : c.environments) {
    if (name.empty() && e.kind == style.scenario) name = e.name;
  }
  return name;
}

Result<Solution> solve_style(const ExportSource& s) {
  Result<SolveParams> params = style_solve_params(s.style, *s.mdp);
  if (!params) return Error{params.error()};
  return solve(s.mdp->mdp(), s.style.weights, *params);
}

}  // namespace

Result<ExportSource> prepare_export(const ProjectData& data, const std::string& style,
                                    const std::string& environment,
                                    const decltype(LibraryOptions::load)& load) {
  ExportSource s;
  Result<ProjectContents> contents = read_contents(data);
  if (!contents) return Error{contents.error()};
  s.contents = std::move(*contents);
  const ProjectStyle* st = s.contents.style(style);
  if (!st) {
    std::string names;
    for (const ProjectStyle& x : s.contents.styles) names += (names.empty() ? "" : ", ") + x.name;
    return Error{"the project has no style called '" + style + "' (it has: " + names + ")"};
  }
  s.style = *st;
  const std::string name = environment_for(s.contents, s.style, environment);
  if (name.empty()) {
    return Error{"the project has no environment of the " +
                 std::string(scenario_kind_name(s.style.scenario)) + " scenario for style '" +
                 s.style.name + "'"};
  }
  if (!s.contents.environment(name)) return Error{build_environment(s.contents, {}, name).error()};
  Result<std::shared_ptr<const ClipLibrary>> clips = load_project_clips(data, load);
  if (!clips) return Error{clips.error()};
  s.clips = *clips;
  Result<std::shared_ptr<const ScenarioMdp>> mdp = build_environment(s.contents, s.clips, name);
  if (!mdp) return Error{mdp.error()};
  if ((*mdp)->kind() != s.style.scenario) {
    return Error{"environment '" + name + "' is a " + scenario_kind_name((*mdp)->kind()) +
                 " environment, style '" + s.style.name + "' a " +
                 scenario_kind_name(s.style.scenario) + " style"};
  }
  s.mdp = *mdp;
  return s;
}

Result<SolveParams> style_solve_params(const ProjectStyle& style, const ScenarioMdp& mdp) {
  const std::vector<std::string>& names = mdp.mdp().feature_names();
  const std::string who = "style '" + style.name + "'";
  if (style.weights.size() != names.size() ||
      (!style.features.empty() && style.features != names)) {
    return Error{who + ": its weights do not fit the features of environment '" +
                 mdp.environment().name + "'"};
  }
  SolveParams params;
  for (const std::string& p : style.priority) {
    const auto it = std::find(names.begin(), names.end(), p);
    if (it == names.end()) return Error{who + ": \"priority\" names \"" + p + "\", not a feature"};
    params.feature_priority.push_back(static_cast<int>(it - names.begin()));
  }
  if (Status s = params.validate(mdp.mdp()); !s) return Error{who + ": " + s.error()};
  return params;
}

Result<StyleWeights> style_weights(const ExportSource& s) {
  Result<SolveParams> params = style_solve_params(s.style, *s.mdp);
  if (!params) return Error{params.error()};
  StyleWeights w;
  w.style = s.style.name;
  w.scenario = s.style.scenario;
  w.features = s.mdp->features();
  w.weights = s.style.weights;
  Result<std::vector<std::string>> order = full_priority(w.features, s.style.priority);
  if (!order) return Error{order.error()};
  w.priority = *order;
  w.gamma = s.mdp->mdp().gamma();
  w.environments = s.style.trained_on;
  w.examples = s.style.examples;
  // Without a list of its own, the style was learned from the project's examples of it.
  for (size_t i = 0; i < s.contents.examples.size() && s.style.examples.empty(); ++i) {
    const ScenarioExample& ex = s.contents.examples[i];
    if (s.contents.example_styles[i] != s.style.name) continue;
    w.examples.push_back(ex.name);
    if (std::find(w.environments.begin(), w.environments.end(), ex.environment) ==
            w.environments.end() &&
        s.style.trained_on.empty()) {
      w.environments.push_back(ex.environment);
    }
  }
  return w;
}

Result<StyleWeights> export_weights(const ExportSource& source, const std::string& path) {
  Result<StyleWeights> w = style_weights(source);
  if (!w) return w;
  if (Status s = save_style_weights(*w, path); !s) return Error{s.error()};
  return w;
}

Result<Controller> export_controller(const ExportSource& source, const std::string& path) {
  Result<Solution> solved = solve_style(source);
  if (!solved) return Error{solved.error()};
  Controller c =
      make_controller(*source.mdp, solved->policy, source.style.weights, source.style.name);
  if (Status s = save_controller(c, path); !s) return Error{s.error()};
  return c;
}

Result<MotionExport> export_motion(const ExportSource& source, int start, int steps,
                                   const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext != ".bvh" && ext != ".gltf" && ext != ".glb") {
    return Error{path + ": name a .bvh, .gltf or .glb file"};
  }
  const ScenarioMdp& m = *source.mdp;
  const std::span<const StateId> starts = m.mdp().start_states();
  if (start < 0 || static_cast<size_t>(start) >= starts.size() || steps < 1) {
    return Error{"start " + std::to_string(start) + " or " + std::to_string(steps) +
                 " steps out of range (the environment has " + std::to_string(starts.size()) +
                 " starts)"};
  }
  Result<Solution> solved = solve_style(source);
  if (!solved) return Error{solved.error()};
  const Trajectory t =
      record_policy(m.mdp(), solved->policy, starts[static_cast<size_t>(start)], steps);
  Result<ClipPath> baked = m.play(t);
  if (!baked) return Error{baked.error()};
  Motion take = baked->motion();
  take.source = path;
  const Status saved = ext == ".bvh" ? save_bvh(take, path) : save_gltf(take, path);
  if (!saved) return Error{saved.error()};
  return MotionExport{baked->num_clips(), baked->num_frames(), baked->seconds()};
}

}  // namespace styleirl::studio
