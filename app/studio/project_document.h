#pragma once
// ProjectDocument: one open project. It owns the authoring data and the undo stack every edit
// goes through (Tiled's Document); views observe it through its signals and never change the
// data themselves. The document is modified when its undo stack is not clean, or when it is a
// copy (the read-only demo) that has not been saved anywhere yet.
//
// A document that has a file holds a lock on it (QLockFile, "<file>.lock") so that a second
// running studio cannot edit the same project; open() refuses a project locked by a live
// process, naming it.

#include <memory>

#include <QLockFile>
#include <QObject>
#include <QUndoStack>

#include "app/project/project_data.h"

namespace styleirl::studio {

class ProjectDocument : public QObject {
  Q_OBJECT

 public:
  // An untitled document with data (no file, no lock).
  explicit ProjectDocument(ProjectData data, QObject* parent = nullptr);
  ~ProjectDocument() override;

  // Opens path. as_copy: keep no file name (the demo), so the first save asks where.
  // Returns nullptr with *error set on a file that cannot be read or is locked.
  static std::unique_ptr<ProjectDocument> open(const QString& path, bool as_copy, QString* error);

  const ProjectData& data() const { return data_; }
  QUndoStack* undo_stack() { return &undo_; }
  QString file_path() const { return file_path_; }
  // The name shown in the title: the file's base name, or the project's name for a copy.
  QString display_name() const;
  bool is_modified() const;

  // Saves to path (atomically) and takes it as the document's file, locking it. False with
  // *error set when the file cannot be locked or written; the document is then unchanged.
  bool save(const QString& path, QString* error);

  // Used by the undo commands only.
  void apply_settings(const ProjectSettings& settings);
  // Used by the undo commands only: a section's entries (rows in range, names unique).
  void insert_items(Section section, int row, const QVector<ProjectItem>& items);
  void remove_items(Section section, int row, int count);
  void replace_item(Section section, int row, const ProjectItem& item);

 signals:
  void settings_changed(const ProjectSettings& settings);
  void section_changed(styleirl::studio::Section section);
  void modified_changed(bool modified);
  void file_path_changed(const QString& path);

 private:
  bool take_lock(const QString& path, QString* error);
  QVector<ProjectItem>& items(Section section);

  ProjectData data_;
  QString file_path_;
  bool unsaved_copy_ = false;
  QUndoStack undo_;
  std::unique_ptr<QLockFile> lock_;
};

}  // namespace styleirl::studio
