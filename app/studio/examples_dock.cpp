#include "app/studio/examples_dock.h"

#include <QJsonArray>

namespace styleirl::studio {

ExamplesDock::ExamplesDock(QWidget* parent)
    : SectionDock(Section::examples, tr("Examples"), parent) {
  setObjectName(QStringLiteral("ExamplesDock"));
}

QString ExamplesDock::detail(const ProjectItem& item) const {
  const QString env = item.json.value(QLatin1String("environment")).toString();
  const qsizetype steps = item.json.value(QLatin1String("clips")).toArray().size();
  return tr("in %1, %n step(s)", nullptr, static_cast<int>(steps)).arg(env);
}

QString ExamplesDock::empty_text() const { return tr("No examples yet"); }

}  // namespace styleirl::studio
