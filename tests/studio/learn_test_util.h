#pragma once
// What the learning tests share: a small map (tests/core/scenario's, 3.2 m square) and its
// examples made by the scripted "normal" controller, as core objects and as project entries,
// and a project that holds them; and the bundled training maps with a shipped style's
// examples (assets/environments, assets/styles) as a project.

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include "app/project/project_data.h"
#include "app/project/project_file.h"
#include "core/scenario/controllers.h"
#include "core/scenario/environment_json.h"
#include "core/scenario/examples.h"
#include "tests/core/scenario/scenario_test_util.h"

namespace styleirl::studio::testing {

inline QJsonObject json_object(const std::string& text) {
  return QJsonDocument::fromJson(QByteArray::fromStdString(text)).object();
}

inline ProjectItem environment_item(const Environment& env) {
  return {QString::fromStdString(env.name), json_object(environment_to_json(env))};
}

// The scripted controller's examples in mdp (steps clips at most): from each start of its
// environment, then from states spread over the MDP (every state is reachable from a start),
// n in all.
inline std::vector<ScenarioExample> scripted_examples(const ScenarioMdp& mdp, int n,
                                                      const std::string& style = "normal",
                                                      int steps = 30) {
  std::vector<StateId> from(mdp.mdp().start_states().begin(), mdp.mdp().start_states().end());
  const auto states = static_cast<StateId>(mdp.mdp().num_states());
  for (StateId k = 1; static_cast<int>(from.size()) < n; ++k) {
    const StateId s = static_cast<StateId>((static_cast<uint64_t>(states) * k * 7 / 19) % states);
    if (!mdp.is_goal(s)) from.push_back(s);
  }
  std::vector<ScenarioExample> out;
  for (int i = 0; i < n; ++i) {
    Result<Trajectory> t = run_scripted(mdp, style, from[i], steps);
    if (!t) qWarning("example %d: %s", i, t.error().c_str());
    if (t) out.push_back(decode_trajectory(mdp, *t, style + " " + std::to_string(i)));
  }
  return out;
}

inline ProjectItem example_item(const ScenarioExample& e) {
  const QJsonObject set = json_object(examples_to_json(ExampleSet{"", {e}}));
  const QJsonObject o = set.value(QLatin1String("examples")).toArray().first().toObject();
  return {QString::fromStdString(e.name), o};
}

inline std::string assets_dir() { return std::string(STYLEIRL_SOURCE_DIR) + "/assets"; }

// A project of the shipped map style's training environments and its examples
// (assets/styles/map_STYLE.examples.json), with the bundled motion library.
inline ProjectData bundled_map_project(const std::string& style) {
  ProjectData d = new_project(QString::fromStdString(assets_dir() + "/motions"));
  d.name = QStringLiteral("Map styles");
  Result<ExampleSet> set = load_examples(assets_dir() + "/styles/map_" + style + ".examples.json");
  if (!set) return d;
  for (const ScenarioExample& e : set->examples) {
    d.examples.push_back(example_item(e));
    const QString env = QString::fromStdString(e.environment);
    bool have = false;
    for (const ProjectItem& it : d.environments) have = have || it.name == env;
    if (have) continue;
    Result<Environment> loaded =
        load_environment(assets_dir() + "/environments/" + e.environment + ".json");
    if (loaded) d.environments.push_back(environment_item(*loaded));
  }
  return d;
}

}  // namespace styleirl::studio::testing
