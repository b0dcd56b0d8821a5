#include "app/studio/drive_worker.h"

#include <QDir>
#include <QJsonDocument>

#include "app/studio/studio_paths.h"
#include "core/scenario/environment_json.h"

namespace styleirl::studio {

Result<Environment> environment_of_item(const QString& name, const QJsonObject& json) {
  const std::string source = "environment '" + name.toStdString() + "'";
  Result<Environment> env = Error{""};
  if (json.contains(QLatin1String("format")) || json.contains(QLatin1String("size_m"))) {
    QJsonObject o = json;
    if (!o.contains(QLatin1String("format"))) {
      o.insert(QLatin1String("format"), QLatin1String(kEnvironmentFormat));
    }
    env = parse_environment(QJsonDocument(o).toJson(QJsonDocument::Compact).toStdString(), source);
  } else {
    const QString scenario = json.value(QLatin1String("scenario")).toString();
    if (scenario != QLatin1String("navigation") && scenario != QLatin1String("open_ground")) {
      return Error{source +
                   " has no scenario description to drive in (a styleirl-environment/1 object "
                   "with size_m, goal and starts; docs/formats.md)"};
    }
    env = load_environment(
        QDir(assets_dir()).filePath(QStringLiteral("environments/navigation.json")).toStdString());
  }
  if (!env) return env;
  env->name = name.toStdString();
  return env;
}

Result<ScenarioMdpPtr> build_drive_mdp(const QString& name, const QJsonObject& json,
                                       const LoadedMotionPtr& motion,
                                       std::shared_ptr<const ClipLibrary>* library,
                                       MdpCache& cache) {
  if (!motion) return Error{"no motion library is loaded"};
  Result<Environment> env = environment_of_item(name, json);
  if (!env) return Error{env.error()};
  if (motion->scenario_clips) {
    *library = motion->scenario_clips;
  } else if (!*library) {
    Result<ClipLibrary> lib = ClipLibrary::make(motion->library, motion->graph);
    if (!lib) return Error{lib.error()};
    *library = std::make_shared<const ClipLibrary>(std::move(*lib));
  }
  Result<MdpCache::Built> mdp = cache.get(*env, *library);
  if (!mdp) return Error{mdp.error()};
  return ScenarioMdpPtr(mdp->mdp);
}

void DriveWorker::build(int generation, const QString& name, const QJsonObject& json,
                        const LoadedMotionPtr& motion) {
  if (motion != motion_) {
    motion_ = motion;
    library_.reset();
  }
  Result<ScenarioMdpPtr> mdp = build_drive_mdp(name, json, motion, &library_);
  emit built(generation, mdp ? *mdp : nullptr,
             mdp ? QString() : QString::fromStdString(mdp.error()));
}

void DriveWorker::bake(int generation, const ScenarioMdpPtr& mdp, const Trajectory& trajectory) {
  Result<ClipPath> path = mdp->play(trajectory);
  if (!path) {
    emit baked(generation, nullptr, QString::fromStdString(path.error()));
    return;
  }
  emit baked(generation, std::make_shared<const ClipPath>(std::move(*path)), QString());
}

}  // namespace styleirl::studio
