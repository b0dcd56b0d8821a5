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

QString unused_name(const QVector<ProjectItem>& items, const QString& base) {
  auto used = [&](const QString& n) {
    for (const ProjectItem& i : items) {
      if (i.name == n) return true;
    }
    return false;
  };
  QString name = base;
  for (int k = 2; used(name); ++k) name = QStringLiteral("%1 %2").arg(base).arg(k);
  return name;
}

}  // namespace styleirl::studio
