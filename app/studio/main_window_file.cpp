// MainWindow's File menu: new, open, save, save as, recent files and the unsaved-changes
// prompt.

#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>

#include "app/studio/main_window.h"
#include "app/studio/main_window_actions.h"
#include "app/studio/studio_log.h"
#include "app/studio/studio_paths.h"

namespace styleirl::studio {

namespace {
constexpr int kMaxRecent = 8;
const char* kRecentKey = "recent_files";
QString filter() { return MainWindow::tr("StyleIRL projects (*.styleirl)"); }
}  // namespace

bool MainWindow::open_project(const QString& path, bool as_copy) {
  // The bundled demo is read-only: it always opens as a copy.
  const QString demo = QFileInfo(demo_project_path()).canonicalFilePath();
  if (!demo.isEmpty() && QFileInfo(path).canonicalFilePath() == demo) as_copy = true;
  QString error;
  std::unique_ptr<ProjectDocument> doc = ProjectDocument::open(path, as_copy, &error);
  if (!doc) {
    show_error(tr("The project cannot be opened"), error);
    return false;
  }
  set_document(std::move(doc));
  if (!as_copy) add_recent(doc_->file_path());
  return true;
}

bool MainWindow::open_demo() { return open_project(demo_project_path(), true); }

void MainWindow::new_project() {
  set_document(
      std::make_unique<ProjectDocument>(::styleirl::studio::new_project(starter_motions_path())));
}

bool MainWindow::save_project_as(const QString& path) {
  QString error;
  if (!doc_->save(path, &error)) {
    show_error(tr("The project was not saved"), error);
    return false;
  }
  add_recent(doc_->file_path());
  log_->info(tr("Saved %1").arg(doc_->file_path()));
  return true;
}

bool MainWindow::save() {
  if (doc_->file_path().isEmpty()) return save_as_dialog();
  return save_project_as(doc_->file_path());
}

bool MainWindow::save_as_dialog() {
  QString path = QFileDialog::getSaveFileName(this, tr("Save Project As"), QString(), filter());
  if (path.isEmpty()) return false;
  if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".styleirl");
  return save_project_as(path);
}

void MainWindow::open_dialog() {
  if (!maybe_save()) return;
  const QString path = QFileDialog::getOpenFileName(this, tr("Open Project"), QString(), filter());
  if (!path.isEmpty()) open_project(path);
}

bool MainWindow::maybe_save() {
  if (!doc_ || !doc_->is_modified() || !interactive_) return true;
  const auto answer = QMessageBox::warning(
      this, tr("Unsaved changes"),
      tr("%1 has changes that are not saved. Save them first?").arg(doc_->display_name()),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Save) return save();
  return answer == QMessageBox::Discard;
}

void MainWindow::add_recent(const QString& path) {
  QSettings settings;
  QStringList recent = settings.value(QLatin1String(kRecentKey)).toStringList();
  recent.removeAll(path);
  recent.prepend(path);
  while (recent.size() > kMaxRecent) recent.removeLast();
  settings.setValue(QLatin1String(kRecentKey), recent);
  update_recent_menu();
}

void MainWindow::update_recent_menu() {
  QMenu* menu = actions_->recent;
  menu->clear();
  const QStringList recent = QSettings().value(QLatin1String(kRecentKey)).toStringList();
  for (const QString& path : recent) {
    QAction* a = menu->addAction(QFileInfo(path).fileName(), this, [this, path] {
      if (maybe_save()) open_project(path);
    });
    a->setToolTip(path);
    a->setEnabled(QFileInfo::exists(path));
  }
  menu->setEnabled(!recent.isEmpty());
}

QStringList recent_projects() {
  return QSettings().value(QLatin1String(kRecentKey)).toStringList();
}

}  // namespace styleirl::studio
