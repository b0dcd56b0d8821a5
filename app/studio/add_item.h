#pragma once
// AddItem: the undo command that adds an entry to a section of the project (a blend saved as a
// new style); undo removes it again.

#include <QUndoCommand>

#include "app/project/project_data.h"

namespace styleirl::studio {

class ProjectDocument;

class AddItem : public QUndoCommand {
 public:
  AddItem(ProjectDocument* doc, Section section, const ProjectItem& item, const QString& text);
  void undo() override;
  void redo() override;

 private:
  ProjectDocument* doc_;
  Section section_;
  ProjectItem item_;
  int row_;
};

}  // namespace styleirl::studio
