#pragma once
// AddStyle: the undo command that adds a learned style to the project's styles section. The
// entry (style_entry) is a `styleirl-style/1` object (docs/scenarios.md: scenario, style,
// features, weights, distance, iterations, trained_on) with what the studio adds: its name,
// the algorithm, the features it was learned from, the examples, whether the answer is
// certified and why learning stopped.

#include <QUndoCommand>

#include "app/project/project_data.h"
#include "app/studio/learn_request.h"

namespace styleirl::studio {

class ProjectDocument;

// The style entry of an outcome (outcome.ok), named name, of scenario kind scenario.
ProjectItem style_entry(const LearnOutcome& outcome, const QString& name, const QString& scenario);
// name, or "name 2", "name 3", ... : the first not taken in the styles section.
QString unique_style_name(const ProjectData& data, const QString& name);

class AddStyle : public QUndoCommand {
 public:
  AddStyle(ProjectDocument* doc, ProjectItem style);
  void undo() override;
  void redo() override;

 private:
  ProjectDocument* doc_;
  ProjectItem style_;
  int row_;
};

}  // namespace styleirl::studio
