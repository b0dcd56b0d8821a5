// MainWindow's scenario preview: the PreviewController (its worker builds, solves and bakes),
// the Preview dock, and what their results do to the playback, the log and the busy indicator.

#include <QAction>
#include <QMenu>
#include <QProgressBar>
#include <QSettings>

#include "app/studio/blend_dock.h"
#include "app/studio/clip_browser_dock.h"
#include "app/studio/compare_controller.h"
#include "app/studio/drive_controller.h"
#include "app/studio/environments_dock.h"
#include "app/studio/examples_dock.h"
#include "app/studio/learning_dock.h"
#include "app/studio/main_window.h"
#include "app/studio/motion_controller.h"
#include "app/studio/playback.h"
#include "app/studio/preview_controller.h"
#include "app/studio/preview_dock.h"
#include "app/studio/studio_log.h"
#include "app/studio/styles_dock.h"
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
  // The learner builds on the same clips, so it shares the preview's MDPs (mdp_cache.h).
  connect(motion_, &MotionController::library_changed, learning_dock_->controller(),
          &LearnController::set_motion);
  connect(preview_, &PreviewController::path_ready, playback_, &Playback::set_path);
  connect(preview_, &PreviewController::path_ready, playback_, &Playback::play);
  // What the preview plays in MDP terms: Take Over (T) records from its state at the moment
  // shown, and the viewport draws its bombs and floor tiles.
  connect(preview_, &PreviewController::path_ready, drive_, [this] {
    if (const PreviewResultPtr& r = preview_->current()) {
      drive_->set_shown_trajectory(r->mdp, r->trajectory);
    }
  });
  connect(preview_, &PreviewController::previewed, this, [this](const PreviewResultPtr& r) {
    viewport_->set_preview(r);
    for (const QString& p : r->example_problems) log_->warning(p);
    if (examples_dock_->set_replays(r->replays) && doc_) {
      examples_dock_->show_items(doc_->data().examples);
    }
  });
  connect(preview_dock_, &PreviewDock::problem, log_, &StudioLog::error);
  blend_dock_ = new BlendDock(preview_, this);
  tabifyDockWidget(preview_dock_, blend_dock_);
  preview_dock_->raise();
  connect(blend_dock_, &BlendDock::blend_changed, preview_dock_, &PreviewDock::set_blend);
  connect(blend_dock_, &BlendDock::problem, log_, &StudioLog::error);
  resizeDocks({environments_dock_, preview_dock_}, {260, 340}, Qt::Horizontal);
  // While a take plays the solver leaves the renderer a core; with nothing playing it takes all.
  preview_->set_solver_threads(0);
  connect(playback_, &Playback::playing_changed, preview_, [this](bool playing) {
    preview_->set_solver_threads(playing ? preview_solver_threads() : 0);
  });
}

void MainWindow::add_overlay_actions(QMenu* view) {
  // Each overlay is a checkable action, kept as a preference.
  struct Toggle {
    const char* key;
    QString text;
    bool OverlayToggles::*flag;
  };
  const Toggle toggles[] = {
      {"example_paths", tr("&Example Paths"), &OverlayToggles::example_paths},
      {"controller_path", tr("&Controller Path"), &OverlayToggles::controller_path},
      {"value_map", tr("&Value Heat Map"), &OverlayToggles::value_map}};
  OverlayToggles now = viewport_->overlays();
  for (const Toggle& t : toggles) {
    const QString key = QStringLiteral("view/overlay_%1").arg(QLatin1String(t.key));
    now.*t.flag = QSettings().value(key, now.*t.flag).toBool();
    QAction* action = view->addAction(t.text);
    action->setObjectName(QStringLiteral("Overlay_%1").arg(QLatin1String(t.key)));
    action->setCheckable(true);
    action->setChecked(now.*t.flag);
    auto flag = t.flag;
    connect(action, &QAction::toggled, this, [this, key, flag](bool on) {
      OverlayToggles o = viewport_->overlays();
      o.*flag = on;
      viewport_->set_overlays(o);
      QSettings().setValue(key, on);
    });
  }
  viewport_->set_overlays(now);
}

void MainWindow::bind_preview(ProjectDocument* doc) {
  preview_dock_->set_document(doc);
  blend_dock_->set_document(doc);
  motion_->set_wander_enabled(doc->data().styles.isEmpty());
  bind_compare(doc);
  // The section docks themselves are refreshed by set_document's connection.
  connect(doc, &ProjectDocument::section_changed, this, [this](Section s) {
    if (s == Section::styles) preview_dock_->refresh_styles();
  });
}

void MainWindow::update_busy() {
  busy_->setVisible(motion_->busy() || preview_->busy() || (compare_ && compare_->busy()));
}

}  // namespace styleirl::studio
