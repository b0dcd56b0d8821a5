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

#include "app/studio/clip_browser_dock.h"
#include "app/studio/help_dialogs.h"
#include "app/studio/inspector_dock.h"
#include "app/studio/main_window.h"
#include "app/studio/motion_controller.h"
#include "app/studio/playback.h"
#include "app/studio/playback_bar.h"
#include "app/studio/project_file.h"
#include "app/studio/studio_app.h"
#include "app/studio/studio_log.h"
#include "app/studio/studio_paths.h"
#include "app/studio/viewport_widget.h"
#include "render/scene_builder.h"

using namespace styleirl::studio;

namespace {

// Pixels near a limb colour, however it is shaded: the hue's channel order is kept.
struct ColourCount {
  int left = 0, right = 0;
};
ColourCount count_limb_colours(const QImage& image) {
  ColourCount n;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const QColor c = image.pixelColor(x, y);
      if (c.blue() > c.red() + 60 && c.blue() > c.green() + 20) ++n.left;
      if (c.red() > c.blue() + 80 && c.green() > c.blue() + 40) ++n.right;
    }
  }
  return n;
}

double pose_distance(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  double d = 0;
  for (size_t i = 0; i < a.size(); ++i) d = std::max(d, (a[i] - b[i]).norm());
  return d;
}

}  // namespace

class StudioGuiTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<MainWindow> window_;
  QTemporaryDir dir_;

  // A shown window with the demo playing.
  MainWindow& open_demo_window() {
    window_ = std::make_unique<MainWindow>();
    window_->set_interactive(false);
    window_->resize(1500, 920);
    window_->show();
    [&] { QVERIFY(QTest::qWaitForWindowExposed(window_.get())); }();
    [&] { QVERIFY(window_->open_demo()); }();
    [&] { QTRY_VERIFY_WITH_TIMEOUT(window_->playback()->path() != nullptr, 30000); }();
    return *window_;
  }

  QString write_file(const QString& name, const QByteArray& bytes) {
    QFile f(dir_.filePath(name));
    if (!f.open(QIODevice::WriteOnly)) return {};
    f.write(bytes);
    return f.fileName();
  }

 private slots:
  void cleanup() { window_.reset(); }

  void opensDemoProject() {
    MainWindow& w = open_demo_window();
    QVERIFY(w.windowTitle().contains(QStringLiteral("Demo (copy)")));
    QVERIFY(w.isWindowModified());  // a copy that was never saved
    QVERIFY(w.document()->file_path().isEmpty());
    // Opened by its path, the demo is still a copy: saving never writes over it.
    QVERIFY(w.open_project(demo_project_path()));
    QVERIFY(w.document()->file_path().isEmpty());
    QTRY_VERIFY_WITH_TIMEOUT(w.playback()->path() != nullptr && !w.motion()->busy(), 30000);
    QCOMPARE(w.document()->data().environments.size(), 2);
    QVERIFY(w.motion()->motion());
    QCOMPARE(w.clip_browser()->num_rows(), w.motion()->motion()->num_clips());
    QVERIFY(w.clip_browser()->num_rows() > 100);
    QVERIFY(w.playback()->clock().playing());
    QVERIFY(w.playback()->path()->num_clips() == w.document()->data().settings.wander_clips);
    QCOMPARE(w.log()->num_warnings(), 0);
  }

  void viewportDrawsTheCharacter() {
    MainWindow& w = open_demo_window();
    w.playback()->pause();
    w.playback()->seek(2.0);
    w.viewport()->snap_camera();
    const QImage with = w.viewport()->grabFramebuffer();
    QVERIFY(!with.isNull());
    const ColourCount n = count_limb_colours(with);
    qInfo("left limbs %d px, right limbs %d px of %dx%d", n.left, n.right, with.width(),
          with.height());
    QVERIFY(n.left > 300);
    QVERIFY(n.right > 300);
    // The character's pixels are where the camera sees its root: the picture's middle third.
    const QImage middle = with.copy(with.width() / 3, 0, with.width() / 3, with.height());
    QVERIFY(count_limb_colours(middle).left > n.left / 2);
    // A click on the character's hips picks one of its joints (in logical pixels).
    ViewportWidget* v = w.viewport();
    const Eigen::Vector3f hips = w.playback()->world_positions().front().cast<float>();
    const Eigen::Vector4f clip =
        v->camera().projection(static_cast<float>(v->width()) / static_cast<float>(v->height())) *
        v->camera().view() * hips.homogeneous();
    const QPoint at(
        static_cast<int>((clip.x() / clip.w() + 1) * 0.5f * static_cast<float>(v->width())),
        static_cast<int>((1 - clip.y() / clip.w()) * 0.5f * static_cast<float>(v->height())));
    QSignalSpy picked(v, &ViewportWidget::picked);
    QTest::mouseClick(v, Qt::LeftButton, Qt::NoModifier, at);
    QCOMPARE(picked.count(), 1);
    QVERIFY2(picked.front().front().toString().startsWith(QStringLiteral("Joint ")),
             qPrintable(picked.front().front().toString()));
    QTest::mouseClick(v, Qt::LeftButton, Qt::NoModifier, QPoint(v->width() / 2, v->height() - 5));
    QVERIFY(picked.back().front().toString().startsWith(QStringLiteral("Ground at")));
    // Without a take the colours are gone: they were the character, not the background.
    w.playback()->set_path(nullptr, {}, QString());
    const ColourCount none = count_limb_colours(w.viewport()->grabFramebuffer());
    QCOMPARE(none.left + none.right, 0);
  }

  void playAndStepChangeThePose() {
    MainWindow& w = open_demo_window();
    Playback& p = *w.playback();
    p.pause();
    p.seek(0);
    const std::vector<Eigen::Vector3d> start = p.world_positions();
    const QImage before = w.viewport()->grabFramebuffer();
    p.step_clip();
    QVERIFY(!p.clock().playing());
    QCOMPARE(p.current_clip(), 1);
    QCOMPARE(p.clock().time(), p.path()->clip_start(1) / p.path()->motion().fps);
    const std::vector<Eigen::Vector3d> stepped = p.world_positions();
    QVERIFY(pose_distance(start, stepped) > 0.05);
    QVERIFY(w.viewport()->grabFramebuffer() != before);
    // Playing moves the clock by wall time, and the pose with it.
    const double t0 = p.clock().time();
    p.play();
    QTest::qWait(400);
    p.tick();
    QVERIFY(p.clock().time() > t0 + 0.2);
    QVERIFY(pose_distance(stepped, p.world_positions()) > 0.05);
    // The scrub slider seeks; the speed scales the clock.
    p.pause();
    QSlider* scrub = w.findChild<PlaybackBar*>()->scrubber();
    scrub->setValue(scrub->maximum() / 2);
    QVERIFY(std::abs(p.clock().time() - p.clock().duration() / 2) < 0.02);
    w.findChild<InspectorDock*>()->speed_box()->setValue(0.25);
    QCOMPARE(p.clock().speed(), 0.25);
    const double t_slow = p.clock().time();
    p.play();
    QTest::qWait(400);
    p.tick();
    QVERIFY(p.clock().time() - t_slow < 0.2);  // 0.4 s of wall time at a quarter speed
    QVERIFY(p.clock().time() > t_slow);
    // Paused, it stays.
    p.pause();
    const double t1 = p.clock().time();
    QTest::qWait(200);
    p.tick();
    QCOMPARE(p.clock().time(), t1);
  }

  void clipBrowserPlaysTheSelectedClip() {
    MainWindow& w = open_demo_window();
    const LoadedMotionPtr m = w.motion()->motion();
    int clip = 0;
    while (!m->library.clips[clip].tags.walk) ++clip;
    w.clip_browser()->select_clip(clip);
    QTRY_COMPARE_WITH_TIMEOUT(w.playback()->label(), m->clip_names[clip], 10000);
    QCOMPARE(w.playback()->path()->num_clips(), 1);
    int after = 0;
    for (int c = 0; c < m->num_clips(); ++c) {
      for (int s : m->graph.successors(c)) after += s == clip;
    }
    QCOMPARE(w.clip_browser()->num_connections(),
             static_cast<int>(m->graph.successors(clip).size()) + after);
  }

  void settingsEditsAreUndoable() {
    MainWindow& w = open_demo_window();
    QUndoStack* undo = w.document()->undo_stack();
    auto* inspector = w.findChild<InspectorDock*>();
    QVERIFY(inspector);
    inspector->grid_cell_box()->setValue(0.75);
    inspector->grid_cell_box()->setValue(1.0);  // merges with the edit before
    QCOMPARE(undo->count(), 1);
    QCOMPARE(w.document()->data().settings.grid_cell_m, 1.0);
    undo->undo();
    QCOMPARE(w.document()->data().settings.grid_cell_m, 0.5);
    QCOMPARE(inspector->grid_cell_box()->value(), 0.5);
    undo->redo();
    QCOMPARE(w.document()->data().settings.grid_cell_m, 1.0);
    // The standard shortcuts do the same from the window.
    w.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&w));
    w.viewport()->setFocus();
    QTest::keySequence(&w, QKeySequence(Qt::CTRL | Qt::Key_Z));
    QCOMPARE(w.document()->data().settings.grid_cell_m, 0.5);
    QTest::keySequence(&w, QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z));
    QCOMPARE(w.document()->data().settings.grid_cell_m, 1.0);
  }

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
    const QString corrupt =
        write_file(QStringLiteral("corrupt.styleirl"), good_bytes.left(good_bytes.size() / 2));
    QVERIFY(!window_->open_project(corrupt));
    QVERIFY(window_->error_box() && window_->error_box()->isVisible());
    QVERIFY(window_->error_box()->text().contains(corrupt));
    QVERIFY(window_->error_box()->text().contains(QStringLiteral("not valid JSON")));
    QCOMPARE(window_->document()->file_path(), good);  // the good project is still open
    // A newer version is refused the same way.
    const QString newer =
        write_file(QStringLiteral("newer.styleirl"),
                   QByteArray(good_bytes).replace("styleirl-project/1", "styleirl-project/9"));
    QVERIFY(!window_->open_project(newer));
    QVERIFY(window_->last_error().contains(QStringLiteral("newer")));
    // A save the disk refuses (a file where its folder should be) names the path and leaves
    // the open project's file alone.
    write_file(QStringLiteral("blocker"), "x");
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
    QTRY_VERIFY_WITH_TIMEOUT(window_->playback()->path() != nullptr, 30000);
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

  void aboutNamesEveryLicence() {
    const QString about = about_text();
    for (const char* name : {"Qt", "Qhull", "Assimp", "Eigen", "SDL2", "starter motion library"}) {
      QVERIFY2(about.contains(QLatin1String(name)), name);
    }
    for (const char* licence : {"LGPL", "BSD", "Mozilla Public License", "zlib"}) {
      QVERIFY2(about.contains(QLatin1String(licence)), licence);
    }
  }

  void unsavedChangesAreAskedAbout() {
    MainWindow& w = open_demo_window();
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

  void standardShortcuts() {
    MainWindow w;
    auto key = [&w](const QString& text) {
      for (QAction* a : w.menu_actions()) {
        if (a->text().remove(QLatin1Char('&')).startsWith(text)) return a->shortcuts();
      }
      return QList<QKeySequence>{};
    };
    auto has = [&](const QString& text, QKeyCombination k) {
      return key(text).contains(QKeySequence(k));
    };
    QVERIFY(has(QStringLiteral("New Project"), Qt::CTRL | Qt::Key_N));
    QVERIFY(has(QStringLiteral("Open…"), Qt::CTRL | Qt::Key_O));
    QVERIFY(has(QStringLiteral("Save As"), Qt::CTRL | Qt::SHIFT | Qt::Key_S));
    QVERIFY(has(QStringLiteral("Save"), Qt::CTRL | Qt::Key_S));
    QVERIFY(has(QStringLiteral("Undo"), Qt::CTRL | Qt::Key_Z));
    QVERIFY(has(QStringLiteral("Redo"), Qt::CTRL | Qt::SHIFT | Qt::Key_Z));
    QVERIFY(has(QStringLiteral("Quit"), Qt::CTRL | Qt::Key_Q));
    QSet<QString> seen;  // no key does two things
    for (QAction* a : w.menu_actions()) {
      for (const QKeySequence& k : a->shortcuts()) {
        QVERIFY2(!seen.contains(k.toString()), qPrintable(k.toString()));
        seen.insert(k.toString());
      }
    }
  }

  void layoutResets() {
    MainWindow& w = open_demo_window();
    auto* clips = w.findChild<QDockWidget*>(QStringLiteral("ClipBrowserDock"));
    QVERIFY(clips && clips->isVisible());
    clips->hide();
    QVERIFY(!clips->isVisible());
    w.reset_layout();
    QVERIFY(clips->isVisible());
  }
};

int main(int argc, char** argv) {
  QTemporaryDir settings_dir;
  qputenv("XDG_CONFIG_HOME", settings_dir.filePath(QStringLiteral("config")).toUtf8());
  qputenv("XDG_DATA_HOME", settings_dir.filePath(QStringLiteral("data")).toUtf8());
  set_default_gl_format();
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("StyleIRL-tests"));
  StudioGuiTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "studio_gui_test.moc"
