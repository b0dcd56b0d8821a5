// MainWindow's scenario preview: the PreviewController (its worker builds, solves and bakes),
// the Preview dock, and what their results do to the playback, the log and the busy indicator.

#include <QProgressBar>

#include "app/studio/clip_browser_dock.h"
#include "app/studio/main_window.h"
#include "app/studio/motion_controller.h"
#include "app/studio/playback.h"
#include "app/studio/preview_controller.h"
#include "app/studio/preview_dock.h"
#include "app/studio/studio_log.h"
#include "app/studio/viewport_widget.h"

namespace styleirl::studio {

void MainWindow::create_preview() {
  preview_ = new PreviewController(this);
  preview_dock_ = new PreviewDock(preview_, this);
  addDockWidget(Qt::RightDockWidgetArea, preview_dock_);
  splitDockWidget(preview_dock_, clips_dock_, Qt::Vertical);
  connect(preview_, &PreviewController::busy_changed, this, &MainWindow::update_busy);
  connect(motion_, &MotionController::library_changed, preview_, [this](const LoadedMotionPtr& m) {
    preview_->set_library(m ? m->scenario_clips : nullptr);
  });
  connect(preview_, &PreviewController::path_ready, playback_, &Playback::set_path);
  connect(preview_, &PreviewController::path_ready, playback_, &Playback::play);
  connect(preview_, &PreviewController::previewed, this, [this](const PreviewResultPtr& r) {
    for (const QString& p : r->example_problems) log_->warning(p);
  });
  connect(preview_dock_, &PreviewDock::problem, log_, &StudioLog::error);
  // While a take plays the solver leaves the renderer a core; with nothing playing it takes all.
  preview_->set_solver_threads(0);
  connect(playback_, &Playback::playing_changed, preview_, [this](bool playing) {
    preview_->set_solver_threads(playing ? preview_solver_threads() : 0);
  });
}

void MainWindow::update_busy() { busy_->setVisible(motion_->busy() || preview_->busy()); }

}  // namespace styleirl::studio
