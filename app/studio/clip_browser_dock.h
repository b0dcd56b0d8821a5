#pragma once
// ClipBrowserDock: the motion library's clips with their tags, speed and turn; choosing one
// plays it in the viewport. Below, the motion graph's connections of the selected clip: the
// clips that may follow it (with the pose distance of the edge) and those it may follow.

#include <QDockWidget>

#include "app/studio/loaded_motion.h"

class QLabel;
class QLineEdit;
class QTreeWidget;

namespace styleirl::studio {

class ClipBrowserDock : public QDockWidget {
  Q_OBJECT

 public:
  explicit ClipBrowserDock(QWidget* parent = nullptr);
  int num_rows() const;
  int num_connections() const;
  void select_clip(int clip);

 public slots:
  void set_motion(const styleirl::studio::LoadedMotionPtr& motion);

 signals:
  void play_clip(int clip);

 private:
  void fill();
  void show_connections(int clip);

  LoadedMotionPtr motion_;
  QLineEdit* filter_;
  QTreeWidget* clips_;
  QLabel* graph_label_;
  QTreeWidget* connections_;
};

}  // namespace styleirl::studio
