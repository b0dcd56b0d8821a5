#include "app/project/project_inspection.h"

#include <algorithm>

#include "core/scenario/build_scenario.h"

namespace styleirl::studio {

namespace {

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// The examples recorded in mdp's environment, replayed; statuses are in the project's order.
void replay_examples(const ScenarioMdp& mdp, const ProjectContents& c,
                     std::vector<ExampleStatus>& statuses) {
  for (size_t i = 0; i < c.examples.size(); ++i) {
    if (c.examples[i].environment != mdp.environment().name) continue;
    Result<Trajectory> t = encode_example(mdp, c.examples[i]);
    statuses[i].replays = t.ok();
    if (!t) statuses[i].problem = mdp.environment().name + ": " + t.error();
  }
}

// A style's weights against the features of its scenario (from the first environment of that
// scenario built); empty when they fit or no such environment was built.
std::string style_problem(const ProjectStyle& st, const std::vector<FeatureInfo>* features,
                          const ProjectContents& c) {
  const std::string who = "style '" + st.name + "'";
  if (features) {
    std::vector<std::string> names;
    for (const FeatureInfo& f : *features) names.push_back(f.name);
    if (st.weights.size() != names.size()) {
      return who + ": " + std::to_string(st.weights.size()) + " weights, but the " +
             scenario_kind_name(st.scenario) + " scenario has " + std::to_string(names.size()) +
             " features (" + join(names) + ")";
    }
    if (!st.features.empty() && st.features != names) {
      return who + ": its features are (" + join(st.features) + "), the " +
             scenario_kind_name(st.scenario) + " scenario's are (" + join(names) + ")";
    }
    for (const std::string& p : st.priority) {
      if (std::find(names.begin(), names.end(), p) == names.end()) {
        return who + ": \"priority\" names \"" + p + "\", not a feature of the scenario";
      }
    }
  }
  for (const std::string& e : st.examples) {
    bool found = false;
    for (const ScenarioExample& ex : c.examples) found = found || ex.name == e;
    if (!found) return who + ": it was learned from example '" + e + "', not in the project";
  }
  return {};
}

}  // namespace

Result<std::shared_ptr<const ScenarioMdp>> build_environment(
    const ProjectContents& contents, const std::shared_ptr<const ClipLibrary>& clips,
    const std::string& name) {
  const Environment* env = contents.environment(name);
  if (!env) {
    std::vector<std::string> names;
    for (const Environment& e : contents.environments) names.push_back(e.name);
    return Error{"no environment called '" + name + "' (the project has: " + join(names) + ")"};
  }
  Result<std::shared_ptr<const ScenarioMdp>> mdp = build_scenario(*env, clips);
  if (!mdp) return Error{"environment '" + name + "': " + mdp.error()};
  return *mdp;
}

Result<ProjectInspection> inspect_project(const ProjectData& data,
                                          const decltype(LibraryOptions::load)& load) {
  Result<ProjectContents> contents = read_contents(data);
  if (!contents) return Error{contents.error()};
  Result<std::shared_ptr<const ClipLibrary>> clips = load_project_clips(data, load);
  if (!clips) return Error{clips.error()};
  ProjectInspection out;
  out.contents = std::move(*contents);
  const ProjectContents& c = out.contents;
  for (const ScenarioExample& ex : c.examples) {
    ExampleStatus s{ex.name, ex.environment, static_cast<int>(ex.clips.size()), false, {}};
    if (!c.environment(ex.environment)) {
      s.problem = "example '" + ex.name + "': its environment '" + ex.environment +
                  "' is not in the project";
    }
    out.examples.push_back(std::move(s));
  }
  // Per scenario kind, the features of the first environment of that kind that built.
  constexpr int kKinds = static_cast<int>(ScenarioKind::kFloor) + 1;
  std::vector<std::vector<FeatureInfo>> features(kKinds);
  std::vector<bool> have(kKinds, false);
  for (const Environment& env : c.environments) {
    Result<std::shared_ptr<const ScenarioMdp>> mdp = build_environment(c, *clips, env.name);
    out.environment_builds.push_back(mdp.ok());
    if (!mdp) {
      out.problems.push_back(mdp.error());
      for (ExampleStatus& s : out.examples) {
        if (s.environment == env.name) s.problem = "example '" + s.name + "': " + mdp.error();
      }
      continue;
    }
    const int k = static_cast<int>(env.kind);
    if (!have[k]) features[k] = (*mdp)->features();
    have[k] = true;
    replay_examples(**mdp, c, out.examples);
  }
  for (const ExampleStatus& s : out.examples) {
    if (!s.problem.empty()) out.problems.push_back(s.problem);
  }
  for (const ProjectStyle& st : c.styles) {
    const int k = static_cast<int>(st.scenario);
    const std::string p = style_problem(st, have[k] ? &features[k] : nullptr, c);
    if (!p.empty()) out.problems.push_back(p);
    for (const std::string& e : st.trained_on) {
      if (!c.environment(e)) {
        out.contents.warnings.push_back("style '" + st.name + "': it was learned in environment '" +
                                        e + "', which is not in the project");
      }
    }
  }
  return out;
}

}  // namespace styleirl::studio
