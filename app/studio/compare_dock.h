#pragma once
// CompareDock: what Compare shows side by side (issue 17), and the before and after of a
// refinement (issue 18). The Compare action (C, View > Compare Side by Side) splits the
// viewport; here the user picks the left style (A: the preview's style, so the Preview dock
// and this one always agree) and the right one (B: any project style, or weights kept from
// before a refinement), swaps them, and reads how the two controllers differ: each rollout's
// length and whether it reached the goal, whether the policies differ, and the clip at which
// the two paths part.

#include <QDockWidget>
#include <QPointer>

#include "app/studio/compare_controller.h"
#include "app/studio/project_document.h"

class QAction;
class QComboBox;
class QLabel;
class QPushButton;

namespace styleirl::studio {

// "24 clips, 19.2 s, reaches the goal" for one side's rollout.
QString rollout_summary(const PreviewResult& r);
// How B differs from A: "The policies differ; the paths part at clip 4 (2.9 s)." or that they
// are the same.
QString comparison_summary(const PreviewResult& a, const PreviewResult& b);

// The features whose discounted sums along the two rollouts differ most (Lee & Popovic 2010,
// Eq. 6, along the one path shown): "jump 0.00 | 1.85", at most `count` lines, largest first.
QStringList feature_differences(const PreviewResult& a, const PreviewResult& b, int count = 4);

class CompareDock : public QDockWidget {
  Q_OBJECT

 public:
  CompareDock(CompareController* compare, QWidget* parent = nullptr);
  void set_document(ProjectDocument* doc);

  QAction* toggle_action() const { return toggle_; }
  QComboBox* style_a_box() const { return a_; }
  QComboBox* style_b_box() const { return b_; }
  QPushButton* swap_button() const { return swap_; }
  QString status_text() const;

  // Picks B by its label (a project style or a snapshot); false when there is none.
  bool select_b(const QString& label);
  // The preview's style changed (A); empty for a blend.
  void show_a(const QString& style);
  // The preview is of this scenario kind: B takes a style of it when its own is of another.
  void fit_scenario(const QString& scenario);
  // The project's styles or the snapshots changed: the lists again, the choices kept.
  void refresh();
  // What the two sides show now (either may be null while it is solving).
  void show_results(const PreviewResultPtr& a, const PreviewResultPtr& b);
  void show_problem(const QString& message);

 signals:
  // The user picked A: the preview should show that style.
  void style_a_chosen(const QString& style);

 private:
  void fill();
  void choose_b();
  void pick_default_b();
  void swap();

  CompareController* compare_;
  QPointer<ProjectDocument> doc_;
  QAction* toggle_ = nullptr;
  QComboBox *a_ = nullptr, *b_ = nullptr;
  QPushButton* swap_ = nullptr;
  QLabel* status_ = nullptr;
  bool updating_ = false;
};

}  // namespace styleirl::studio
