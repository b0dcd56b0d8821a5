#pragma once
// Reading and writing `.styleirl` project files (`styleirl-project/1`, docs/formats.md).
// read_project refuses, with one message naming the file and what is wrong: a file that
// cannot be read, is not JSON, is another format or a newer version, or has a key of the
// wrong type or a value out of range. write_project replaces the file atomically (QSaveFile):
// a save that fails leaves the previous file as it was.

#include <QByteArray>
#include <QString>

#include "app/project/project_data.h"

namespace styleirl::studio {

inline constexpr const char* kProjectFormat = "styleirl-project/1";

struct ProjectRead {
  bool ok = false;
  ProjectData data;
  QString error;
};

// Relative paths in the file are resolved against base_dir.
ProjectRead parse_project(const QByteArray& bytes, const QString& base_dir);
ProjectRead read_project(const QString& path);

// The file's bytes; paths are written relative to base_dir.
QByteArray project_json(const ProjectData& data, const QString& base_dir);
// False with *error set when the file cannot be written.
bool write_project(const ProjectData& data, const QString& path, QString* error);

}  // namespace styleirl::studio
