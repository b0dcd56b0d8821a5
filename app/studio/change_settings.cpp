#include "app/studio/change_settings.h"

#include "app/studio/project_document.h"

namespace styleirl::studio {

ChangeSettings::ChangeSettings(ProjectDocument* doc, const ProjectSettings& after, int setting_id,
                               const QString& text)
    : QUndoCommand(text),
      doc_(doc),
      before_(doc->data().settings),
      after_(after),
      setting_id_(setting_id) {}

void ChangeSettings::undo() { doc_->apply_settings(before_); }
void ChangeSettings::redo() { doc_->apply_settings(after_); }

bool ChangeSettings::mergeWith(const QUndoCommand* other) {
  const auto* o = dynamic_cast<const ChangeSettings*>(other);
  if (!o || o->doc_ != doc_ || o->setting_id_ != setting_id_) return false;
  after_ = o->after_;
  return true;
}

}  // namespace styleirl::studio
