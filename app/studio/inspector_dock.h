#pragma once
// InspectorDock: the selected entry's properties (read-only until core/scenario gives
// environments their editors) and the project's settings, each edit one undo command
// (ChangeSettings; a spin box held down merges into one step).

#include <QDockWidget>
#include <QJsonObject>
#include <QPointer>

#include "app/studio/project_document.h"

class QCheckBox;
class QDoubleSpinBox;
class QSpinBox;
class QTreeWidget;

namespace styleirl::studio {

class InspectorDock : public QDockWidget {
  Q_OBJECT

 public:
  explicit InspectorDock(QWidget* parent = nullptr);
  void set_document(ProjectDocument* doc);
  // Shows an entry's keys and values; an empty object clears the view.
  void show_item(const QString& title, const QJsonObject& json);

  // Adds a panel under the entry's properties, above the settings (the environment's editor).
  void add_panel(QWidget* panel);

  QDoubleSpinBox* grid_cell_box() const { return grid_cell_; }
  QDoubleSpinBox* speed_box() const { return speed_; }

 private:
  void show_settings(const ProjectSettings& s);
  void edit(int setting_id, const QString& text, ProjectSettings s);
  QWidget* make_settings_box();

  QPointer<ProjectDocument> doc_;
  QTreeWidget* item_view_ = nullptr;
  QDoubleSpinBox *grid_cell_ = nullptr, *speed_ = nullptr;
  QSpinBox *seed_ = nullptr, *clips_ = nullptr;
  QCheckBox* shadows_ = nullptr;
  bool updating_ = false;
};

}  // namespace styleirl::studio
