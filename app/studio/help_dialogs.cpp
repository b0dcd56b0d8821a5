#include "app/studio/help_dialogs.h"

#include <QAction>
#include <QCoreApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QMessageBox>
#include <QTableWidget>
#include <QTextBrowser>
#include <QVBoxLayout>

namespace styleirl::studio {

namespace {
QString tr(const char* text) { return QCoreApplication::translate("Help", text); }
}  // namespace

void show_shortcut_sheet(QWidget* parent, const QList<QAction*>& actions,
                         const QList<QPair<QString, QString>>& extra) {
  QDialog dialog(parent);
  dialog.setWindowTitle(tr("Keyboard Shortcuts"));
  auto* table = new QTableWidget(&dialog);
  table->setColumnCount(2);
  table->setHorizontalHeaderLabels({tr("Action"), tr("Shortcut")});
  table->verticalHeader()->hide();
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  QList<QPair<QString, QString>> rows;
  for (QAction* a : actions) {
    if (a->shortcut().isEmpty()) continue;
    rows.append(
        {a->text().remove(QLatin1Char('&')), a->shortcut().toString(QKeySequence::NativeText)});
  }
  rows.append({tr("Orbit the camera"), tr("Left drag in the viewport")});
  rows.append({tr("Pan the camera"), tr("Right or middle drag")});
  rows.append({tr("Zoom"), tr("Mouse wheel")});
  rows.append({tr("Pick what is under the cursor"), tr("Left click")});
  rows.append(extra);
  table->setRowCount(static_cast<int>(rows.size()));
  for (int i = 0; i < rows.size(); ++i) {
    table->setItem(i, 0, new QTableWidgetItem(rows[i].first));
    table->setItem(i, 1, new QTableWidgetItem(rows[i].second));
  }
  table->resizeColumnsToContents();
  table->horizontalHeader()->setStretchLastSection(true);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, &dialog);
  QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  auto* layout = new QVBoxLayout(&dialog);
  layout->addWidget(table);
  layout->addWidget(buttons);
  dialog.resize(520, 520);
  dialog.exec();
}

QString about_text() {
  return tr("<h3>StyleIRL Studio %1</h3>"
            "<p>Teach a game character a behaviour style from a handful of examples, after Lee "
            "&amp; Popović, <i>Learning Behavior Styles with Inverse Reinforcement Learning</i> "
            "(SIGGRAPH 2010).</p>"
            "<h4>Built on</h4><ul>"
            "<li><b>Qt %2</b> — GNU LGPL version 3 (The Qt Company and contributors).</li>"
            "<li><b>Qhull</b> — the Qhull licence (C.B. Barber and The Geometry Center), a "
            "permissive licence asking that Qhull be credited.</li>"
            "<li><b>Assimp</b> — 3-clause BSD licence (the assimp team).</li>"
            "<li><b>Eigen</b> — Mozilla Public License 2.0.</li>"
            "<li><b>SDL2</b> — zlib licence (Sam Lantinga and contributors).</li>"
            "<li><b>nlohmann/json</b> — MIT licence (Niels Lohmann).</li></ul>"
            "<h4>Data it ships</h4>"
            "<p>The starter motion library (assets/motions) and the demo project are made by "
            "StyleIRL's own generator and are part of StyleIRL; no motion capture is "
            "included.</p>")
      .arg(QCoreApplication::applicationVersion(), QLatin1String(qVersion()));
}

void show_about(QWidget* parent) {
  QMessageBox box(parent);
  box.setWindowTitle(tr("About StyleIRL Studio"));
  box.setTextFormat(Qt::RichText);
  box.setText(about_text());
  box.exec();
}

}  // namespace styleirl::studio
