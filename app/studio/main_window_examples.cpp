// MainWindow's trim and split of examples (issue 18): the panel under the Examples dock's list,
// given the MDPs the window already has built (the preview's, the recorder's), and shown the
// example's environment when it needs one built.

#include "app/studio/drive_controller.h"
#include "app/studio/example_edit_panel.h"
#include "app/studio/examples_dock.h"
#include "app/studio/main_window.h"
#include "app/studio/preview_controller.h"

namespace styleirl::studio {

void MainWindow::create_example_panel() {
  auto mdp_for = [this](const QString& env) -> ScenarioMdpPtr {
    const PreviewResultPtr& r = preview_->current();
    if (r && r->mdp && r->environment == env) return r->mdp;
    const ScenarioMdpPtr& m = drive_->mdp();
    if (m && QString::fromStdString(m->environment().name) == env) return m;
    return nullptr;
  };
  example_panel_ = new ExampleEditPanel(mdp_for, examples_dock_);
  examples_dock_->set_edit_panel(example_panel_);
  connect(examples_dock_, &SectionDock::item_selected, example_panel_, [this](Section s, int row) {
    if (s == Section::examples) example_panel_->set_row(row);
  });
  connect(example_panel_, &ExampleEditPanel::need_environment, this,
          [this](const QString& env) { select_environment(env); });
  connect(preview_, &PreviewController::previewed, example_panel_, &ExampleEditPanel::mdp_ready);
  connect(example_panel_, &ExampleEditPanel::edited, examples_dock_, &SectionDock::select);
}

}  // namespace styleirl::studio
