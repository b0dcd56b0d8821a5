#pragma once
// Autosave (issue 18, "never lose work"): while the open project has unsaved changes, a copy of
// it is written to the recovery folder every interval (two minutes by default) and whenever the
// application loses the focus, atomically (write_project's QSaveFile) and never over the
// designer's own file. Saving the project, or closing it unmodified, removes the copy. The
// copy is autosave-<name>-<hash of the file's path>.styleirl; an untitled project's is
// autosave-untitled-<pid>.styleirl.

#include <QObject>
#include <QPointer>
#include <QString>
#include <QTimer>

namespace styleirl::studio {

class ProjectDocument;

class Autosave : public QObject {
  Q_OBJECT

 public:
  // folder: where the copies go (recovery_folder()). Watches the application's focus.
  explicit Autosave(const QString& folder, QObject* parent = nullptr);

  void set_document(ProjectDocument* doc);
  void set_interval_ms(int ms) { timer_.setInterval(ms); }
  int interval_ms() const { return timer_.interval(); }
  // Where the copy of doc goes.
  QString copy_path(const ProjectDocument& doc) const;
  // Writes the copy now when the project has unsaved changes; false when there was nothing to
  // write or the write failed (reported once through failed()).
  bool save_now();

 signals:
  void saved(const QString& path);
  void failed(const QString& message);

 private:
  void on_modified(bool modified);

  QString folder_;
  QPointer<ProjectDocument> doc_;
  QTimer timer_;
  bool reported_ = false;
};

}  // namespace styleirl::studio
