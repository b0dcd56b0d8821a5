#pragma once
// UndoDock: the open project's undo history (QUndoView); clicking an entry goes back to it.

#include <QDockWidget>

class QUndoView;
class QUndoStack;

namespace styleirl::studio {

class UndoDock : public QDockWidget {
  Q_OBJECT

 public:
  explicit UndoDock(QWidget* parent = nullptr);
  void set_stack(QUndoStack* stack);

 private:
  QUndoView* view_;
};

}  // namespace styleirl::studio
