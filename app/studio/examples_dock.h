#pragma once
// ExamplesDock: the project's examples (see section_dock.h).

#include "app/studio/section_dock.h"

namespace styleirl::studio {

class ExamplesDock : public SectionDock {
  Q_OBJECT

 public:
  explicit ExamplesDock(QWidget* parent = nullptr);

 protected:
  QString detail(const ProjectItem& item) const override;
  QString empty_text() const override;
};

}  // namespace styleirl::studio
