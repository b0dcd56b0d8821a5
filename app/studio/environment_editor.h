#pragma once
// EnvironmentEditor: editing the shown environment in the viewport (Tiled's object tool). It
// holds the selection (an obstacle, the goal, a start or a floor tile) and turns the user's
// gestures into EditEnvironment commands on the document's undo stack:
// - a click on an item selects it; a drag moves it (Shift+drag moves its far corner: resizes),
//   pushed as one command when the drag ends; Delete removes the selected item; Escape cancels;
// - Add Obstacle / Add Start / Add Goal wait for a click on the ground and place it there;
// - New Environment makes an environment of a scenario kind;
// - the inspector's fields (EnvironmentInspector) commit through commit().
// Positions snap to the environment's cell (discretization.cell_m) while snapping is on (a
// preference). Every edit is checked by core's environment parser before it is pushed: one that
// makes the environment invalid gives one message (problem()) and changes nothing. Other
// gestures (orbit, pan, zoom, the ground) stay the viewport's.

#include <optional>

#include <QObject>
#include <QPointF>
#include <QPointer>

#include "app/studio/environment_edits.h"
#include "app/studio/project_document.h"
#include "render/camera.h"
#include "render/scene.h"

class QAction;
class QMenu;
class QMouseEvent;

namespace styleirl::studio {

class ViewportWidget;

class EnvironmentEditor : public QObject {
  Q_OBJECT

 public:
  EnvironmentEditor(ViewportWidget* viewport, QObject* parent = nullptr);

  void set_document(ProjectDocument* doc);
  // The project's environment at row is the one shown (-1: none). The selection is kept when
  // the row stays the same and still names an item.
  void set_environment(int row);
  // Editing in the viewport is off while driving or recording.
  void set_active(bool on) { active_ = on; }

  int row() const { return row_; }
  // The shown environment as core reads it; nothing when the entry does not parse.
  const std::optional<Environment>& environment() const { return env_; }
  // What the viewport shows: the environment with a drag's item where the mouse has it.
  const std::optional<Environment>& shown_environment() const {
    return drag_env_ ? drag_env_ : env_;
  }
  // The shown environment's entry as the project holds it (empty when none).
  QJsonObject document_json() const;
  EnvItemRef selection() const { return selection_; }
  void select(EnvItemRef ref);
  bool snapping() const { return snap_; }
  void set_snapping(bool on);
  // The grid positions snap to: the environment's cell, 0 when not snapping.
  double snap_step() const;

  // Pushes env (an edit of the shown environment's item ref) after checking it; false, with one
  // problem() message and nothing changed, when core refuses it.
  bool commit(const Environment& env, EnvItemRef ref, const QString& text, int merge_key = 0);
  bool commit_json(const QJsonObject& json, const QString& text, int merge_key = 0);
  bool delete_selection();
  // Places a new item at (x, z) (snapped) and selects it.
  bool place(EnvPart part, double x, double z);
  // Waits for a click on the ground to place part there (EnvPart::none: stop waiting).
  void begin_placing(EnvPart part);
  EnvPart placing() const { return placing_; }
  // Adds a new environment of kind to the project and shows it.
  bool new_environment(ScenarioKind kind);

  // The Environment menu's actions.
  void fill_menu(QMenu* menu);
  // Adds the starts, the selection's outline and the map's edge to a frame's scene.
  void decorate(render::Scene& scene) const;

 signals:
  void selection_changed(styleirl::studio::EnvItemRef ref);
  // A drag moved the selected item (not pushed yet: shown_environment() has it).
  void dragged();
  // The shown environment changed (another one, or an edit): the inspector shows it again.
  void environment_changed();
  // An edit that was refused, or an entry that cannot be edited.
  void problem(const QString& message);
  void status(const QString& message);
  // The environments section changed: the window shows row again (the list was refilled).
  void show_row(int row);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  struct Drag {
    EnvItemRef ref;
    Environment original;
    ItemGeometry start;
    float plane_y = 0;
    Eigen::Vector2f grab = Eigen::Vector2f::Zero();
    bool resize = false, moved = false;
  };
  // Viewport gestures (environment_edit_tool.cpp).
  bool mouse_press(QMouseEvent* e);
  bool mouse_move(QMouseEvent* e);
  bool mouse_release(QMouseEvent* e);
  render::Ray ray_at(const QPointF& pos) const;
  void show_shapes(const Environment& env);
  void on_section_changed(Section s);

  ViewportWidget* viewport_;
  QPointer<ProjectDocument> doc_;
  int row_ = -1;
  std::optional<Environment> env_;
  EnvItemRef selection_;
  std::optional<Drag> drag_;
  std::optional<Environment> drag_env_;
  std::optional<QPointF> empty_press_;  // a press on nothing: a click there deselects
  EnvPart placing_ = EnvPart::none;
  bool snap_ = true, active_ = true;
};

}  // namespace styleirl::studio

Q_DECLARE_METATYPE(styleirl::studio::EnvItemRef)
