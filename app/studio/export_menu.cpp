#include "app/studio/export_menu.h"

#include <QFileDialog>
#include <QInputDialog>
#include <QPointer>
#include <QThread>

#include "app/project/project_exports.h"
#include "app/studio/helper_import.h"

namespace styleirl::studio {

namespace {

// Runs the export; the message says what was written, or why not.
std::pair<bool, QString> run_export(int kind, const ProjectData& data, const std::string& style,
                                    const std::string& environment, const std::string& path) {
  Result<ExportSource> source =
      prepare_export(data, style, environment, through_helper({}, default_import_options()).load);
  if (!source) return {false, QString::fromStdString(source.error())};
  std::string error;
  if (kind == 0) {
    Result<StyleWeights> w = export_weights(*source, path);
    if (!w) error = w.error();
  } else if (kind == 1) {
    Result<Controller> c = export_controller(*source, path);
    if (!c) error = c.error();
  } else {
    Result<MotionExport> m = export_motion(*source, 0, 40, path);
    if (!m) error = m.error();
  }
  if (!error.empty()) return {false, QString::fromStdString(error)};
  return {true, QString::fromStdString(path)};
}

}  // namespace

ExportMenu::ExportMenu(QWidget* window, std::function<ProjectData()> snapshot, StudioLog* log)
    : QMenu(tr("&Export"), window), window_(window), data_(std::move(snapshot)), log_(log) {
  addAction(tr("Style &Weights…"), this, [this] { start(Kind::weights); });
  addAction(tr("&Controller for a Game…"), this, [this] { start(Kind::controller); });
  addAction(tr("&Motion (BVH, glTF)…"), this, [this] { start(Kind::motion); });
}

void ExportMenu::start(Kind kind) {
  if (busy_) {
    log_->warning(tr("An export is running; wait for it to finish."));
    return;
  }
  const ProjectData project = data_();
  QStringList styles, environments;
  for (const ProjectItem& s : project.styles) styles << s.name;
  for (const ProjectItem& e : project.environments) environments << e.name;
  if (styles.isEmpty() || environments.isEmpty()) {
    log_->warning(tr("Export needs a style and an environment in the project."));
    return;
  }
  bool ok = false;
  const QString style =
      QInputDialog::getItem(window_, tr("Export"), tr("Style:"), styles, 0, false, &ok);
  if (!ok) return;
  const QString env = kind == Kind::weights
                          ? QString()
                          : QInputDialog::getItem(window_, tr("Export"), tr("Environment:"),
                                                  environments, 0, false, &ok);
  if (!ok) return;
  const QString filter =
      kind == Kind::motion ? tr("Motion (*.bvh *.gltf *.glb)") : tr("JSON (*.json)");
  const QString path = QFileDialog::getSaveFileName(window_, tr("Export"), QString(), filter);
  if (path.isEmpty()) return;
  run(kind, style, env, path);
}

bool ExportMenu::run(Kind kind, const QString& style, const QString& env, const QString& path) {
  if (busy_) {
    log_->warning(tr("An export is running; wait for it to finish."));
    return false;
  }
  const ProjectData project = data_();
  busy_ = true;
  log_->info(tr("Exporting style %1 to %2…").arg(style, path));
  // The worker holds a copy of the data and touches no UI object; the result is queued back.
  QPointer<ExportMenu> self(this);
  QThread* worker = QThread::create([self, kind, project, style, env, path] {
    const auto [done, message] = run_export(static_cast<int>(kind), project, style.toStdString(),
                                            env.toStdString(), path.toStdString());
    if (!self) return;
    QMetaObject::invokeMethod(
        self,
        [self, done = done, message = message] {
          ExportMenu* menu = self;
          if (!menu) return;
          menu->busy_ = false;
          if (done) {
            menu->log_->info(tr("Exported %1").arg(message));
          } else {
            menu->log_->error(tr("Export failed: %1").arg(message));
          }
          emit menu->finished(done, message);
        },
        Qt::QueuedConnection);
  });
  connect(worker, &QThread::finished, worker, &QObject::deleteLater);
  worker->start();
  return true;
}

}  // namespace styleirl::studio
