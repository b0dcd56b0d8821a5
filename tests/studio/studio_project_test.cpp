// Projects in the window: save and reopen lose nothing, a corrupt or newer file and a refused
// save give a message and leave the good file alone, a missing motion library is named, a
// locked project is refused, and unsaved changes are asked about.
// Under Xvfb (a real X server and Mesa's OpenGL); preferences go to a temporary folder.

// The studio as a user meets it, under Xvfb (a real X server and Mesa's OpenGL): the demo
// project opens and plays, the viewport really draws the character, play and step move it,
// projects save and reopen whole, and bad files give a message without losing anything.
// Preferences go to a temporary folder (XDG_CONFIG_HOME), never the user's.

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QJsonArray>
#include <QPushButton>
#include <QSet>
#include <QSignalSpy>
#include <QSlider>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

#include <Eigen/Geometry>

#include "app/project/project_file.h"
#include "app/studio/clip_browser_dock.h"
#include "app/studio/help_dialogs.h"
#include "app/studio/inspector_dock.h"
#include "app/studio/main_window.h"
#include "app/studio/motion_controller.h"
#include "app/studio/playback.h"
#include "app/studio/playback_bar.h"
#include "app/studio/studio_app.h"
#include "app/studio/studio_log.h"
#include "app/studio/studio_paths.h"
#include "app/studio/viewport_widget.h"
#include "render/scene_builder.h"
#include "tests/studio/gui_test_util.h"

using namespace styleirl::studio;
using namespace styleirl::studio::testing;

class StudioProjectTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<MainWindow> window_;
  QTemporaryDir dir_;

 private slots:
  void cleanup() { window_.reset(); }

  void saveAndReopenLoseNothing() {
    ProjectData d = new_project(starter_motions_path());
    d.name = QStringLiteral("Round trip");
    d.environments.push_back(
        {QStringLiteral("Map"),
         QJsonObject{{"name", "Map"},
                     {"scenario", "map"},
                     {"obstacles",
                      QJsonArray{QJsonObject{
                          {"min", QJsonArray{1, 1}}, {"max", QJsonArray{2, 2}}, {"height", 0.8}}}},
                     {"not_yet_known", "kept"}}});
    d.examples.push_back(
        {QStringLiteral("E"),
         QJsonObject{{"name", "E"}, {"environment", "Map"}, {"clips", QJsonArray{1, 2, 3}}}});
    d.styles.push_back(
        {QStringLiteral("S"),
         QJsonObject{{"name", "S"}, {"scenario", "map"}, {"weights", QJsonArray{1.5, -2}}}});
    QString error;
    const QString first = dir_.filePath(QStringLiteral("first.styleirl"));
    QVERIFY(write_project(d, first, &error));
    window_ = std::make_unique<MainWindow>();
    window_->set_interactive(false);
    QVERIFY(window_->open_project(first));
    QVERIFY(!window_->isWindowModified());
    window_->findChild<InspectorDock*>()->speed_box()->setValue(2.0);
    QVERIFY(window_->document()->is_modified());
    const QString second = dir_.filePath(QStringLiteral("second.styleirl"));
    QVERIFY(window_->save_project_as(second));
    QVERIFY(!window_->document()->is_modified());
    QCOMPARE(window_->document()->file_path(), second);
    QCOMPARE(recent_projects().front(), second);
    d.settings.playback_speed = 2.0;
    window_.reset();  // closes the project and frees its lock
    window_ = std::make_unique<MainWindow>();
    window_->set_interactive(false);
    QVERIFY(window_->open_project(second));
    QVERIFY(window_->document()->data() == d);
    QCOMPARE(window_->document()->data().environments[0].json.value("not_yet_known").toString(),
             QStringLiteral("kept"));
  }

  void corruptFileGivesAMessageAndLosesNothing() {
    ProjectData d = new_project(starter_motions_path());
    d.name = QStringLiteral("Good");
    QString error;
    const QString good = dir_.filePath(QStringLiteral("good.styleirl"));
    QVERIFY(write_project(d, good, &error));
    QFile f(good);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray good_bytes = f.readAll();
    f.close();
    window_ = std::make_unique<MainWindow>();
    window_->set_interactive(false);
    window_->show();
    QVERIFY(window_->open_project(good));
    const QString corrupt = write_file(dir_, QStringLiteral("corrupt.styleirl"),
                                       good_bytes.left(good_bytes.size() / 2));
    QVERIFY(!window_->open_project(corrupt));
    QVERIFY(window_->error_box() && window_->error_box()->isVisible());
    QVERIFY(window_->error_box()->text().contains(corrupt));
    QVERIFY(window_->error_box()->text().contains(QStringLiteral("not valid JSON")));
    QCOMPARE(window_->document()->file_path(), good);  // the good project is still open
    // A newer version is refused the same way.
    const QString newer =
        write_file(dir_, QStringLiteral("newer.styleirl"),
                   QByteArray(good_bytes).replace("styleirl-project/1", "styleirl-project/9"));
    QVERIFY(!window_->open_project(newer));
    QVERIFY(window_->last_error().contains(QStringLiteral("newer")));
    // A save the disk refuses (a file where its folder should be) names the path and leaves
    // the open project's file alone.
    write_file(dir_, QStringLiteral("blocker"), "x");
    QVERIFY(!window_->save_project_as(dir_.filePath(QStringLiteral("blocker/p.styleirl"))));
    QVERIFY(window_->last_error().contains(QStringLiteral("blocker")));
    QCOMPARE(window_->document()->file_path(), good);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), good_bytes);
  }

  void aMissingMotionLibraryIsNamed() {
    ProjectData d = new_project(dir_.filePath(QStringLiteral("no-such-motions")));
    QString error;
    const QString path = dir_.filePath(QStringLiteral("nomotion.styleirl"));
    QVERIFY(write_project(d, path, &error));
    window_ = std::make_unique<MainWindow>();
    window_->set_interactive(false);
    window_->show();
    QVERIFY(window_->open_project(path));  // the project opens; its motion does not
    QTRY_VERIFY_WITH_TIMEOUT(!window_->motion()->busy(), 30000);
    QCOMPARE(window_->log()->num_warnings(), 1);
    QVERIFY(!window_->playback()->path());
    QVERIFY(window_->statusBar()->currentMessage().contains(QStringLiteral("no-such-motions")));
    QFile log_file(window_->log()->file_path());  // the log file has it too
    QVERIFY(log_file.open(QIODevice::ReadOnly));
    QVERIFY(log_file.readAll().contains("no-such-motions"));
    const ColourCount n = count_limb_colours(window_->viewport()->grabFramebuffer());
    QCOMPARE(n.left + n.right, 0);  // the ground, and no character
    // After a project whose library loads, one whose library is missing shows none of it.
    QVERIFY(window_->open_demo());
    QTRY_VERIFY_WITH_TIMEOUT(window_->playback()->path() != nullptr, 90000);
    QVERIFY(window_->open_project(path));
    QTRY_VERIFY_WITH_TIMEOUT(!window_->motion()->busy(), 30000);
    QVERIFY(!window_->playback()->path());
    QVERIFY(!window_->motion()->motion());
    QCOMPARE(window_->clip_browser()->num_rows(), 0);
  }

  void aLockedProjectIsRefused() {
    ProjectData d = new_project(starter_motions_path());
    QString error;
    const QString path = dir_.filePath(QStringLiteral("locked.styleirl"));
    QVERIFY(write_project(d, path, &error));
    std::unique_ptr<ProjectDocument> first = ProjectDocument::open(path, false, &error);
    QVERIFY(first);
    std::unique_ptr<ProjectDocument> second = ProjectDocument::open(path, false, &error);
    QVERIFY(!second);
    QVERIFY(error.contains(QStringLiteral("open in another StyleIRL Studio")));
    first.reset();
    QVERIFY(ProjectDocument::open(path, false, &error));
  }

  void unsavedChangesAreAskedAbout() {
    window_ = demo_window();
    QVERIFY(window_);
    MainWindow& w = *window_;
    w.set_interactive(true);
    const QString path = dir_.filePath(QStringLiteral("asked.styleirl"));
    QVERIFY(w.save_project_as(path));
    w.findChild<InspectorDock*>()->grid_cell_box()->setValue(2.0);
    QVERIFY(w.isWindowModified());
    // The prompt names the project; Cancel keeps the window, Discard lets it close.
    QString asked;
    auto answer = [&asked](QMessageBox::StandardButton button) {
      QTimer::singleShot(300, [&asked, button] {
        auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
        if (!box) return;
        asked = box->text();
        box->button(button)->click();
      });
    };
    answer(QMessageBox::Cancel);
    QVERIFY(!w.close());
    QVERIFY(asked.contains(QStringLiteral("asked.styleirl")));
    QVERIFY(w.isVisible());
    answer(QMessageBox::Discard);
    QVERIFY(w.close());
    QVERIFY(!w.isVisible());
    ProjectRead on_disk = read_project(path);  // discarded: the file has the old cell
    QVERIFY(on_disk.ok);
    QCOMPARE(on_disk.data.settings.grid_cell_m, 0.5);
  }
};

int main(int argc, char** argv) { return run_gui_test<StudioProjectTest>(argc, argv); }

#include "studio_project_test.moc"
