#pragma once
// The project's authoring data, as the document holds it and the file stores it
// (docs/formats.md, `styleirl-project/1`). Environments, examples and styles are kept as the
// JSON objects the file gives (each with a unique "name"), so keys the studio does not know yet
// survive a load and a save untouched; core/scenario will give them types.

#include <QJsonObject>
#include <QString>
#include <QVector>

#include "app/project/learn_settings.h"

namespace styleirl::studio {

// Settings that belong to the project (undoable; preferences live in QSettings instead).
struct ProjectSettings {
  double grid_cell_m = 0.5;     // the ground grid's cell, metres (0.05 .. 10)
  double playback_speed = 1.0;  // the clock's rate (0.05 .. 4)
  int wander_seed = 1;          // the preview's walk over the motion graph
  int wander_clips = 24;        // its length in clips (1 .. 1000)
  bool shadows = true;
  LearnSettings learning;  // features, priority and algorithm (learn_settings.h)
  bool operator==(const ProjectSettings&) const = default;
};

// An entry of the environments, examples or styles section: its name and the whole object.
struct ProjectItem {
  QString name;
  QJsonObject json;  // includes "name"
  bool operator==(const ProjectItem&) const = default;
};

enum class Section { environments, examples, styles };

struct ProjectData {
  QString name;
  // The motion library: a directory or file of motions (core/motion's collect_motion_files),
  // held as an absolute path; the file stores it relative to the project's folder.
  QString motion_library;
  bool segment_clips = true;
  bool mirror_clips = false;
  double graph_threshold_m = 0.1;
  QVector<ProjectItem> environments, examples, styles;
  ProjectSettings settings;

  const QVector<ProjectItem>& section(Section s) const;
  bool operator==(const ProjectData&) const = default;
};

// An untitled project: the given motion library, no environments, default settings.
ProjectData new_project(const QString& motion_library);

// A name no entry of items uses: base, else "base 2", "base 3", ...
QString unused_name(const QVector<ProjectItem>& items, const QString& base);

}  // namespace styleirl::studio
