#include "app/studio/studio_paths.h"

#include <QDir>

namespace styleirl::studio {

QString assets_dir() {
  const QString env = qEnvironmentVariable("STYLEIRL_ASSETS_DIR");
  return env.isEmpty() ? QStringLiteral(STYLEIRL_ASSETS_DIR) : env;
}

QString demo_project_path() {
  return QDir(assets_dir()).filePath(QStringLiteral("projects/demo.styleirl"));
}

QString starter_motions_path() { return QDir(assets_dir()).filePath(QStringLiteral("motions")); }

}  // namespace styleirl::studio
