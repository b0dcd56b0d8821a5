// MainWindow's environment editing: the EnvironmentEditor on the viewport, its panel in the
// inspector, and where its messages go.

#include <QStatusBar>

#include "app/studio/drive_controller.h"
#include "app/studio/environment_editor.h"
#include "app/studio/environment_inspector.h"
#include "app/studio/environments_dock.h"
#include "app/studio/inspector_dock.h"
#include "app/studio/main_window.h"
#include "app/studio/studio_log.h"
#include "app/studio/viewport_widget.h"

namespace styleirl::studio {

void MainWindow::create_environment_editor() {
  env_editor_ = new EnvironmentEditor(viewport_, this);
  inspector_dock_->add_panel(new EnvironmentInspector(env_editor_, inspector_dock_));
  connect(env_editor_, &EnvironmentEditor::problem, log_, &StudioLog::warning);
  connect(env_editor_, &EnvironmentEditor::status, this,
          [this](const QString& text) { statusBar()->showMessage(text, 6000); });
  // The environments list was refilled: select the row again, which shows it in the viewport
  // and the inspector and previews it (the MDP built again, the examples replayed).
  connect(env_editor_, &EnvironmentEditor::show_row, environments_dock_, &SectionDock::select);
  connect(drive_, &DriveController::mode_changed, env_editor_, [this](DriveController::Mode m) {
    env_editor_->set_active(m != DriveController::Mode::drive);
  });
}

}  // namespace styleirl::studio
