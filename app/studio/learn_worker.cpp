#include "app/studio/learn_worker.h"

#include <QThread>

namespace styleirl::studio {

void LearnWorker::learn(const LearnRequest& request, const CancelFlag& cancel, bool keep) {
  auto report = [this](const LearnProgress& p) { emit progress(p); };
  if (keep) {
    emit finished(session_.run(request, cancel.get(), report));
    return;
  }
  LearnSession once;
  emit finished(once.run(request, cancel.get(), report));
}

void LearnWorker::learn_project(const ProjectLearnJob& job, const CancelFlag& cancel, bool keep) {
  emit building(job.scenario);
  Result<LearnRequest> r = make_learn_request(job, builds_, cancel.get());
  if (!r) {
    LearnOutcome out;
    out.generation = job.request.generation;
    out.curve = job.request.label;
    out.message = QString::fromStdString(r.error());
    out.cancelled = cancel && cancel->load();
    out.thread = reinterpret_cast<quintptr>(QThread::currentThread());
    emit finished(out);
    return;
  }
  learn(*r, cancel, keep);
}

void LearnWorker::set_motion(const LoadedMotionPtr& motion) {
  builds_.set_library(motion ? motion->scenario_clips : nullptr);
}

void LearnWorker::describe(const QString& motion_library, const ProjectItem& environment) {
  Result<Environment> env = environment_of(environment);
  if (!env) {
    emit described({}, {}, {}, QString::fromStdString(env.error()));
    return;
  }
  const QString kind = QString::fromLatin1(scenario_kind_name(env->kind));
  emit building(environment.name);
  Result<std::shared_ptr<const ScenarioMdp>> mdp = builds_.get(motion_library, *env, nullptr);
  if (!mdp) {
    emit described(kind, {}, {}, QString::fromStdString(mdp.error()));
    return;
  }
  QStringList names, formulas;
  for (const FeatureInfo& f : (*mdp)->features()) {
    names << QString::fromStdString(f.name);
    formulas << QString::fromStdString(f.formula);
  }
  emit described(kind, names, formulas, {});
}

}  // namespace styleirl::studio
