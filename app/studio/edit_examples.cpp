#include "app/studio/edit_examples.h"

#include <QCoreApplication>

#include "app/studio/example_items.h"
#include "app/studio/project_document.h"
#include "core/scenario/examples.h"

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

namespace {

// The example of row replayed in mdp, or why not.
std::optional<Trajectory> replay(ProjectDocument* doc, int row, const ScenarioMdp& mdp,
                                 QString* error) {
  const QVector<ProjectItem>& items = doc->data().examples;
  if (row < 0 || row >= items.size()) {
    if (error)
      *error = QCoreApplication::translate("EditExamples", "there is no example %1").arg(row + 1);
    return std::nullopt;
  }
  const std::optional<ScenarioExample> ex = item_example(items[row], error);
  if (!ex) return std::nullopt;
  Result<Trajectory> t = encode_example(mdp, *ex);
  if (!t) {
    if (error) *error = QString::fromStdString(t.error());
    return std::nullopt;
  }
  t->steps.resize(ex->clips.size());  // without the goal's stay steps
  return *t;
}

// Steps [first, last) of t as an entry named name, keeping the original's other keys.
ProjectItem piece(const ProjectItem& original, const ScenarioMdp& mdp, const Trajectory& t,
                  int first, int last, const QString& name) {
  Trajectory part;
  part.steps.assign(t.steps.begin() + first, t.steps.begin() + last);
  ProjectItem item = example_item(decode_trajectory(mdp, part, name.toStdString()));
  QJsonObject json = original.json;
  for (auto it = item.json.begin(); it != item.json.end(); ++it) json.insert(it.key(), it.value());
  json.insert(QLatin1String("environment"), original.json.value(QLatin1String("environment")));
  item.json = json;
  return item;
}

}  // namespace

QUndoCommand* trim_example(ProjectDocument* doc, int row, const ScenarioMdp& mdp, int first,
                           int last, QString* error) {
  const std::optional<Trajectory> t = replay(doc, row, mdp, error);
  if (!t) return nullptr;
  const int n = static_cast<int>(t->steps.size());
  if (first < 0 || last > n || first >= last) {
    if (error) {
      *error = QCoreApplication::translate("EditExamples",
                                           "clips %1 to %2 are not a part of the %3 clips")
                   .arg(first + 1)
                   .arg(last)
                   .arg(n);
    }
    return nullptr;
  }
  const ProjectItem& item = doc->data().examples[row];
  return new ReplaceExample(
      doc, row, {piece(item, mdp, *t, first, last, item.name)},
      QCoreApplication::translate("EditExamples", "Trim example '%1' to clips %2-%3")
          .arg(item.name)
          .arg(first + 1)
          .arg(last));
}

QUndoCommand* split_example(ProjectDocument* doc, int row, const ScenarioMdp& mdp,
                            const std::vector<int>& at, QString* error) {
  const std::optional<Trajectory> t = replay(doc, row, mdp, error);
  if (!t) return nullptr;
  const int n = static_cast<int>(t->steps.size());
  std::vector<int> cuts = {0};
  for (int a : at) {
    if (a <= cuts.back() || a >= n) {
      if (error) {
        *error = QCoreApplication::translate(
                     "EditExamples",
                     "cannot split at clip %1: the cuts must increase within the %2 clips")
                     .arg(a)
                     .arg(n);
      }
      return nullptr;
    }
    cuts.push_back(a);
  }
  cuts.push_back(n);
  const ProjectItem& item = doc->data().examples[row];
  QVector<ProjectItem> others = doc->data().examples;
  others.remove(row);
  QVector<ProjectItem> pieces;
  for (size_t k = 0; k + 1 < cuts.size(); ++k) {
    QString name = item.name;
    for (int m = static_cast<int>(k) + 1; k > 0; ++m) {
      name = QStringLiteral("%1 %2").arg(item.name).arg(m);
      if (unused_name(others, name) == name) break;
    }
    pieces.push_back(piece(item, mdp, *t, cuts[k], cuts[k + 1], name));
    others.push_back(pieces.back());
  }
  return new ReplaceExample(
      doc, row, pieces,
      QCoreApplication::translate("EditExamples", "Split example '%1' into %2")
          .arg(item.name)
          .arg(pieces.size()));
}

}  // namespace styleirl::studio
