#pragma once
// The Help menu's windows: the shortcut sheet (every action with a shortcut, read from the
// actions themselves so it cannot drift) and About, with the licences of what the studio is
// built on and of the data it ships.

#include <QList>
#include <QPair>

class QAction;
class QWidget;

namespace styleirl::studio {

// extra: more (what, keys) rows, such as Drive mode's bindings.
void show_shortcut_sheet(QWidget* parent, const QList<QAction*>& actions,
                         const QList<QPair<QString, QString>>& extra = {});
void show_about(QWidget* parent);
// The About text (HTML), for the dialog and the tests.
QString about_text();

}  // namespace styleirl::studio
