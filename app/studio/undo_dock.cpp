#include "app/studio/undo_dock.h"

#include <QUndoView>

namespace styleirl::studio {

UndoDock::UndoDock(QWidget* parent) : QDockWidget(tr("Undo History"), parent) {
  setObjectName(QStringLiteral("UndoDock"));
  view_ = new QUndoView(this);
  view_->setEmptyLabel(tr("<opened>"));
  setWidget(view_);
}

void UndoDock::set_stack(QUndoStack* stack) { view_->setStack(stack); }

}  // namespace styleirl::studio
