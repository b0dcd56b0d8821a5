#include "app/cli/project_inputs.h"

#include <algorithm>

#include <QString>

#include "app/project/project_file.h"
#include "app/project/project_inspection.h"

namespace styleirl::cli {

Result<ProjectInputs> read_project_inputs(const Options& o) {
  Result<std::string> path = o.required("project");
  if (!path) return Error{path.error()};
  Result<std::string> style = o.required("style");
  if (!style) return Error{style.error()};
  ProjectInputs in;
  in.path = *path;
  studio::ProjectRead read = studio::read_project(QString::fromStdString(*path));
  if (!read.ok) return Error{read.error.toStdString()};
  in.data = std::move(read.data);
  Result<studio::ProjectContents> contents = studio::read_contents(in.data);
  if (!contents) return Error{*path + ": " + contents.error()};
  in.contents = std::move(*contents);
  const studio::ProjectStyle* st = in.contents.style(*style);
  if (!st) {
    std::string names;
    for (const studio::ProjectStyle& s : in.contents.styles) {
      names += (names.empty() ? "" : ", ") + s.name;
    }
    return Error{"--style: the project has no style called '" + *style + "' (it has: " + names +
                 ")"};
  }
  in.style = *st;
  Result<std::shared_ptr<const ClipLibrary>> clips = studio::load_project_clips(in.data);
  if (!clips) return Error{*path + ": " + clips.error()};
  in.clips = *clips;
  return in;
}

Result<std::shared_ptr<const ScenarioMdp>> style_environment(const ProjectInputs& in,
                                                             const Options& o) {
  Result<std::optional<std::string>> given = o.single("environment");
  if (!given) return Error{given.error()};
  std::string name = given->value_or("");
  for (const std::string& e : in.style.trained_on) {
    if (name.empty() && in.contents.environment(e)) name = e;
  }
  for (const Environment& e : in.contents.environments) {
    if (name.empty() && e.kind == in.style.scenario) name = e.name;
  }
  if (name.empty()) {
    return Error{"the project has no environment of the " +
                 std::string(scenario_kind_name(in.style.scenario)) + " scenario for style '" +
                 in.style.name + "'"};
  }
  Result<std::shared_ptr<const ScenarioMdp>> mdp =
      studio::build_environment(in.contents, in.clips, name);
  if (!mdp) return Error{(given->has_value() ? "--environment: " : "") + mdp.error()};
  if ((*mdp)->kind() != in.style.scenario) {
    return Error{"--environment: '" + name + "' is a " + scenario_kind_name((*mdp)->kind()) +
                 " environment, style '" + in.style.name + "' a " +
                 scenario_kind_name(in.style.scenario) + " style"};
  }
  return mdp;
}

Result<SolveParams> style_solve_params(const studio::ProjectStyle& style, const ScenarioMdp& mdp) {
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

Result<StyleWeights> style_weights(const ProjectInputs& in, const ScenarioMdp& mdp) {
  Result<SolveParams> params = style_solve_params(in.style, mdp);
  if (!params) return Error{params.error()};
  StyleWeights w;
  w.style = in.style.name;
  w.scenario = in.style.scenario;
  w.features = mdp.features();
  w.weights = in.style.weights;
  Result<std::vector<std::string>> order = full_priority(w.features, in.style.priority);
  if (!order) return Error{order.error()};
  w.priority = *order;
  w.gamma = mdp.mdp().gamma();
  w.environments = in.style.trained_on;
  w.examples = in.style.examples;
  // Without a list of its own, the style was learned from the project's examples of it.
  for (size_t i = 0; i < in.contents.examples.size() && in.style.examples.empty(); ++i) {
    const ScenarioExample& ex = in.contents.examples[i];
    if (in.contents.example_styles[i] != in.style.name) continue;
    w.examples.push_back(ex.name);
    if (std::find(w.environments.begin(), w.environments.end(), ex.environment) ==
            w.environments.end() &&
        in.style.trained_on.empty()) {
      w.environments.push_back(ex.environment);
    }
  }
  return w;
}

}  // namespace styleirl::cli
