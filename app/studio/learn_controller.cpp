#include "app/studio/learn_controller.h"

namespace styleirl::studio {

LearnController::LearnController(QObject* parent) : QObject(parent) {
  qRegisterMetaType<LearnRequest>();
  qRegisterMetaType<LearnProgress>();
  qRegisterMetaType<LearnOutcome>();
  qRegisterMetaType<ProjectLearnJob>();
  qRegisterMetaType<CancelFlag>();
  qRegisterMetaType<ProjectItem>();
  qRegisterMetaType<LoadedMotionPtr>();
  worker_ = new LearnWorker;
  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
  connect(this, &LearnController::request_learn, worker_, &LearnWorker::learn);
  connect(this, &LearnController::request_project, worker_, &LearnWorker::learn_project);
  connect(this, &LearnController::request_describe, worker_, &LearnWorker::describe);
  connect(this, &LearnController::request_motion, worker_, &LearnWorker::set_motion);
  connect(worker_, &LearnWorker::progress, this, &LearnController::on_progress);
  connect(worker_, &LearnWorker::finished, this, &LearnController::on_finished);
  connect(worker_, &LearnWorker::building, this, &LearnController::building);
  connect(worker_, &LearnWorker::described, this, &LearnController::described);
  thread_.setObjectName(QStringLiteral("learn worker"));
  thread_.start();
}

LearnController::~LearnController() {
  if (cancel_) cancel_->store(true);
  thread_.quit();
  thread_.wait();
}

QString LearnController::algorithm_title(Algorithm a) {
  switch (a) {
    case Algorithm::kConvex:
      return tr("Convex AL");
    case Algorithm::kProjection:
      return tr("Projection AL");
    case Algorithm::kMaxMargin:
      break;
  }
  return tr("Max-margin AL");
}

CancelFlag LearnController::begin(int requests) {
  if (cancel_) cancel_->store(true);  // what still runs is superseded
  const bool was_busy = busy();
  ++generation_;
  pending_ = requests;
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  if (!was_busy) emit busy_changed(true);
  return cancel_;
}

void LearnController::learn(const ProjectLearnJob& job) {
  const CancelFlag flag = begin(1);
  ProjectLearnJob j = job;
  j.request.generation = generation_;
  emit request_project(j, flag, true);
}

void LearnController::learn(const LearnRequest& request) {
  const CancelFlag flag = begin(1);
  LearnRequest r = request;
  r.generation = generation_;
  emit request_learn(r, flag, true);
}

void LearnController::compare(const ProjectLearnJob& job,
                              const std::vector<Algorithm>& algorithms) {
  if (algorithms.empty()) return;
  const CancelFlag flag = begin(static_cast<int>(algorithms.size()));
  for (Algorithm a : algorithms) {
    ProjectLearnJob j = job;
    j.request.generation = generation_;
    j.request.algorithm = a;
    j.request.warm = false;
    j.request.label = algorithm_title(a);
    emit request_project(j, flag, false);
  }
}

void LearnController::cancel() {
  if (!busy() || !cancel_) return;
  cancel_->store(true);
  since_cancel_.start();
}

void LearnController::drop() {
  if (cancel_) cancel_->store(true);
  ++generation_;
  const bool was_busy = busy();
  pending_ = 0;
  if (was_busy) emit busy_changed(false);
}

void LearnController::set_motion(const LoadedMotionPtr& motion) { emit request_motion(motion); }

void LearnController::describe(const QString& motion_library, const ProjectItem& environment) {
  emit request_describe(motion_library, environment);
}

void LearnController::on_progress(const LearnProgress& p) {
  if (p.generation == generation_) emit progress(p);
}

void LearnController::on_finished(const LearnOutcome& o) {
  if (o.generation != generation_) return;  // superseded
  if (o.cancelled && since_cancel_.isValid()) {
    cancel_latency_ms_ = static_cast<double>(since_cancel_.nsecsElapsed()) / 1e6;
    since_cancel_.invalidate();
  }
  --pending_;
  emit finished(o);
  if (!busy()) emit busy_changed(false);
}

}  // namespace styleirl::studio
