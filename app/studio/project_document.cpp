#include "app/studio/project_document.h"

#include <QFileInfo>

#include "app/project/project_file.h"

namespace styleirl::studio {

ProjectDocument::ProjectDocument(ProjectData data, QObject* parent)
    : QObject(parent), data_(std::move(data)) {
  connect(&undo_, &QUndoStack::cleanChanged, this,
          [this](bool) { emit modified_changed(is_modified()); });
}

ProjectDocument::~ProjectDocument() = default;

std::unique_ptr<ProjectDocument> ProjectDocument::open(const QString& path, bool as_copy,
                                                       QString* error) {
  ProjectRead read = read_project(path);
  if (!read.ok) {
    if (error) *error = read.error;
    return nullptr;
  }
  if (read.data.name.isEmpty()) read.data.name = QFileInfo(path).completeBaseName();
  auto doc = std::make_unique<ProjectDocument>(std::move(read.data));
  if (as_copy) {
    doc->unsaved_copy_ = true;
    return doc;
  }
  if (!doc->take_lock(path, error)) return nullptr;
  doc->file_path_ = QFileInfo(path).absoluteFilePath();
  return doc;
}

QString ProjectDocument::display_name() const {
  if (file_path_.isEmpty()) {
    return unsaved_copy_ ? tr("%1 (copy)").arg(data_.name) : data_.name;
  }
  return QFileInfo(file_path_).fileName();
}

bool ProjectDocument::is_modified() const { return unsaved_copy_ || !undo_.isClean(); }

bool ProjectDocument::take_lock(const QString& path, QString* error) {
  auto lock = std::make_unique<QLockFile>(path + QStringLiteral(".lock"));
  lock->setStaleLockTime(0);  // a lock outlives only its process, however long it runs
  if (!lock->tryLock(0)) {
    qint64 pid = 0;
    QString host, app;
    lock->getLockInfo(&pid, &host, &app);
    if (error) {
      *error = lock->error() == QLockFile::LockFailedError
                   ? tr("%1 is open in another StyleIRL Studio (process %2 on %3)")
                         .arg(path)
                         .arg(pid)
                         .arg(host)
                   : tr("%1: cannot create its lock file").arg(path);
    }
    return false;
  }
  lock_ = std::move(lock);
  return true;
}

bool ProjectDocument::save(const QString& path, QString* error) {
  const QString absolute = QFileInfo(path).absoluteFilePath();
  std::unique_ptr<QLockFile> old_lock;
  if (absolute != file_path_) {
    old_lock = std::move(lock_);
    if (!take_lock(absolute, error)) {
      lock_ = std::move(old_lock);
      return false;
    }
  }
  if (!write_project(data_, absolute, error)) {
    if (old_lock) lock_ = std::move(old_lock);  // the new path's lock is released with it
    return false;
  }
  const bool renamed = absolute != file_path_;
  file_path_ = absolute;
  unsaved_copy_ = false;
  undo_.setClean();
  emit modified_changed(is_modified());
  if (renamed) emit file_path_changed(file_path_);
  return true;
}

void ProjectDocument::apply_settings(const ProjectSettings& settings) {
  if (settings == data_.settings) return;
  data_.settings = settings;
  emit settings_changed(settings);
}

QVector<ProjectItem>& ProjectDocument::items(Section section) {
  switch (section) {
    case Section::environments:
      return data_.environments;
    case Section::examples:
      return data_.examples;
    case Section::styles:
      break;
  }
  return data_.styles;
}

void ProjectDocument::insert_items(Section section, int row, const QVector<ProjectItem>& items) {
  QVector<ProjectItem>& v = this->items(section);
  Q_ASSERT(row >= 0 && row <= v.size());
  for (qsizetype k = 0; k < items.size(); ++k) v.insert(row + k, items[k]);
  emit section_changed(section);
}

void ProjectDocument::remove_items(Section section, int row, int count) {
  QVector<ProjectItem>& v = items(section);
  Q_ASSERT(row >= 0 && count >= 0 && row + count <= v.size());
  v.remove(row, count);
  emit section_changed(section);
}

void ProjectDocument::replace_item(Section section, int row, const ProjectItem& item) {
  QVector<ProjectItem>& v = items(section);
  Q_ASSERT(row >= 0 && row < v.size());
  v[row] = item;
  emit section_changed(section);
}

}  // namespace styleirl::studio
