#pragma once
// The undo commands that edit the project's examples (issue 18): adding a recording's examples
// (one command for all its pieces), deleting, renaming, trimming and splitting one. Each keeps
// what it needs to undo itself; rows are positions in the examples section.

#include <QUndoCommand>
#include <QVector>

#include <vector>

#include "app/project/project_data.h"
#include "core/scenario/scenario_mdp.h"

namespace styleirl::studio {

class ProjectDocument;

// Adds items at the end of the examples section.
class AddExamples : public QUndoCommand {
 public:
  AddExamples(ProjectDocument* doc, QVector<ProjectItem> items, const QString& text);
  void undo() override;
  void redo() override;

 private:
  ProjectDocument* doc_;
  QVector<ProjectItem> items_;
  int row_ = 0;
};

class DeleteExample : public QUndoCommand {
 public:
  DeleteExample(ProjectDocument* doc, int row);
  void undo() override;
  void redo() override;

 private:
  ProjectDocument* doc_;
  int row_;
  ProjectItem item_;
};

// Replaces one entry by others (rename: one; trim: one shorter; split: two pieces).
class ReplaceExample : public QUndoCommand {
 public:
  ReplaceExample(ProjectDocument* doc, int row, QVector<ProjectItem> after, const QString& text);
  void undo() override;
  void redo() override;

 private:
  ProjectDocument* doc_;
  int row_;
  ProjectItem before_;
  QVector<ProjectItem> after_;
};

// A rename as a command, or nullptr with *error set (a row out of range, a name empty or
// taken by another example).
QUndoCommand* rename_example(ProjectDocument* doc, int row, const QString& name, QString* error);

// Trim and split replay the example in its environment's MDP (mdp must be that environment's),
// so a piece that starts mid-way gets the start pose of the state it starts in.
// Keeps clips [first, last) (0-based): at least one, within the example.
QUndoCommand* trim_example(ProjectDocument* doc, int row, const ScenarioMdp& mdp, int first,
                           int last, QString* error);
// Splits into pieces at the given clip indices (each inside, increasing): "name", "name 2", ...
// (as the paper sliced its minute-long examples).
QUndoCommand* split_example(ProjectDocument* doc, int row, const ScenarioMdp& mdp,
                            const std::vector<int>& at, QString* error);

}  // namespace styleirl::studio
