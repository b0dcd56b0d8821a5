#pragma once
// LearnController: the UI thread's side of the learn worker (after MotionController). It owns
// the worker's thread, sends it requests and passes on the reports of the newest one: each
// learn() or compare() bumps a generation, cancels what is still running and drops its results.
// cancel() sets the running requests' flags; the worker stops within one solve and answers with
// the best result so far. The UI thread never builds an MDP, solves or learns.

#include <QElapsedTimer>
#include <QObject>
#include <QThread>

#include "app/studio/learn_worker.h"

namespace styleirl::studio {

class LearnController : public QObject {
  Q_OBJECT

 public:
  explicit LearnController(QObject* parent = nullptr);
  ~LearnController() override;

  // Learns one style from the project's examples of job.scenario; the learner is kept, so a
  // later learn with job.request.warm continues it when only examples were added.
  void learn(const ProjectLearnJob& job);
  // The same with built scenarios (request.sets filled).
  void learn(const LearnRequest& request);
  // Learns with each algorithm in turn, one curve each (labelled by algorithm), from scratch;
  // the learner kept for warm re-learns is left as it was.
  void compare(const ProjectLearnJob& job, const std::vector<Algorithm>& algorithms);
  void cancel();
  // Cancels what runs and drops its results (the project changed): not busy afterwards.
  void drop();
  // The scenario features of an environment entry (answered by described()).
  void describe(const QString& motion_library, const ProjectItem& environment);
  // The project's loaded motion (MotionController::library_changed): the worker builds on its
  // scenario clips, sharing the MDPs the preview and the recorder build (mdp_cache.h).
  void set_motion(const styleirl::studio::LoadedMotionPtr& motion);

  bool busy() const { return pending_ > 0; }
  int generation() const { return generation_; }
  // Milliseconds from the last cancel() to the outcome that answered it (-1 before any).
  double last_cancel_latency_ms() const { return cancel_latency_ms_; }
  const QThread* worker_thread() const { return &thread_; }

  static QString algorithm_title(Algorithm a);  // "Convex AL", "Projection AL", "Max-margin AL"

 signals:
  void progress(const styleirl::studio::LearnProgress& progress);
  void finished(const styleirl::studio::LearnOutcome& outcome);
  void busy_changed(bool busy);
  void building(const QString& what);
  void described(const QString& scenario, const QStringList& features, const QStringList& formulas,
                 const QString& error);

  // To the worker.
  void request_learn(const styleirl::studio::LearnRequest& request,
                     const styleirl::studio::CancelFlag& cancel, bool keep);
  void request_project(const styleirl::studio::ProjectLearnJob& job,
                       const styleirl::studio::CancelFlag& cancel, bool keep);
  void request_describe(const QString& motion_library,
                        const styleirl::studio::ProjectItem& environment);
  void request_motion(const styleirl::studio::LoadedMotionPtr& motion);

 private:
  CancelFlag begin(int requests);
  void on_progress(const LearnProgress& p);
  void on_finished(const LearnOutcome& o);

  QThread thread_;
  LearnWorker* worker_ = nullptr;  // lives on thread_, deleted when it finishes
  int generation_ = 0;
  int pending_ = 0;  // requests of generation_ not answered yet
  CancelFlag cancel_;
  QElapsedTimer since_cancel_;
  double cancel_latency_ms_ = -1;
};

}  // namespace styleirl::studio
