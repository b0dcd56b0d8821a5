#pragma once
// ExampleEditPanel: trimming and splitting the selected example, under the Examples dock's list
// (issue 18; as the paper sliced its minute-long bombardment examples). It shows the example's
// clips; Trim keeps clips "from" to "to" (1-based, both kept) and drops the rest at the start
// and the end; Split cuts it into two pieces after a clip. Each is one undo command
// (edit_examples.h), which replays the example in its environment's MDP so a piece that starts
// mid-way gets the start pose of the state it starts in.
//
// The MDP comes from whoever has it built (the window's mdp_for: the preview's or the
// recorder's); the panel never builds one. When none is at hand it asks for the environment to
// be shown (need_environment, which builds it on the preview's worker) and makes the edit when
// mdp_ready() says it is in.

#include <functional>
#include <optional>

#include <QPointer>
#include <QWidget>

#include "app/studio/project_document.h"
#include "app/studio/scenario_worker.h"

class QLabel;
class QPushButton;
class QSpinBox;

namespace styleirl::studio {

class ExampleEditPanel : public QWidget {
  Q_OBJECT

 public:
  // The built MDP of the environment called name, or null when none is at hand.
  using MdpFor = std::function<ScenarioMdpPtr(const QString& environment)>;

  ExampleEditPanel(MdpFor mdp_for, QWidget* parent = nullptr);
  void set_document(ProjectDocument* doc);
  // The example at row of the examples section (-1: none).
  void set_row(int row);
  int row() const { return row_; }

  QSpinBox* first_box() const { return first_; }
  QSpinBox* last_box() const { return last_; }
  QSpinBox* split_box() const { return split_; }
  QPushButton* trim_button() const { return trim_; }
  QPushButton* split_button() const { return split_button_; }
  QString status_text() const;
  bool waiting() const { return pending_.has_value(); }

  // Pushes the trim or split the boxes say (or waits for the MDP); false when it cannot be
  // done (the reason is shown).
  bool trim();
  bool split();

 public slots:
  // An MDP was built (a preview came in): a waiting edit is made if its environment is in.
  void mdp_ready();

 signals:
  // Show (and so build) this environment: a waiting edit needs its MDP.
  void need_environment(const QString& environment);
  // An edit was pushed; row is the example (or its first piece) to select.
  void edited(int row);

 private:
  struct Edit {
    QString example;  // its name, so a changed section cannot misdirect it
    bool split = false;
    int first = 0, last = 0, at = 0;  // 0-based clips [first, last); split after clip at
  };
  bool run(const Edit& e);
  void refresh();
  void show_status(const QString& text, bool error = false);

  MdpFor mdp_for_;
  QPointer<ProjectDocument> doc_;
  int row_ = -1;
  QStringList clips_;  // the selected example's clips
  std::optional<Edit> pending_;
  QLabel *title_ = nullptr, *range_ = nullptr, *status_ = nullptr;
  QSpinBox *first_ = nullptr, *last_ = nullptr, *split_ = nullptr;
  QPushButton *trim_ = nullptr, *split_button_ = nullptr;
};

}  // namespace styleirl::studio
