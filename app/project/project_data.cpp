#include "app/project/project_data.h"

#include <QSet>

namespace styleirl::studio {

const QVector<ProjectItem>& ProjectData::section(Section s) const {
  switch (s) {
    case Section::environments:
      return environments;
    case Section::examples:
      return examples;
    case Section::styles:
      break;
  }
  return styles;
}

ProjectData new_project(const QString& motion_library) {
  ProjectData d;
  d.name = QStringLiteral("Untitled");
  d.motion_library = motion_library;
  return d;
}

QString unused_name(const QVector<ProjectItem>& items, const QString& base) {
  QSet<QString> used;
  for (const ProjectItem& i : items) used.insert(i.name);
  if (!used.contains(base)) return base;
  for (int n = 2;; ++n) {
    const QString name = QStringLiteral("%1 %2").arg(base).arg(n);
    if (!used.contains(name)) return name;
  }
}

}  // namespace styleirl::studio
