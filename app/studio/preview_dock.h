#pragma once
// PreviewDock: what the viewport previews. The environment comes from the environments dock;
// here the user picks the style (any style of the project: one whose features do not match the
// environment's scenario gets one message saying so) and the start (any of the environment's
// starts, whether or not an example was recorded there). Each change sends one request to the
// PreviewController; the dock shows what the last preview cost (build, solve, bake) and how
// many of the style's examples in this environment still replay.

#include <QDockWidget>
#include <QPointer>

#include "app/studio/preview_controller.h"
#include "app/studio/project_document.h"

class QComboBox;
class QLabel;

namespace styleirl::studio {

class PreviewDock : public QDockWidget {
  Q_OBJECT

 public:
  PreviewDock(PreviewController* controller, QWidget* parent = nullptr);

  void set_document(ProjectDocument* doc);
  // Previews in the project's environment at row (the styles dock's choice kept if it fits).
  void set_environment(int row);
  // Previews the style of that name; false when the project has none.
  bool select_style(const QString& name);
  bool select_start(int start);

  QString environment_name() const;
  QString style_name() const;
  int start() const;
  QComboBox* style_box() const { return style_; }
  QComboBox* start_box() const { return start_; }
  QString status_text() const;
  // The request the current choice makes; false when there is nothing to preview.
  bool make_spec(PreviewSpec& spec, QString* problem) const;

 signals:
  // Something the user should read (a style that cannot be previewed here).
  void problem(const QString& message);

 private:
  void request();
  void show_result(const PreviewResultPtr& r);
  void show_failure(const QString& message);
  void fill_styles();

  PreviewController* controller_;
  QPointer<ProjectDocument> doc_;
  int environment_ = -1;
  QComboBox* style_ = nullptr;
  QComboBox* start_ = nullptr;
  QLabel* status_ = nullptr;
  bool updating_ = false;
};

}  // namespace styleirl::studio
