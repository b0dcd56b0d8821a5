#pragma once
// BlendDock: blending styles with sliders (Lee & Popovic 2010, Figure 1f). One row per style of
// the project: a check box takes it into the blend, a slider gives its share; the previewed
// weights are the chosen styles' unit weight vectors mixed by the slider values normalised to
// sum 1 (core/learn/blend.h, on the worker). While "Preview the blend" is on, every change
// re-solves warm on the worker and updates the preview live; a slider moved while a solve runs
// queues only its latest value. Every edit is an undo command (a slider's drag is one), and
// "Save Blend as Style" adds the blend's weights to the project as a new style.

#include <optional>

#include <QDockWidget>
#include <QPointer>
#include <QVector>

#include "app/studio/change_blend.h"
#include "app/studio/preview_controller.h"
#include "app/studio/preview_dock.h"
#include "app/studio/project_document.h"

class QCheckBox;
class QLabel;
class QPushButton;
class QSlider;
class QVBoxLayout;

namespace styleirl::studio {

class BlendDock : public QDockWidget {
  Q_OBJECT

 public:
  BlendDock(PreviewController* controller, QWidget* parent = nullptr);
  void set_document(ProjectDocument* doc);

  const BlendState& state() const { return state_; }
  // Shows a state and previews it (the undo commands call this).
  void apply_state(const BlendState& state);
  // Edits through the undo stack, as the widgets do.
  void edit(const BlendState& after, const QString& text, const QString& slider = {});
  // The blend the state previews; empty when it is off or no chosen style has a share.
  std::optional<BlendChoice> choice() const;
  QSlider* slider(const QString& style) const;
  QCheckBox* chooser(const QString& style) const;
  QCheckBox* on_box() const { return on_; }
  // Adds the previewed blend's weights as a style called name (one undo step); false with
  // *error set when the current preview is not this blend.
  bool save_as_style(const QString& name, QString* error);

 signals:
  // The preview should show this blend (nullopt: the style the preview dock chose); queue: a
  // slider moving, which waits for a running solve instead of cancelling it.
  void blend_changed(const std::optional<styleirl::studio::BlendChoice>& blend, bool queue);
  void problem(const QString& message);

 private:
  struct Row {
    QString style;
    QCheckBox* chooser;
    QSlider* slider;
    QLabel* value;
  };
  void rebuild();
  void show_state();
  void save_clicked();

  PreviewController* controller_;
  QPointer<ProjectDocument> doc_;
  BlendState state_;
  BlendState drag_start_;
  QCheckBox* on_ = nullptr;
  QVBoxLayout* rows_layout_ = nullptr;
  QVBoxLayout* body_layout_ = nullptr;
  QWidget* rows_widget_ = nullptr;
  QPushButton* save_ = nullptr;
  QVector<Row> rows_;
  bool updating_ = false;
};

}  // namespace styleirl::studio
