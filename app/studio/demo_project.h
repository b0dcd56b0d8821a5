#pragma once
// The bundled demo project, made from what assets/ ships: every environment of
// assets/environments, and every style of assets/styles with its examples, so a new user sees a
// style moving at once. `styleirl-studio --write-demo FILE` writes it (the committed
// assets/projects/demo.styleirl is that file, and a test fails when it is stale); the
// entries' shapes are in docs/formats.md (`styleirl-project/1`).

#include <QString>

#include "app/project/project_data.h"

namespace styleirl::studio {

struct DemoProject {
  bool ok = false;
  ProjectData data;
  QString error;  // the file at fault
};

// From assets_dir's environments/, styles/ and motions/.
DemoProject make_demo_project(const QString& assets_dir);

// Writes make_demo_project(assets_dir()) to path; false with *error set when it fails.
bool write_demo_project(const QString& path, QString* error);

}  // namespace styleirl::studio
