#pragma once
// RefinementTracker: knows when a Learn refined a style (Lee & Popovic 2010, Section 4.4), so
// the window can show the style before and after the refinement side by side (issue 18). A
// Learn refines when the designer took over a preview of a style and recorded a correction
// since (the style previewed then is the "before"), or when the learner continued warm from
// an earlier Learn in this session (that Learn's style is the "before"). The before's weights
// are copied when they are taken, so deleting or undoing that style later changes nothing.

#include <optional>

#include <QObject>

#include "app/studio/compare_controller.h"
#include "app/studio/learn_request.h"

namespace styleirl::studio {

class ProjectDocument;

struct BeforeAfter {
  QString after;        // the project style the Learn added
  CompareStyle before;  // a snapshot: "normal (before refinement)"
};

class RefinementTracker : public QObject {
  Q_OBJECT

 public:
  using QObject::QObject;

  // A take-over began while the preview showed the project style called style.
  void taken_over(const ProjectDocument* doc, const QString& style);
  // A Learn ended (the style it added is the project's last): the pair to show when it refined
  // a style of its scenario, else nullopt.
  std::optional<BeforeAfter> learned(const ProjectDocument* doc, const LearnOutcome& outcome);
  void clear();

 private:
  std::optional<CompareStyle> taken_over_;    // the style previewed when the user took over
  std::optional<CompareStyle> last_learned_;  // the style the last Learn added
};

// The style entry of the project's style called name, or nullopt.
std::optional<CompareStyle> project_style(const ProjectDocument* doc, const QString& name);

}  // namespace styleirl::studio
