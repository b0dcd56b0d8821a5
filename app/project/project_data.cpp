#include "app/project/project_data.h"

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

}  // namespace styleirl::studio
