// MainWindow's Compare (issue 17) and the before/after of a refinement (issue 18): the
// CompareController (B's own scenario worker), the split CompareView in the window's centre,
// the Compare dock, and what their results do to the headers, the dock and the busy indicator.

#include <QAction>

#include "app/studio/blend_dock.h"
#include "app/studio/compare_controller.h"
#include "app/studio/compare_dock.h"
#include "app/studio/compare_view.h"
#include "app/studio/drive_controller.h"
#include "app/studio/example_edit_panel.h"
#include "app/studio/learning_dock.h"
#include "app/studio/main_window.h"
#include "app/studio/motion_controller.h"
#include "app/studio/playback.h"
#include "app/studio/preview_controller.h"
#include "app/studio/preview_dock.h"
#include "app/studio/refinement_tracker.h"
#include "app/studio/studio_log.h"
#include "app/studio/viewport_widget.h"

namespace styleirl::studio {

void MainWindow::create_compare() {
  compare_ = new CompareController(this);
  takeCentralWidget();  // the viewport, which the compare view takes into its left pane
  compare_view_ = new CompareView(viewport_, playback_, this);
  setCentralWidget(compare_view_);
  compare_dock_ = new CompareDock(compare_, this);
  tabifyDockWidget(blend_dock_, compare_dock_);
  preview_dock_->raise();
  addAction(compare_dock_->toggle_action());
  refinement_ = new RefinementTracker(this);

  connect(motion_, &MotionController::library_changed, compare_, [this](const LoadedMotionPtr& m) {
    compare_->set_library(m ? m->scenario_clips : nullptr);
    compare_view_->playback_b()->set_library_names(m ? m->clip_names : QStringList());
  });
  // B follows every request of the preview: its environment, start and examples (a style of
  // the environment's scenario when B's is of another).
  connect(preview_, &PreviewController::request_preview, compare_, [this](const PreviewRequest& r) {
    compare_dock_->show_a(r.style);
    compare_dock_->fit_scenario(r.environment.json.value(QLatin1String("scenario")).toString());
    compare_->follow(r);
  });
  connect(compare_dock_, &CompareDock::style_a_chosen, preview_dock_, &PreviewDock::select_style);
  connect(compare_, &CompareController::enabled_changed, compare_view_,
          &CompareView::set_comparing);
  connect(compare_, &CompareController::enabled_changed, compare_dock_, [this](bool on) {
    if (!on) return;
    compare_dock_->show();
    compare_dock_->raise();
  });
  connect(compare_, &CompareController::previewed, compare_view_, &CompareView::show_b);
  connect(compare_, &CompareController::failed, this, [this](const QString& message) {
    compare_view_->show_b(nullptr);
    log_->warning(tr("Compare: %1").arg(message));
  });
  for (auto signal : {&CompareController::enabled_changed, &CompareController::busy_changed}) {
    connect(compare_, signal, this, &MainWindow::update_compare);
  }
  connect(compare_, &CompareController::previewed, this, &MainWindow::update_compare);
  connect(compare_, &CompareController::failed, this, &MainWindow::update_compare);
  connect(compare_, &CompareController::style_changed, this, &MainWindow::update_compare);
  connect(preview_, &PreviewController::previewed, this, &MainWindow::update_compare);
  connect(compare_, &CompareController::busy_changed, this, &MainWindow::update_busy);
  connect(playback_, &Playback::path_changed, this, [this] {
    const PreviewResultPtr& a = preview_->current();
    compare_view_->set_a_is_preview(a && playback_->path() == a->path);
    update_compare();
  });
  // While a take plays, B's solver leaves the renderer its share too.
  connect(playback_, &Playback::playing_changed, compare_, [this](bool playing) {
    compare_->worker()->set_solver_threads(playing ? preview_solver_threads() : 0);
  });
  compare_->worker()->set_solver_threads(0);

  // Before and after a refinement: the re-learned style on the left, the weights from before
  // the correction on the right.
  connect(drive_->take_over_action(), &QAction::triggered, this, [this] {
    if (drive_->recording()) refinement_->taken_over(document(), preview_dock_->style_name());
  });
  connect(learning_dock_, &LearningDock::learned, this, [this](const LearnOutcome& o) {
    const std::optional<BeforeAfter> pair = refinement_->learned(document(), o);
    if (pair) show_before_after(*pair);
  });
}

void MainWindow::show_before_after(const BeforeAfter& pair) {
  compare_->add_snapshot(pair.before);
  compare_dock_->refresh();
  preview_dock_->select_style(pair.after);
  compare_dock_->select_b(pair.before.label);
  compare_dock_->toggle_action()->setChecked(true);
  log_->info(tr("Before and after the refinement: %1 on the left, %2 on the right")
                 .arg(pair.after, pair.before.label));
}

void MainWindow::bind_compare(ProjectDocument* doc) {
  compare_dock_->set_document(doc);
  example_panel_->set_document(doc);  // the trim and split panel (main_window_examples.cpp)
  refinement_->clear();
  auto apply = [this](const ProjectSettings& s) {
    compare_view_->viewport_b()->set_grid_cell(s.grid_cell_m);
    compare_view_->viewport_b()->set_shadows(s.shadows);
  };
  apply(doc->data().settings);
  connect(doc, &ProjectDocument::settings_changed, this, apply);
  connect(doc, &ProjectDocument::section_changed, this, [this](Section s) {
    if (s == Section::styles) compare_dock_->refresh();
  });
}

void MainWindow::update_compare() {
  const PreviewResultPtr& a = preview_->current();
  const PreviewResultPtr& b = compare_->current();
  const bool b_ready = compare_->ready_for(a);
  compare_view_->show_a(a);
  compare_view_->set_header_a(a ? tr("A · %1").arg(a->label) : tr("A · the preview"));
  QString header;
  if (!compare_->style()) {
    header = tr("B · choose a style in the Compare dock");
  } else if (!compare_view_->a_is_preview()) {
    header = tr("B · %1: shown beside the preview only").arg(compare_->style()->label);
  } else if (!compare_->last_error().isEmpty()) {
    header = tr("B · %1: %2").arg(compare_->style()->label, compare_->last_error());
  } else if (compare_->busy() || !b_ready) {
    header = tr("B · %1: solving…").arg(compare_->style()->label);
  } else {
    header = tr("B · %1").arg(b->label);
  }
  compare_view_->set_header_b(header);
  if (!compare_->last_error().isEmpty()) {
    compare_dock_->show_problem(compare_->last_error());
  } else {
    compare_dock_->show_results(a, b_ready ? b : nullptr);
  }
}

}  // namespace styleirl::studio
