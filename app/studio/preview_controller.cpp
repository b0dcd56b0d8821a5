#include "app/studio/preview_controller.h"

#include <algorithm>

#include "core/util/parallel.h"

namespace styleirl::studio {

PreviewController::PreviewController(QObject* parent) : QObject(parent) {
  qRegisterMetaType<PreviewRequest>();
  qRegisterMetaType<PreviewResultPtr>();
  qRegisterMetaType<ClipPathPtr>();
  qRegisterMetaType<QVector<int>>();
  worker_ = new ScenarioWorker(cancel_);
  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
  connect(this, &PreviewController::request_preview, worker_, &ScenarioWorker::preview);
  connect(worker_, &ScenarioWorker::previewed, this, &PreviewController::on_previewed);
  thread_.setObjectName(QStringLiteral("scenario worker"));
  thread_.start();
  solver_threads_ = preview_solver_threads();
}

PreviewController::~PreviewController() {
  cancel_->latest.store(-1);
  cancel_->cancel.store(true);
  thread_.quit();
  thread_.wait();
}

int preview_solver_threads() { return std::max(1, worker_count() - 1); }

void PreviewController::set_library(const ClipLibraryPtr& library) {
  library_ = library;
  if (library_ && waiting_ && !busy()) {
    const PreviewSpec spec = *waiting_;
    waiting_.reset();
    send(spec);
  }
}

void PreviewController::request(const PreviewSpec& spec, Mode mode) {
  if (!library_ || (mode == Mode::queue && busy())) {
    waiting_ = spec;
    return;
  }
  waiting_.reset();
  send(spec);
}

void PreviewController::clear() {
  waiting_.reset();
  if (!busy()) return;
  ++generation_;
  cancel_->latest.store(generation_);
  cancel_->cancel.store(true);
  pending_ = 0;
  emit busy_changed(false);
}

void PreviewController::send(const PreviewSpec& spec) {
  const bool was_busy = busy();
  PreviewRequest r;
  r.generation = ++generation_;
  r.environment = spec.environment;
  r.library = library_;
  r.styles = spec.styles;
  r.coefficients = spec.coefficients;
  r.label = spec.label;
  r.start = spec.start;
  r.examples = spec.examples;
  r.style = spec.style;
  r.solver_threads = solver_threads_;
  // Order matters: latest first, then the flag, so the worker never clears a cancel meant for
  // the request it is about to start.
  cancel_->latest.store(r.generation);
  cancel_->cancel.store(true);
  pending_ = r.generation;
  error_.clear();
  ++sent_;
  emit request_preview(r);
  if (!was_busy) emit busy_changed(true);
}

void PreviewController::on_previewed(const PreviewResultPtr& result) {
  if (result->generation != generation_) return;  // superseded
  pending_ = 0;
  error_ = result->error;
  if (result->error.isEmpty()) {
    current_ = result;
    emit previewed(result);
    emit path_ready(result->path, result->clips, result->label);
  } else {
    emit failed(result->error);
  }
  if (waiting_ && library_) {
    const PreviewSpec spec = *waiting_;
    waiting_.reset();
    send(spec);
    return;
  }
  emit busy_changed(false);
}

}  // namespace styleirl::studio
