#pragma once
// EditEnvironment: the undo command for one edit of an environment entry (an item moved,
// resized, added or deleted, a schedule changed): the entry before and after. Consecutive edits
// with the same merge key (one inspector field stepped, of the same item) merge into one undo
// step; a drag in the viewport is pushed once, when it ends.

#include <QUndoCommand>

#include "app/project/project_data.h"

namespace styleirl::studio {

class ProjectDocument;

class EditEnvironment : public QUndoCommand {
 public:
  // merge_key: 0 never merges; otherwise edits of row with the same key merge.
  EditEnvironment(ProjectDocument* doc, int row, const ProjectItem& after, const QString& text,
                  int merge_key = 0);
  void undo() override;
  void redo() override;
  int id() const override { return merge_key_ ? kId : -1; }
  bool mergeWith(const QUndoCommand* other) override;
  int row() const { return row_; }

  static constexpr int kId = 1700;

 private:
  ProjectDocument* doc_;
  int row_;
  ProjectItem before_, after_;
  int merge_key_;
};

}  // namespace styleirl::studio
