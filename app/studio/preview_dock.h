#pragma once
// PreviewDock: what the viewport previews. The environment comes from the environments dock;
// here the user picks the style (any style of the project: one whose features do not match the
// environment's scenario gets one message saying so) and the start (any of the environment's
// starts, whether or not an example was recorded there). Each change sends one request to the
// PreviewController; the dock shows what the last preview cost (build, solve, bake) and how
// many of the style's examples in this environment still replay.

#include <optional>

#include <QDockWidget>
#include <QPointer>

#include "app/studio/preview_controller.h"
#include "app/studio/project_document.h"

class QComboBox;
class QLabel;

namespace styleirl::studio {

// What the preview blends: styles by name and their coefficients (not yet normalised).
struct BlendChoice {
  QStringList styles;
  std::vector<double> coefficients;
};

// "blend of normal 30%, playful 70%": the shares normalised to sum 1.
QString blend_label(const BlendChoice& blend);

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
  // The project's styles changed (one added or removed): the list again, the choice kept.
  void refresh_styles();
  // Previews this blend instead of the chosen style (nullopt: the style again); queue: a slider
  // moving (PreviewController::Mode::queue).
  void set_blend(const std::optional<styleirl::studio::BlendChoice>& blend, bool queue);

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
  void request(PreviewController::Mode mode = PreviewController::Mode::supersede);
  // The project's examples recorded in spec's environment.
  void add_examples(PreviewSpec& spec) const;
  bool make_blend_spec(const BlendChoice& blend, PreviewSpec& spec, QString* problem) const;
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
  std::optional<BlendChoice> blend_;
};

}  // namespace styleirl::studio

Q_DECLARE_METATYPE(std::optional<styleirl::studio::BlendChoice>)
