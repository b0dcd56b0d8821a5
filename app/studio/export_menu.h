#pragma once
// File > Export: a style's weights, its controller for a game, and its previewed motion (BVH or
// glTF), written by app/project's exports (docs/formats.md). The user picks the style, the
// environment and the file; the export (loading the motion library, building the MDP, solving)
// runs on its own thread, never the UI thread, on a copy of the project's data, and its result
// comes back queued to the log. One export at a time.

#include <QMenu>
#include <QPointer>
#include <functional>

#include "app/project/project_data.h"
#include "app/studio/studio_log.h"

namespace styleirl::studio {

class ExportMenu : public QMenu {
  Q_OBJECT
 public:
  // snapshot gives the open project's data when an export starts.
  ExportMenu(QWidget* window, std::function<ProjectData()> snapshot, StudioLog* log);

  enum class Kind { weights, controller, motion };
  // Starts an export without asking (what the menu's dialogs end in); false, with a log warning,
  // while another runs. environment may be empty for weights (the style's default).
  bool run(Kind kind, const QString& style, const QString& environment, const QString& path);
  bool busy() const { return busy_; }

 signals:
  // After an export, on the UI thread: ok, and the log line that says what was written or why not.
  void finished(bool ok, const QString& message);

 private:
  void start(Kind kind);

  QPointer<QWidget> window_;
  std::function<ProjectData()> data_;
  StudioLog* log_;
  bool busy_ = false;
};

}  // namespace styleirl::studio
