#include "app/studio/add_item.h"

#include "app/studio/project_document.h"

namespace styleirl::studio {

AddItem::AddItem(ProjectDocument* doc, Section section, const ProjectItem& item,
                 const QString& text)
    : QUndoCommand(text),
      doc_(doc),
      section_(section),
      item_(item),
      row_(static_cast<int>(doc->data().section(section).size())) {}

void AddItem::redo() { doc_->insert_items(section_, row_, {item_}); }
void AddItem::undo() { doc_->remove_items(section_, row_, 1); }

}  // namespace styleirl::studio
