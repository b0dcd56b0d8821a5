#pragma once
// LogDock: the log's messages, newest last, warnings and errors marked.

#include <QDockWidget>

#include "app/studio/studio_log.h"

class QListWidget;

namespace styleirl::studio {

class LogDock : public QDockWidget {
  Q_OBJECT

 public:
  LogDock(StudioLog* log, QWidget* parent = nullptr);
  int count() const;
  QString text(int row) const;

 private:
  QListWidget* list_;
};

}  // namespace styleirl::studio
