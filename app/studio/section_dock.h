#pragma once
// SectionDock: a list of one project section's entries (environments, examples or styles),
// each shown by its name and what it belongs to; selecting one tells the window, which shows it
// in the inspector (and, for an environment, in the viewport). The three docks are thin
// subclasses in their own files.

#include <QDockWidget>

#include "app/project/project_data.h"

class QListWidget;

namespace styleirl::studio {

class SectionDock : public QDockWidget {
  Q_OBJECT

 public:
  SectionDock(Section section, const QString& title, QWidget* parent = nullptr);
  void show_items(const QVector<ProjectItem>& items);
  int count() const;
  void select(int row);

 signals:
  void item_selected(styleirl::studio::Section section, int row);

 protected:
  // The grey text after an entry's name ("map", "on Obstacle map").
  virtual QString detail(const ProjectItem& item) const = 0;
  virtual QString empty_text() const = 0;

 private:
  Section section_;
  QListWidget* list_;
};

}  // namespace styleirl::studio
