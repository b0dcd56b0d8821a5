#pragma once
// LearningDock: learning a style from the project's examples (Lee & Popovic 2010, Sections 4.2
// and 4.4). The scenario kind; its features with their formulas, each ticked to learn from it,
// in a list dragged (or moved with the arrow buttons) into the solver's tie-breaking priority;
// the algorithm (Convex AL by default, the AL variants for comparison) and iteration limit;
// Learn, Cancel and Compare algorithms; progress and the live plot of the best distance per
// iteration (DistancePlot). A finished Learn adds the style to the project (AddStyle); every
// choice is a project setting, changed through ChangeLearnSettings. The learning itself runs on
// the LearnController's worker thread.

#include <QDockWidget>
#include <QMap>
#include <QPointer>

#include "app/studio/learn_controller.h"
#include "app/studio/project_document.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTreeWidget;

namespace styleirl::studio {

class DistancePlot;

class LearningDock : public QDockWidget {
  Q_OBJECT

 public:
  explicit LearningDock(QWidget* parent = nullptr);
  void set_document(ProjectDocument* doc);

  LearnController* controller() const { return learn_; }
  DistancePlot* plot() const { return plot_; }
  QString scenario() const;  // the kind shown ("map"), empty when none
  // The examples ticked to learn from (of the scenario shown).
  QStringList checked_examples() const;
  // The features in the list's order (priority, top first) and the ticked ones.
  QStringList feature_order() const;
  QStringList checked_features() const;
  QString status_text() const;
  // Moves the feature at row from one step up (-1) or down (+1), as the arrow buttons do.
  void move_feature(int row, int step);
  void set_style_name(const QString& name);

  void learn();
  void compare();
  void cancel();

 signals:
  // A Learn ended (whether or not it gave a style).
  void learned(const styleirl::studio::LearnOutcome& outcome);

 private:
  QWidget* make_choices();
  QWidget* make_buttons();
  ProjectLearnJob job() const;
  void refresh_scenarios();
  void refresh_features();
  void refresh_examples();
  void on_example_changed();
  void describe_missing();
  void edit_choice(const FeatureChoice& choice, const QString& text);
  void on_item_changed();
  void on_reordered();
  void on_progress(const LearnProgress& p);
  void on_finished(const LearnOutcome& o);
  void on_busy(bool busy);
  void set_status(const QString& text, bool error = false);

  QPointer<ProjectDocument> doc_;
  LearnController* learn_;
  QComboBox* scenario_ = nullptr;
  QLabel* examples_ = nullptr;
  QListWidget* example_list_ = nullptr;
  QTreeWidget* features_ = nullptr;
  QComboBox* algorithm_ = nullptr;
  QSpinBox* max_iter_ = nullptr;
  QLineEdit* style_name_ = nullptr;
  QCheckBox* warm_ = nullptr;
  QPushButton *learn_button_ = nullptr, *cancel_button_ = nullptr, *compare_button_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* status_ = nullptr;
  QLabel* results_ = nullptr;
  DistancePlot* plot_ = nullptr;
  QCheckBox* log_ = nullptr;
  bool updating_ = false;
  bool comparing_ = false;
  QString learning_name_, learning_scenario_;
  QMap<QString, int> curves_;                                 // label -> plot curve
  QMap<QString, QPair<QStringList, QStringList>> described_;  // kind -> names, formulas
  QMap<QString, QString> describe_errors_;
  QStringList describing_;
};

}  // namespace styleirl::studio
