// The studio's window as a user meets it: the demo project opens and plays, the viewport really
// draws the character (read back pixels), play, step, scrub and speed move it, the clip browser
// plays a clip, settings edits undo, and the menus have the standard shortcuts.
// Under Xvfb (a real X server and Mesa's OpenGL); preferences go to a temporary folder.

// The studio as a user meets it, under Xvfb (a real X server and Mesa's OpenGL): the demo
// project opens and plays, the viewport really draws the character, play and step move it,
// projects save and reopen whole, and bad files give a message without losing anything.
// Preferences go to a temporary folder (XDG_CONFIG_HOME), never the user's.

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QLabel>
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
#include "app/studio/preview_controller.h"
#include "app/studio/studio_app.h"
#include "app/studio/studio_log.h"
#include "app/studio/studio_paths.h"
#include "app/studio/viewport_widget.h"
#include "render/scene_builder.h"
#include "tests/studio/gui_test_util.h"

using namespace styleirl::studio;
using namespace styleirl::studio::testing;

class StudioWindowTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<MainWindow> window_;
  QTemporaryDir dir_;

 private slots:
  void cleanup() { window_.reset(); }

  void opensDemoProject() {
    window_ = demo_window();
    QVERIFY(window_);
    MainWindow& w = *window_;
    QVERIFY(w.windowTitle().contains(QStringLiteral("Demo (copy)")));
    QVERIFY(w.isWindowModified());  // a copy that was never saved
    QVERIFY(w.document()->file_path().isEmpty());
    // Opened by its path, the demo is still a copy: saving never writes over it.
    QVERIFY(w.open_project(demo_project_path()));
    QVERIFY(w.document()->file_path().isEmpty());
    QTRY_VERIFY_WITH_TIMEOUT(w.preview()->current() && !w.preview()->busy() && !w.motion()->busy(),
                             90000);
    QCOMPARE(w.document()->data().environments.size(), 13);
    QVERIFY(w.motion()->motion());
    QCOMPARE(w.clip_browser()->num_rows(), w.motion()->motion()->num_clips());
    QVERIFY(w.clip_browser()->num_rows() > 100);
    QVERIFY(w.playback()->clock().playing());
    // It plays the first style previewed in the first environment, not a wander.
    QCOMPARE(w.playback()->path(), w.preview()->current()->path);
    QCOMPARE(w.playback()->label(), QStringLiteral("normal in map_crates"));
    QCOMPARE(w.log()->num_warnings(), 0);
    // The state overlay says where the character is, and View > Character State hides it.
    auto* overlay = w.viewport()->findChild<QLabel*>(QStringLiteral("StateOverlay"));
    QVERIFY(overlay && overlay->isVisible());
    QVERIFY(overlay->text().contains(QStringLiteral("cell (")));
    const Playback& p = *w.playback();
    QVERIFY(!p.clip_name(p.current_clip()).isEmpty());
    QVERIFY(overlay->text().contains(p.clip_name(p.current_clip())));
    w.viewport()->set_show_state(false);
    QVERIFY(!overlay->isVisible());
  }

  void viewportDrawsTheCharacter() {
    window_ = demo_window();
    QVERIFY(window_);
    MainWindow& w = *window_;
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
    window_ = demo_window();
    QVERIFY(window_);
    MainWindow& w = *window_;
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
    QElapsedTimer wall;
    wall.start();
    p.play();
    QTest::qWait(400);
    p.tick();
    // A quarter of the wall time that passed (at least 0.4 s, more on a busy host).
    const double advanced = p.clock().time() - t_slow;
    const double elapsed = static_cast<double>(wall.nsecsElapsed()) * 1e-9;
    QVERIFY2(advanced >= 0.25 * 0.4 - 1e-3 && advanced <= 0.25 * elapsed + 1e-3,
             qPrintable(QStringLiteral("%1 s in %2 s").arg(advanced).arg(elapsed)));
    // Paused, it stays.
    p.pause();
    const double t1 = p.clock().time();
    QTest::qWait(200);
    p.tick();
    QCOMPARE(p.clock().time(), t1);
  }

  void clipBrowserPlaysTheSelectedClip() {
    window_ = demo_window();
    QVERIFY(window_);
    MainWindow& w = *window_;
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
    window_ = demo_window();
    QVERIFY(window_);
    MainWindow& w = *window_;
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

  void aboutNamesEveryLicence() {
    const QString about = about_text();
    for (const char* name : {"Qt", "Qhull", "Assimp", "Eigen", "SDL2", "starter motion library"}) {
      QVERIFY2(about.contains(QLatin1String(name)), name);
    }
    for (const char* licence : {"LGPL", "BSD", "Mozilla Public License", "zlib"}) {
      QVERIFY2(about.contains(QLatin1String(licence)), licence);
    }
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

  void layoutIsKeptAndResets() {
    window_ = demo_window();
    QVERIFY(window_);
    auto clips = [](MainWindow& w) {
      return w.findChild<QDockWidget*>(QStringLiteral("ClipBrowserDock"));
    };
    QVERIFY(clips(*window_)->isVisible());
    clips(*window_)->hide();
    QVERIFY(window_->close());  // saves the layout in QSettings
    window_ = std::make_unique<MainWindow>();
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QVERIFY(!clips(*window_)->isVisible());  // the next window has it hidden too
    window_->reset_layout();
    QVERIFY(clips(*window_)->isVisible());
  }
};

int main(int argc, char** argv) { return run_gui_test<StudioWindowTest>(argc, argv); }

#include "studio_window_test.moc"
