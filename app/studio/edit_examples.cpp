#include "app/studio/edit_examples.h"

#include <QCoreApplication>

#include "app/studio/project_document.h"

namespace styleirl::studio {

AddExamples::AddExamples(ProjectDocument* doc, QVector<ProjectItem> items, const QString& text)
    : QUndoCommand(text), doc_(doc), items_(std::move(items)) {}

void AddExamples::redo() {
  row_ = static_cast<int>(doc_->data().examples.size());
  doc_->insert_items(Section::examples, row_, items_);
}

void AddExamples::undo() {
  doc_->remove_items(Section::examples, row_, static_cast<int>(items_.size()));
}

DeleteExample::DeleteExample(ProjectDocument* doc, int row)
    : doc_(doc), row_(row), item_(doc->data().examples.at(row)) {
  setText(QCoreApplication::translate("EditExamples", "Delete example '%1'").arg(item_.name));
}

void DeleteExample::redo() { doc_->remove_items(Section::examples, row_, 1); }
void DeleteExample::undo() { doc_->insert_items(Section::examples, row_, {item_}); }

ReplaceExample::ReplaceExample(ProjectDocument* doc, int row, QVector<ProjectItem> after,
                               const QString& text)
    : QUndoCommand(text),
      doc_(doc),
      row_(row),
      before_(doc->data().examples.at(row)),
      after_(std::move(after)) {}

void ReplaceExample::redo() {
  doc_->remove_items(Section::examples, row_, 1);
  doc_->insert_items(Section::examples, row_, after_);
}

void ReplaceExample::undo() {
  doc_->remove_items(Section::examples, row_, static_cast<int>(after_.size()));
  doc_->insert_items(Section::examples, row_, {before_});
}

QUndoCommand* rename_example(ProjectDocument* doc, int row, const QString& name, QString* error) {
  auto tr = [](const char* t) { return QCoreApplication::translate("EditExamples", t); };
  const QVector<ProjectItem>& items = doc->data().examples;
  const QString trimmed = name.trimmed();
  QString why;
  if (row < 0 || row >= items.size()) {
    why = tr("there is no example %1").arg(row + 1);
  } else if (trimmed.isEmpty()) {
    why = tr("an example needs a name");
  } else {
    for (qsizetype k = 0; k < items.size(); ++k) {
      if (k != row && items[k].name == trimmed)
        why = tr("an example is already called '%1'").arg(trimmed);
    }
  }
  if (!why.isEmpty()) {
    if (error) *error = why;
    return nullptr;
  }
  ProjectItem after = items[row];
  after.name = trimmed;
  after.json.insert(QLatin1String("name"), trimmed);
  return new ReplaceExample(doc, row, {after},
                            tr("Rename example '%1' to '%2'").arg(items[row].name, trimmed));
}

}  // namespace styleirl::studio
