#pragma once
// ChangeSettings: the undo command for an edit of the project's settings. Consecutive edits of
// the same setting (a spin box held down, a slider dragged) merge into one undo step.

#include <QUndoCommand>

#include "app/project/project_data.h"

namespace styleirl::studio {

class ProjectDocument;

// Which setting an edit changes; edits of one merge.
enum SettingId { kGridCell, kSpeed, kSeed, kClips, kShadows };

class ChangeSettings : public QUndoCommand {
 public:
  // setting_id names which setting changed (for merging); text is the undo history's label.
  ChangeSettings(ProjectDocument* doc, const ProjectSettings& after, int setting_id,
                 const QString& text);
  void undo() override;
  void redo() override;
  int id() const override { return 1000 + setting_id_; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  ProjectDocument* doc_;
  ProjectSettings before_, after_;
  int setting_id_;
};

}  // namespace styleirl::studio
