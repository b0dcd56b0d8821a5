#pragma once
// EnvironmentInspector: the inspector's panel for the shown environment. It lists the
// environment's items (obstacles, the goal, starts, floor tiles) and shows the selected one's
// numbers: centre x and z, width, depth and height of a box, the heading of a start (the
// desired direction in navigation), a tile's fall step; the bomb sequence of a bombardment
// corridor and the floor's warning steps. Each change goes through EnvironmentEditor::commit
// (one undo step per field while it is stepped; a value core refuses gives one message and the
// field shows the value that stays). With snapping on, positions and sizes step by the
// environment's cell.

#include <QWidget>

#include "app/studio/environment_editor.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QGroupBox;
class QSpinBox;

namespace styleirl::studio {

class EnvironmentInspector : public QWidget {
  Q_OBJECT

 public:
  explicit EnvironmentInspector(EnvironmentEditor* editor, QWidget* parent = nullptr);

  enum Field { kX, kZ, kWidth, kDepth, kHeight, kHeading, kDirection, kFallStep, kNumFields };
  QComboBox* item_box() const { return items_; }
  QDoubleSpinBox* field(Field f) const { return fields_[f]; }
  QSpinBox* fall_step_box() const { return fall_step_; }
  QCheckBox* snap_box() const { return snap_; }
  QSpinBox* period_box() const { return period_; }
  QSpinBox* fuse_box() const { return fuse_; }
  QSpinBox* warning_box() const { return warning_; }

 private:
  QGroupBox* make_item_box();
  QGroupBox* make_bomb_box();
  void refresh();
  void show_selection();
  void edit_field(Field f, double value);
  void edit_bombs();
  void edit_warning(int steps);

  EnvironmentEditor* editor_;
  QComboBox* items_ = nullptr;
  QFormLayout* item_form_ = nullptr;
  QDoubleSpinBox* fields_[kNumFields] = {};
  QSpinBox* fall_step_ = nullptr;
  QCheckBox* snap_ = nullptr;
  QGroupBox *item_group_ = nullptr, *bomb_group_ = nullptr, *floor_group_ = nullptr;
  QSpinBox *period_ = nullptr, *fuse_ = nullptr, *warning_ = nullptr;
  QDoubleSpinBox *blast_ = nullptr, *bomb_cell_ = nullptr, *ahead_ = nullptr;
  QComboBox* drop_ = nullptr;
  bool updating_ = false;
};

}  // namespace styleirl::studio
