#pragma once
// PreviewController: the UI thread's side of the scenario worker (as MotionController is of the
// motion worker). It owns the worker's thread and sends it preview requests: an environment of
// the project, one style or a blend of several, a start. Only the newest request's result is
// kept: each request bumps a generation; a request that supersedes cancels the running build or
// solve, one that queues (a blend slider moving) waits for it and replaces any request already
// waiting, so only the latest value is solved next. While a request is out, busy() is true.
// While a preview plays, solves run on solver_threads() threads (ThreadCap) so the renderer
// keeps its share of the cores.

#include <optional>

#include <QObject>
#include <QThread>

#include "app/studio/scenario_worker.h"

namespace styleirl::studio {

struct PreviewSpec {
  ProjectItem environment;
  std::vector<StyleEntry> styles;
  std::vector<double> coefficients;
  QString label;
  int start = 0;
  std::vector<NamedExample> examples;
  QString style;  // the previewed style, whose examples the overlay draws; empty for a blend
};

class PreviewController : public QObject {
  Q_OBJECT

 public:
  explicit PreviewController(QObject* parent = nullptr);
  ~PreviewController() override;

  bool busy() const { return pending_ != 0; }
  // The newest result that previewed (null before the first).
  const PreviewResultPtr& current() const { return current_; }
  const ClipLibraryPtr& library() const { return library_; }
  // Why the newest request previewed nothing; empty when it previewed or is still out.
  const QString& last_error() const { return error_; }
  QThread* worker_thread() { return &thread_; }
  int solver_threads() const { return solver_threads_; }
  void set_solver_threads(int n) { solver_threads_ = n; }
  int requests_sent() const { return sent_; }

  // The library previews are built on; a request made before it is in is sent when it comes.
  void set_library(const ClipLibraryPtr& library);
  enum class Mode { supersede, queue };
  void request(const PreviewSpec& spec, Mode mode = Mode::supersede);
  // Drops what is out and what waits (a project closed); the current preview stays.
  void clear();

 signals:
  void busy_changed(bool busy);
  void previewed(const styleirl::studio::PreviewResultPtr& result);
  void path_ready(const styleirl::studio::ClipPathPtr& path, const QVector<int>& clips,
                  const QString& label);
  void failed(const QString& message);

  // To the worker.
  void request_preview(const styleirl::studio::PreviewRequest& request);

 private:
  void send(const PreviewSpec& spec);
  void on_previewed(const PreviewResultPtr& result);

  QThread thread_;
  ScenarioWorker* worker_ = nullptr;  // lives on thread_, deleted when it finishes
  std::shared_ptr<PreviewCancel> cancel_ = std::make_shared<PreviewCancel>();
  ClipLibraryPtr library_;
  PreviewResultPtr current_;
  QString error_;
  std::optional<PreviewSpec> waiting_;  // sent when the library is in or the running one ends
  int generation_ = 0, pending_ = 0, sent_ = 0;
  int solver_threads_ = 0;
};

// The solver's threads while a preview plays: all cores but one (at least one).
int preview_solver_threads();

}  // namespace styleirl::studio
