// MainWindow's actions and menus.

#include <QApplication>
#include <QMenuBar>
#include <QSettings>

#include "app/studio/blend_dock.h"
#include "app/studio/clip_browser_dock.h"
#include "app/studio/compare_dock.h"
#include "app/studio/drive_controller.h"
#include "app/studio/environment_editor.h"
#include "app/studio/environments_dock.h"
#include "app/studio/examples_dock.h"
#include "app/studio/export_menu.h"
#include "app/studio/help_dialogs.h"
#include "app/studio/inspector_dock.h"
#include "app/studio/log_dock.h"
#include "app/studio/main_window.h"
#include "app/studio/main_window_actions.h"
#include "app/studio/playback.h"
#include "app/studio/playback_bar.h"
#include "app/studio/preview_dock.h"
#include "app/studio/styles_dock.h"
#include "app/studio/undo_dock.h"
#include "app/studio/viewport_widget.h"

namespace styleirl::studio {

void MainWindow::create_actions() {
  Actions& a = *actions_;
  auto make = [this](const QString& text, const QKeySequence& key, auto slot) {
    auto* action = new QAction(text, this);
    action->setShortcut(key);
    action->setObjectName(text);
    connect(action, &QAction::triggered, this, slot);
    return action;
  };
  a.new_project = make(tr("&New Project"), QKeySequence::New, [this] {
    if (maybe_save()) new_project();
  });
  a.open = make(tr("&Open…"), QKeySequence::Open, [this] { open_dialog(); });
  a.save = make(tr("&Save"), QKeySequence::Save, [this] { save(); });
  // Desktops without a Save As binding (and plain X) still get Ctrl+Shift+S.
  const QKeySequence save_as_key = QKeySequence(QKeySequence::SaveAs).isEmpty()
                                       ? QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S)
                                       : QKeySequence(QKeySequence::SaveAs);
  a.save_as = make(tr("Save &As…"), save_as_key, [this] { save_as_dialog(); });
  a.open_demo = make(tr("Open the &Demo Project"), QKeySequence(), [this] {
    if (maybe_save()) open_demo();
  });
  a.quit = make(tr("&Quit"), QKeySequence::Quit, [this] { close(); });
  a.undo = a.undo_group.createUndoAction(this, tr("&Undo"));
  a.undo->setShortcut(QKeySequence::Undo);
  a.redo = a.undo_group.createRedoAction(this, tr("&Redo"));
  QList<QKeySequence> redo_keys = QKeySequence::keyBindings(QKeySequence::Redo);
  const QKeySequence ctrl_shift_z(Qt::CTRL | Qt::SHIFT | Qt::Key_Z);
  if (!redo_keys.contains(ctrl_shift_z)) redo_keys.prepend(ctrl_shift_z);
  a.redo->setShortcuts(redo_keys);
  a.play = make(tr("&Play / Pause"), QKeySequence(Qt::Key_Space), [this] { playback_->toggle(); });
  a.step =
      make(tr("&Step One Clip"), QKeySequence(Qt::Key_Period), [this] { playback_->step_clip(); });
  a.to_start = make(tr("Go to &Start"), QKeySequence(Qt::Key_Home), [this] { playback_->seek(0); });
  a.follow = make(tr("&Follow the Character"), QKeySequence(Qt::Key_F),
                  [this](bool on) { viewport_->set_follow(on); });
  a.follow->setCheckable(true);
  a.follow->setChecked(viewport_->follow());
  connect(viewport_, &ViewportWidget::follow_changed, a.follow, &QAction::setChecked);
  a.show_state = make(tr("Character &State"), QKeySequence(Qt::Key_S), [this](bool on) {
    viewport_->set_show_state(on);
    QSettings().setValue(QStringLiteral("view/show_state"), on);
  });
  a.show_state->setCheckable(true);
  a.show_state->setChecked(QSettings().value(QStringLiteral("view/show_state"), true).toBool());
  viewport_->set_show_state(a.show_state->isChecked());
  a.reset_layout = make(tr("&Reset Layout"), QKeySequence(), [this] { reset_layout(); });
  a.shortcuts = make(tr("&Keyboard Shortcuts"), QKeySequence(Qt::Key_F1), [this] {
    show_shortcut_sheet(this, menu_actions(), DriveController::bindings());
  });
  a.about = make(tr("&About StyleIRL Studio"), QKeySequence(), [this] { show_about(this); });
  connect(playback_, &Playback::playing_changed, a.play,
          [&a](bool playing) { a.play->setText(playing ? tr("&Pause") : tr("&Play")); });
  a.play->setText(tr("&Play"));
  for (QAction* action : a.all()) {
    action->setShortcutContext(Qt::WindowShortcut);
    addAction(action);
  }
}

QList<QAction*> MainWindow::menu_actions() const {
  return actions_->all() << drive_->record_action() << drive_->take_over_action()
                         << compare_dock_->toggle_action();
}

void MainWindow::create_menus() {
  Actions& a = *actions_;
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addActions({a.new_project, a.open});
  a.recent = file->addMenu(tr("Open &Recent"));
  file->addAction(a.open_demo);
  file->addSeparator();
  file->addActions({a.save, a.save_as});
  file->addMenu(new ExportMenu(
      this, [this] { return document()->data(); }, log_));
  file->addSeparator();
  file->addAction(a.quit);
  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  edit->addActions({a.undo, a.redo});
  edit->addSeparator();
  edit->addActions({drive_->rename_example_action(), drive_->delete_example_action()});
  env_editor_->fill_menu(menuBar()->addMenu(tr("E&nvironment")));
  QMenu* view = menuBar()->addMenu(tr("&View"));
  for (QDockWidget* d : std::initializer_list<QDockWidget*>{
           environments_dock_, examples_dock_, styles_dock_, inspector_dock_, preview_dock_,
           clips_dock_, undo_dock_, log_dock_}) {
    view->addAction(d->toggleViewAction());
  }
  view->addAction(playback_bar_->toggleViewAction());
  view->addSeparator();
  view->addActions({a.follow, a.show_state});
  view->addActions({compare_dock_->toggle_action(), compare_dock_->toggleViewAction()});
  add_overlay_actions(view);
  view->addAction(a.reset_layout);
  QMenu* play = menuBar()->addMenu(tr("&Playback"));
  play->addActions({a.play, a.step, a.to_start});
  play->addSeparator();
  play->addActions({drive_->record_action(), drive_->take_over_action()});
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addActions({a.shortcuts, a.about});
}

}  // namespace styleirl::studio
