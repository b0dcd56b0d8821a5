#pragma once
// LearnWorker: learns styles off the UI thread (it lives on the LearnController's QThread),
// after MotionWorker. Requests come in by queued slots as values; each iteration's report and
// the outcome go out by queued signals as values. It owns no UI object; the MDPs it reads are
// immutable and shared. Cancelling is the request's own flag (set from the UI thread), which
// the learner checks before each iteration and the solver between its passes.

#include <atomic>
#include <memory>

#include <QObject>

#include "app/studio/learn_inputs.h"
#include "app/studio/learn_request.h"
#include "app/studio/learn_session.h"
#include "app/studio/loaded_motion.h"

namespace styleirl::studio {

using CancelFlag = std::shared_ptr<std::atomic<bool>>;

class LearnWorker : public QObject {
  Q_OBJECT

 public slots:
  // Learns from built scenarios. keep: the learner is kept for a warm re-learn (learn_session.h);
  // otherwise it is a one-off (comparing algorithms) and the kept one stays as it was.
  void learn(const styleirl::studio::LearnRequest& request,
             const styleirl::studio::CancelFlag& cancel, bool keep);
  // Builds the project's environments of the job's scenario (cached) and learns.
  void learn_project(const styleirl::studio::ProjectLearnJob& job,
                     const styleirl::studio::CancelFlag& cancel, bool keep);
  // Builds one environment (cached) and reports its scenario's features.
  void describe(const QString& motion_library, const styleirl::studio::ProjectItem& environment);
  // The project's motion as loaded (null: none yet); its scenario clips are what MDPs are built
  // on, so they are the preview's and the recorder's MDPs too (mdp_cache.h).
  void set_motion(const styleirl::studio::LoadedMotionPtr& motion);

 signals:
  void progress(const styleirl::studio::LearnProgress& progress);
  void finished(const styleirl::studio::LearnOutcome& outcome);
  // The features of a scenario kind, with their formulas; error when it could not be built.
  void described(const QString& scenario, const QStringList& features, const QStringList& formulas,
                 const QString& error);
  // The worker is building environments (an environment's or a scenario kind's name), so the
  // UI can say why nothing moves yet.
  void building(const QString& what);

 private:
  LearnSession session_;
  ScenarioBuilds builds_;
};

}  // namespace styleirl::studio

Q_DECLARE_METATYPE(styleirl::studio::CancelFlag)
Q_DECLARE_METATYPE(styleirl::studio::ProjectItem)
