#include "app/studio/change_learn_settings.h"

#include "app/studio/project_document.h"

namespace styleirl::studio {

ChangeLearnSettings::ChangeLearnSettings(ProjectDocument* doc, const LearnSettings& after,
                                         const QString& text, bool mergeable)
    : QUndoCommand(text),
      doc_(doc),
      before_(doc->data().settings.learning),
      after_(after),
      mergeable_(mergeable) {}

void ChangeLearnSettings::apply(const LearnSettings& s) {
  ProjectSettings settings = doc_->data().settings;
  settings.learning = s;
  doc_->apply_settings(settings);
}

void ChangeLearnSettings::undo() { apply(before_); }
void ChangeLearnSettings::redo() { apply(after_); }

bool ChangeLearnSettings::mergeWith(const QUndoCommand* other) {
  const auto* o = dynamic_cast<const ChangeLearnSettings*>(other);
  if (!o || o->doc_ != doc_ || !mergeable_ || !o->mergeable_) return false;
  after_ = o->after_;
  return true;
}

}  // namespace styleirl::studio
