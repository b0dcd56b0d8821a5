#include "app/studio/edit_environment.h"

#include "app/studio/project_document.h"

namespace styleirl::studio {

EditEnvironment::EditEnvironment(ProjectDocument* doc, int row, const ProjectItem& after,
                                 const QString& text, int merge_key)
    : QUndoCommand(text),
      doc_(doc),
      row_(row),
      before_(doc->data().environments.at(row)),
      after_(after),
      merge_key_(merge_key) {}

void EditEnvironment::redo() { doc_->replace_item(Section::environments, row_, after_); }
void EditEnvironment::undo() { doc_->replace_item(Section::environments, row_, before_); }

bool EditEnvironment::mergeWith(const QUndoCommand* other) {
  const auto* o = dynamic_cast<const EditEnvironment*>(other);
  if (!o || o->row_ != row_ || o->merge_key_ != merge_key_ || merge_key_ == 0) return false;
  after_ = o->after_;
  return true;
}

}  // namespace styleirl::studio
