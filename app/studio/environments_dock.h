#pragma once
// EnvironmentsDock: the project's environments (see section_dock.h).

#include "app/studio/section_dock.h"

namespace styleirl::studio {

class EnvironmentsDock : public SectionDock {
  Q_OBJECT

 public:
  explicit EnvironmentsDock(QWidget* parent = nullptr);

 protected:
  QString detail(const ProjectItem& item) const override;
  QString empty_text() const override;
};

}  // namespace styleirl::studio
