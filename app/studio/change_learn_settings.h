#pragma once
// ChangeLearnSettings: the undo command for an edit of the project's learning choices (a
// feature ticked, the priority reordered, the algorithm or iteration limit changed). Each edit
// is its own undo step, except that consecutive changes of the iteration limit merge.

#include <QUndoCommand>

#include "app/project/learn_settings.h"

namespace styleirl::studio {

class ProjectDocument;

class ChangeLearnSettings : public QUndoCommand {
 public:
  ChangeLearnSettings(ProjectDocument* doc, const LearnSettings& after, const QString& text,
                      bool mergeable = false);
  void undo() override;
  void redo() override;
  int id() const override { return mergeable_ ? 2101 : -1; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  void apply(const LearnSettings& s);
  ProjectDocument* doc_;
  LearnSettings before_, after_;
  bool mergeable_;
};

}  // namespace styleirl::studio
