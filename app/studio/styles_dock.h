#pragma once
// StylesDock: the project's styles (see section_dock.h).

#include "app/studio/section_dock.h"

namespace styleirl::studio {

class StylesDock : public SectionDock {
  Q_OBJECT

 public:
  explicit StylesDock(QWidget* parent = nullptr);

 protected:
  QString detail(const ProjectItem& item) const override;
  QString empty_text() const override;
};

}  // namespace styleirl::studio
