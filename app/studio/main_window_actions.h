#pragma once
// The window's actions, with the platform's standard shortcuts (QKeySequence's standard keys:
// Ctrl+N, Ctrl+O, Ctrl+S, Ctrl+Shift+S, Ctrl+Z, Ctrl+Shift+Z, Ctrl+Q on Linux; Save As and
// Redo get Ctrl+Shift+S and Ctrl+Shift+Z where the platform has none). Undo and redo
// follow the open document's stack through a QUndoGroup.

#include <QAction>
#include <QList>
#include <QMenu>
#include <QUndoGroup>

#include "app/studio/main_window.h"

namespace styleirl::studio {

struct MainWindow::Actions {
  QAction *new_project = nullptr, *open = nullptr, *save = nullptr, *save_as = nullptr;
  QAction *open_demo = nullptr, *quit = nullptr, *undo = nullptr, *redo = nullptr;
  QAction *play = nullptr, *step = nullptr, *to_start = nullptr, *follow = nullptr;
  QAction* show_state = nullptr;
  QAction *reset_layout = nullptr, *shortcuts = nullptr, *about = nullptr;
  QMenu* recent = nullptr;
  QUndoGroup undo_group;

  void bind_undo(QUndoStack* stack) {
    if (!undo_group.stacks().contains(stack)) undo_group.addStack(stack);
    undo_group.setActiveStack(stack);
  }
  QList<QAction*> all() const {
    return {new_project, open, save,     save_as, open_demo,  quit,         undo,      redo,
            play,        step, to_start, follow,  show_state, reset_layout, shortcuts, about};
  }
};

}  // namespace styleirl::studio
