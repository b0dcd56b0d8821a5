#pragma once
// The Help menu's windows: the shortcut sheet (every action with a shortcut, read from the
// actions themselves so it cannot drift) and About, with the licences of what the studio is
// built on and of the data it ships.

#include <QList>

class QAction;
class QWidget;

namespace styleirl::studio {

void show_shortcut_sheet(QWidget* parent, const QList<QAction*>& actions);
void show_about(QWidget* parent);
// The About text (HTML), for the dialog and the tests.
QString about_text();

}  // namespace styleirl::studio
