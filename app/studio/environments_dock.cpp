#include "app/studio/environments_dock.h"

#include <QJsonArray>

namespace styleirl::studio {

EnvironmentsDock::EnvironmentsDock(QWidget* parent)
    : SectionDock(Section::environments, tr("Environments"), parent) {
  setObjectName(QStringLiteral("EnvironmentsDock"));
}

QString EnvironmentsDock::detail(const ProjectItem& item) const {
  const QString scenario = item.json.value(QLatin1String("scenario")).toString();
  const qsizetype n = item.json.value(QLatin1String("obstacles")).toArray().size();
  return n > 0 ? tr("%1, %n obstacle(s)", nullptr, static_cast<int>(n)).arg(scenario) : scenario;
}

QString EnvironmentsDock::empty_text() const { return tr("No environments yet"); }

}  // namespace styleirl::studio
