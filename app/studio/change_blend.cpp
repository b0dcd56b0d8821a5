#include "app/studio/change_blend.h"

#include "app/studio/blend_dock.h"

namespace styleirl::studio {

ChangeBlend::ChangeBlend(BlendDock* dock, const BlendState& before, const BlendState& after,
                         const QString& slider, const QString& text)
    : QUndoCommand(text), dock_(dock), before_(before), after_(after), slider_(slider) {}

void ChangeBlend::undo() { dock_->apply_state(before_); }
void ChangeBlend::redo() { dock_->apply_state(after_); }

bool ChangeBlend::mergeWith(const QUndoCommand* other) {
  const auto* o = dynamic_cast<const ChangeBlend*>(other);
  if (!o || o->slider_ != slider_) return false;
  after_ = o->after_;
  return true;
}

}  // namespace styleirl::studio
