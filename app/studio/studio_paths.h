#pragma once
// Where the studio finds what it ships: the assets folder (the source tree's assets/, or
// $STYLEIRL_ASSETS_DIR when set), the demo project and the starter motion library in it.

#include <QString>

namespace styleirl::studio {

QString assets_dir();
QString demo_project_path();
QString starter_motions_path();

}  // namespace styleirl::studio
