#include "app/studio/learn_inputs.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>

#include "app/studio/helper_import.h"

namespace styleirl::studio {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("LearnInputs", text); }
std::string s(const QString& q) { return q.toStdString(); }

}  // namespace

Result<std::shared_ptr<const ClipLibrary>> ScenarioBuilds::library(const QString& path) {
  if (loaded_) return loaded_;
  // The scenarios' clip names (TAKE:K) are those of the default import (clip_library.h).
  if (auto it = libraries_.find(s(path)); it != libraries_.end()) return it->second;
  Result<ClipLibrary> lib = load_clip_library(s(path), default_import_options());
  if (!lib) return Error{s(tr("motion library %1: ").arg(path)) + lib.error()};
  auto shared = std::make_shared<const ClipLibrary>(std::move(*lib));
  libraries_.clear();  // one library at a time: a project has one
  libraries_[s(path)] = shared;
  return shared;
}

Result<std::shared_ptr<const ScenarioMdp>> ScenarioBuilds::get(const QString& motion_library,
                                                               const Environment& env,
                                                               const std::atomic<bool>* cancel) {
  Result<std::shared_ptr<const ClipLibrary>> lib = library(motion_library);
  if (!lib) return Error{lib.error()};
  Result<MdpCache::Built> mdp = cache_->get(env, *lib, cancel);
  if (!mdp) return Error{env.name + ": " + mdp.error()};
  return mdp->mdp;
}

Result<LearnRequest> make_learn_request(const ProjectLearnJob& job, ScenarioBuilds& builds,
                                        const std::atomic<bool>* cancel) {
  LearnRequest r = job.request;
  r.sets.clear();
  std::map<QString, Environment> envs;
  for (const ProjectItem& item : job.environments) {
    Result<Environment> e = environment_of(item);
    if (e && scenario_kind_name(e->kind) == job.scenario) envs.emplace(item.name, *e);
  }
  std::map<QString, std::vector<ScenarioExample>> by_env;
  for (const ProjectItem& item : job.examples) {
    const QString env = item.json.value(QLatin1String("environment")).toString();
    if (!envs.count(env)) continue;  // another scenario's, or an environment this cannot build
    Result<ScenarioExample> e = example_of(item);
    if (!e) return Error{e.error()};
    by_env[env].push_back(*e);
  }
  for (const ProjectItem& item : job.environments) {
    auto it = by_env.find(item.name);
    if (it == by_env.end()) continue;
    Result<std::shared_ptr<const ScenarioMdp>> mdp =
        builds.get(job.motion_library, envs.at(item.name), cancel);
    if (!mdp) return Error{mdp.error()};
    r.sets.push_back({*mdp, it->second});
  }
  return r;
}

}  // namespace styleirl::studio
