#pragma once
// ExamplesDock: the project's examples (see section_dock.h).

#include <QMap>

#include "app/studio/section_dock.h"

namespace styleirl::studio {

class ExamplesDock : public SectionDock {
  Q_OBJECT

 public:
  explicit ExamplesDock(QWidget* parent = nullptr);
  // What the last preview of each example's environment found (name -> empty when it replays,
  // else why not); an example that no longer replays is flagged, never dropped. True when it
  // changed what the dock shows (then show_items again).
  bool set_replays(const QMap<QString, QString>& replays);
  // Puts panel (the trim and split controls) under the list.
  void set_edit_panel(QWidget* panel);

 protected:
  QString detail(const ProjectItem& item) const override;
  QString empty_text() const override;

 public:
  // "in map_crates, 12 step(s)" and, when it no longer replays, "— does not replay".
  QString detail_of(const ProjectItem& item) const { return detail(item); }

 private:
  QMap<QString, QString> replays_;
};

}  // namespace styleirl::studio
