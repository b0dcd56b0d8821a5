#include "app/studio/styles_dock.h"

namespace styleirl::studio {

StylesDock::StylesDock(QWidget* parent) : SectionDock(Section::styles, tr("Styles"), parent) {
  setObjectName(QStringLiteral("StylesDock"));
}

QString StylesDock::detail(const ProjectItem& item) const {
  return item.json.value(QLatin1String("scenario")).toString();
}

QString StylesDock::empty_text() const { return tr("No styles yet"); }

}  // namespace styleirl::studio
