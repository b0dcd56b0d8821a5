// Editing environments in the studio as a user does, under Xvfb: an obstacle dragged in the
// viewport with the mouse (one undo step; undo puts it back, redo moves it again), the goal
// resized by Shift+drag, an obstacle deleted with the Delete key, resized and raised in the
// inspector (a value core refuses gives one message and changes nothing), a new environment of
// each scenario kind with its schedule edited, an edit that blocks an example's path flags that
// example (kept, never dropped), and a save and reopen that keeps the edit. With
// STYLEIRL_TEST_SHOTS=DIR the window is saved as PNGs there.

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include "app/studio/environment_editor.h"
#include "app/studio/environment_inspector.h"
#include "app/studio/examples_dock.h"
#include "app/studio/main_window.h"
#include "app/studio/preview_controller.h"
#include "app/studio/scenario_items.h"
#include "app/studio/studio_log.h"
#include "app/studio/viewport_widget.h"
#include "tests/studio/environment_test_util.h"
#include "tests/studio/gui_test_util.h"

using namespace styleirl;
using namespace styleirl::studio;
using namespace styleirl::studio::testing;

namespace {

// The demo project open on map_crates, seen from above, the camera still.
std::unique_ptr<MainWindow> editing_window() {
  auto w = std::make_unique<MainWindow>();
  w->set_interactive(false);
  w->resize(1500, 920);
  w->show();
  if (!QTest::qWaitForWindowExposed(w.get()) || !w->open_demo()) return nullptr;
  if (!w->select_environment(QStringLiteral("map_crates"))) return nullptr;
  w->viewport()->set_follow(false);
  w->viewport()->camera() = top_camera(8, 8);
  w->viewport()->update();
  return w;
}

const Environment& shown(MainWindow& w) { return *w.environment_editor()->environment(); }

Environment stored(MainWindow& w, int row) {
  Result<Environment> env = environment_of(w.document()->data().environments.at(row));
  return env ? *env : Environment{};
}

QPoint on_screen(MainWindow& w, const Eigen::Vector3f& p) {
  ViewportWidget* v = w.viewport();
  return screen_of(v->camera(), p, float(v->width()), float(v->height())).toPoint();
}

void shoot(MainWindow& w, const QString& name) {
  const QByteArray dir = qgetenv("STYLEIRL_TEST_SHOTS");
  if (dir.isEmpty()) return;
  QTest::qWait(200);
  w.grab().save(QString::fromUtf8(dir) + QLatin1Char('/') + name);
}

bool settled(MainWindow& w) { return w.preview()->current() && !w.preview()->busy(); }

}  // namespace

class StudioEnvironmentTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<MainWindow> window_;

 private slots:
  void cleanup() { window_.reset(); }

  void dragAnObstacleUndoRedo() {
    window_ = editing_window();
    QVERIFY(window_);
    MainWindow& w = *window_;
    EnvironmentEditor& editor = *w.environment_editor();
    QVERIFY(editor.snapping());
    const int row = editor.row();
    const Obstacle pillar = shown(w).obstacles.at(4);
    QCOMPARE(QString::fromStdString(pillar.name), QStringLiteral("pillar east"));
    QUndoStack& undo = *w.document()->undo_stack();
    const int commands = undo.count();
    // Grab its top and drag it 1 m to -x and 1 m to +z, in steps as a hand does.
    const QPoint from = on_screen(w, {6.3f, 2.0f, 1.9f});
    const QPoint to = on_screen(w, {5.3f, 2.0f, 2.9f});
    QTest::mousePress(w.viewport(), Qt::LeftButton, {}, from);
    QCOMPARE(editor.selection(), (EnvItemRef{EnvPart::obstacle, 4}));
    for (int k = 1; k <= 5; ++k) QTest::mouseMove(w.viewport(), from + (to - from) * k / 5);
    QCOMPARE(undo.count(), commands);  // nothing pushed while dragging
    auto* inspector = w.findChild<EnvironmentInspector*>();
    QCOMPARE(inspector->field(EnvironmentInspector::kX)->value(), 5.3);  // the numbers follow
    shoot(w, QStringLiteral("environment_drag.png"));
    QTest::mouseRelease(w.viewport(), Qt::LeftButton, {}, to);
    QCOMPARE(undo.count(), commands + 1);  // the drag is one step
    const Obstacle moved = stored(w, row).obstacles.at(4);
    QCOMPARE(moved.min_x, 5.0);  // on the environment's 0.2 m cells
    QCOMPARE(moved.min_z, 2.6);
    QCOMPARE(moved.max_x - moved.min_x, pillar.max_x - pillar.min_x);
    QCOMPARE(moved.height_m, 2.0);
    QCOMPARE(shown(w).obstacles.at(4).min_x, 5.0);  // the viewport's environment follows
    QCOMPARE(editor.selection(), (EnvItemRef{EnvPart::obstacle, 4}));
    shoot(w, QStringLiteral("environment_dragged.png"));
    undo.undo();
    QCOMPARE(stored(w, row).obstacles.at(4).min_x, pillar.min_x);
    QCOMPARE(stored(w, row).obstacles.at(4).min_z, pillar.min_z);
    QCOMPARE(shown(w).obstacles.at(4).min_x, pillar.min_x);
    undo.redo();
    QCOMPARE(stored(w, row).obstacles.at(4).min_x, 5.0);
    // A drag onto another obstacle is refused with one message and moves nothing.
    const int warnings = w.log()->num_warnings();
    QString said;
    connect(w.log(), &StudioLog::message, this,
            [&said](LogLevel, const QString& text) { said = text; });
    const QJsonObject before = w.document()->data().environments.at(row).json;
    const QPoint grab = on_screen(w, {5.3f, 2.0f, 2.9f});
    const QPoint onto = on_screen(w, {4.0f, 2.0f, 3.8f});
    QTest::mousePress(w.viewport(), Qt::LeftButton, {}, grab);
    QTest::mouseMove(w.viewport(), (grab + onto) / 2);
    QTest::mouseMove(w.viewport(), onto);
    QTest::mouseRelease(w.viewport(), Qt::LeftButton, {}, onto);
    QCOMPARE(w.log()->num_warnings(), warnings + 1);
    QVERIFY2(said.contains(QStringLiteral("pillar east")), qPrintable(said));
    QCOMPARE(w.document()->data().environments.at(row).json, before);
    QCOMPARE(undo.count(), commands + 1);
    // Shift+drag resizes: the goal's far corner follows the mouse, on the cells.
    const QPoint corner = on_screen(w, {4.5f, 0.0f, 7.7f});
    const QPoint wider = on_screen(w, {4.72f, 0.0f, 7.7f});
    QTest::mousePress(w.viewport(), Qt::LeftButton, Qt::ShiftModifier, corner);
    QCOMPARE(editor.selection(), (EnvItemRef{EnvPart::goal, 0}));
    QTest::mouseMove(w.viewport(), wider);
    QTest::mouseRelease(w.viewport(), Qt::LeftButton, Qt::ShiftModifier, wider);
    QCOMPARE(undo.count(), commands + 2);
    QCOMPARE(stored(w, row).goal->min_x, 3.4);
    QCOMPARE(stored(w, row).goal->max_x, 4.8);
    QCOMPARE(stored(w, row).goal->max_z, 7.8);
  }

  void deleteKeyRemovesTheSelectedItem() {
    window_ = editing_window();
    QVERIFY(window_);
    MainWindow& w = *window_;
    EnvironmentEditor& editor = *w.environment_editor();
    const int row = editor.row();
    const size_t n = shown(w).obstacles.size();
    // A click on the west crate selects it; Delete in the viewport removes it.
    QTest::mouseClick(w.viewport(), Qt::LeftButton, {}, on_screen(w, {2.4f, 0.4f, 3.8f}));
    QCOMPARE(editor.selection(), (EnvItemRef{EnvPart::obstacle, 0}));
    w.viewport()->setFocus();
    QTest::keyClick(w.viewport(), Qt::Key_Delete);
    QCOMPARE(stored(w, row).obstacles.size(), n - 1);
    QCOMPARE(stored(w, row).obstacles.front().name, std::string("crate middle"));
    QVERIFY(!editor.selection().valid());
    w.document()->undo_stack()->undo();
    QCOMPARE(stored(w, row).obstacles.size(), n);
    // The goal cannot go: a map needs one. One message, nothing changes.
    editor.select({EnvPart::goal, 0});
    const int warnings = w.log()->num_warnings();
    QTest::keyClick(w.viewport(), Qt::Key_Delete);
    QCOMPARE(w.log()->num_warnings(), warnings + 1);
    QVERIFY(stored(w, row).goal.has_value());
    // A click on bare ground deselects.
    QTest::mouseClick(w.viewport(), Qt::LeftButton, {}, on_screen(w, {0.5f, 0.0f, 0.5f}));
    QVERIFY(!editor.selection().valid());
  }

  void resizeAndRaiseInTheInspector() {
    window_ = editing_window();
    QVERIFY(window_);
    MainWindow& w = *window_;
    EnvironmentEditor& editor = *w.environment_editor();
    auto* inspector = w.findChild<EnvironmentInspector*>();
    QVERIFY(inspector);
    const int row = editor.row();
    QUndoStack& undo = *w.document()->undo_stack();
    const int commands = undo.count();
    editor.select({EnvPart::obstacle, 1});  // crate middle: 3.4..4.6 x 3.6..4.0, 0.4 m
    QCOMPARE(inspector->item_box()->currentText(), QStringLiteral("obstacle 'crate middle'"));
    QCOMPARE(inspector->field(EnvironmentInspector::kWidth)->value(), 1.2);
    inspector->field(EnvironmentInspector::kHeight)->setValue(1.2);
    QCOMPARE(stored(w, row).obstacles.at(1).height_m, 1.2);
    inspector->field(EnvironmentInspector::kHeight)->stepBy(1);  // a held spin box: one step
    inspector->field(EnvironmentInspector::kHeight)->stepBy(1);
    QCOMPARE(undo.count(), commands + 1);
    QCOMPARE(stored(w, row).obstacles.at(1).height_m, 1.6);  // the 0.2 m cell steps
    // Wider than the gap to its neighbours: refused, one message, the field shows 1.2 again.
    const int warnings = w.log()->num_warnings();
    inspector->field(EnvironmentInspector::kWidth)->setValue(2.0);
    QCOMPARE(w.log()->num_warnings(), warnings + 1);
    QCOMPARE(stored(w, row).obstacles.at(1).max_x, 4.6);
    QCOMPARE(inspector->field(EnvironmentInspector::kWidth)->value(), 1.2);
    inspector->field(EnvironmentInspector::kWidth)->setValue(0.8);
    QCOMPARE(stored(w, row).obstacles.at(1).min_x, 3.6);
    QCOMPARE(stored(w, row).obstacles.at(1).max_x, 4.4);
    inspector->field(EnvironmentInspector::kX)->setValue(4.23);  // the corner snaps to 3.8
    QCOMPARE(stored(w, row).obstacles.at(1).min_x, 3.8);
    QCOMPARE(undo.count(), commands + 3);
    // A start's heading, picked in the item list.
    inspector->item_box()->setCurrentText(QStringLiteral("start 2"));
    QCOMPARE(editor.selection(), (EnvItemRef{EnvPart::start, 1}));
    QVERIFY(inspector->field(EnvironmentInspector::kHeading)->isVisibleTo(inspector));
    QVERIFY(!inspector->field(EnvironmentInspector::kHeight)->isVisibleTo(inspector));
    inspector->field(EnvironmentInspector::kHeading)->setValue(90);
    QCOMPARE(stored(w, row).starts.at(1).heading_deg, 90.0);
    undo.undo();
    QCOMPARE(stored(w, row).starts.at(1).heading_deg, 45.0);
  }

  void newEnvironmentOfEachKind() {
    window_ = editing_window();
    QVERIFY(window_);
    MainWindow& w = *window_;
    EnvironmentEditor& editor = *w.environment_editor();
    auto* inspector = w.findChild<EnvironmentInspector*>();
    QUndoStack& undo = *w.document()->undo_stack();
    const qsizetype n = w.document()->data().environments.size();
    const char* kinds[] = {"map", "navigation", "bombardment", "floor"};
    for (const char* kind : kinds) {
      auto* action = w.findChild<QAction*>(QStringLiteral("NewEnvironment_%1").arg(kind));
      QVERIFY(action);
      action->trigger();
      const int row = editor.row();
      QCOMPARE(row, static_cast<int>(w.document()->data().environments.size()) - 1);
      QCOMPARE(w.document()->data().environments.at(row).name, QStringLiteral("new %1").arg(kind));
      QVERIFY(editor.environment());
      QCOMPARE(QString::fromLatin1(scenario_kind_name(shown(w).kind)), QString::fromLatin1(kind));
      shoot(w, QStringLiteral("environment_new_%1.png").arg(kind));
    }
    QCOMPARE(w.document()->data().environments.size(), n + 4);
    // The floor (shown last): its warning steps and a tile's fall step.
    const int floor_row = editor.row();
    inspector->warning_box()->setValue(3);
    QCOMPARE(stored(w, floor_row).floor.warning_steps, 3);
    editor.select({EnvPart::tile, 2});
    inspector->fall_step_box()->setValue(30);
    QCOMPARE(stored(w, floor_row).floor.tiles.at(2).fall_step, 30);
    shoot(w, QStringLiteral("environment_floor_edited.png"));
    // The corridor's bomb sequence: a longer period; a fuse past twice the period is refused.
    QVERIFY(w.select_environment(QStringLiteral("new bombardment")));
    const int corridor = editor.row();
    inspector->period_box()->setValue(4);
    QCOMPARE(stored(w, corridor).bombs.period_steps, 4);
    const int warnings = w.log()->num_warnings();
    inspector->fuse_box()->setValue(9);
    QCOMPARE(w.log()->num_warnings(), warnings + 1);
    QCOMPARE(stored(w, corridor).bombs.fuse_steps, 6);
    QCOMPARE(inspector->fuse_box()->value(), 6);
    // Undo takes it all back, the new environments too.
    while (undo.canUndo()) undo.undo();
    QCOMPARE(w.document()->data().environments.size(), n);
  }

  void placingAnObstacleOnAnExamplesPathFlagsIt() {
    window_ = editing_window();
    QVERIFY(window_);
    MainWindow& w = *window_;
    QTRY_VERIFY_WITH_TIMEOUT(settled(w), 120000);
    auto* examples = w.findChild<ExamplesDock*>();
    const PreviewResultPtr before = w.preview()->current();
    QCOMPARE(before->environment, QStringLiteral("map_crates"));
    for (auto it = before->replays.begin(); it != before->replays.end(); ++it) {
      QVERIFY2(it.value().isEmpty(), qPrintable(it.key()));
    }
    const qsizetype count = w.document()->data().examples.size();
    // Add Obstacle, then a click on the ground halfway along an example's path.
    QVERIFY(!before->example_paths.empty());
    const std::vector<WorldPose>& path = before->example_paths.front();
    bool placed = false;
    for (size_t k = path.size() / 2; k < path.size() && !placed; ++k) {
      const size_t obstacles = shown(w).obstacles.size();
      w.findChild<QAction*>(QStringLiteral("AddObstacle"))->trigger();
      QCOMPARE(w.environment_editor()->placing(), EnvPart::obstacle);
      QTest::mouseClick(w.viewport(), Qt::LeftButton, {},
                        on_screen(w, {float(path[k].x), 0.0f, float(path[k].z)}));
      placed = shown(w).obstacles.size() == obstacles + 1;
    }
    QVERIFY(placed);
    QVERIFY(shown(w).obstacles.back().height_m > shown(w).jump_clearance_m);
    // The preview builds the edited MDP on the worker and replays the examples against it.
    QTRY_VERIFY_WITH_TIMEOUT(settled(w) && w.preview()->current() != before &&
                                 w.preview()->current()->mdp->environment().obstacles.size() == 6,
                             120000);
    const PreviewResultPtr after = w.preview()->current();
    QStringList flagged;
    for (const ProjectItem& e : w.document()->data().examples) {
      if (examples->detail_of(e).contains(QStringLiteral("does not replay"))) flagged << e.name;
    }
    QVERIFY(!flagged.isEmpty());
    for (const QString& name : flagged) QVERIFY(!after->replays.value(name).isEmpty());
    QCOMPARE(w.document()->data().examples.size(), count);  // flagged, never dropped
    shoot(w, QStringLiteral("environment_blocked.png"));
    // Undo: they replay again.
    w.document()->undo_stack()->undo();
    QTRY_VERIFY_WITH_TIMEOUT(
        settled(w) && w.preview()->current()->mdp->environment().obstacles.size() == 5, 120000);
    for (const QString& name : flagged) {
      const auto e =
          std::find_if(w.document()->data().examples.begin(), w.document()->data().examples.end(),
                       [&](const ProjectItem& i) { return i.name == name; });
      QVERIFY(!examples->detail_of(*e).contains(QStringLiteral("does not replay")));
    }
  }

  void saveAndReopenKeepsTheEdit() {
    window_ = editing_window();
    QVERIFY(window_);
    MainWindow& w = *window_;
    EnvironmentEditor& editor = *w.environment_editor();
    const int row = editor.row();
    editor.select({EnvPart::obstacle, 3});  // pillar west
    Environment env = shown(w);
    ItemGeometry g = *geometry_of(env, editor.selection());
    g.set_centre(1.3, 5.1);
    g.height_m = 1.25;
    QVERIFY(editor.commit(with_geometry(env, editor.selection(), g), editor.selection(),
                          QStringLiteral("move")));
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("edited.styleirl"));
    QVERIFY(w.save_project_as(path));
    window_.reset();  // closes the project and frees its lock
    window_ = std::make_unique<MainWindow>();
    window_->set_interactive(false);
    QVERIFY(window_->open_project(path));
    QCOMPARE(window_->document()->data().environments.at(row).name, QStringLiteral("map_crates"));
    const Obstacle o = stored(*window_, row).obstacles.at(3);
    QCOMPARE(o.name, std::string("pillar west"));
    QCOMPARE(o.min_x, 1.0);
    QCOMPARE(o.min_z, 4.8);
    QCOMPARE(o.height_m, 1.25);
    QVERIFY(!window_->document()->is_modified());
    window_.reset();  // frees the lock while its folder is still there
  }
};

int main(int argc, char** argv) { return run_gui_test<StudioEnvironmentTest>(argc, argv); }

#include "studio_environment_test.moc"
