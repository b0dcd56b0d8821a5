// The learning dock as a designer meets it, under Xvfb: the scenario's features with their
// formulas, ticking and reordering them (undoable project settings, saved and reopened), Learn
// adding a style that undo removes, Compare drawing one curve per algorithm, and messages for
// what is missing. And the plot widget's own drawing. With STYLEIRL_LEARN_SHOTS=DIR set, the
// window is saved as PNGs there for a look.

#include <QCheckBox>
#include <QElapsedTimer>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTreeWidget>
#include <QUndoStack>

#include "app/studio/distance_plot.h"
#include "app/studio/learning_dock.h"
#include "tests/studio/gui_test_util.h"
#include "tests/studio/learn_test_util.h"

using namespace styleirl;
using namespace styleirl::studio;
using namespace styleirl::studio::testing;

namespace {

void shot(QWidget* w, const QString& name) {
  const QString dir = qEnvironmentVariable("STYLEIRL_LEARN_SHOTS");
  if (!dir.isEmpty()) w->grab().save(QDir(dir).filePath(name + QStringLiteral(".png")));
}

int colour_pixels(const QImage& image, const QColor& c) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const QColor p = image.pixelColor(x, y);
      if (std::abs(p.red() - c.red()) + std::abs(p.green() - c.green()) +
              std::abs(p.blue() - c.blue()) <
          30) {
        ++n;
      }
    }
  }
  return n;
}

}  // namespace

class LearningDockTest : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  std::unique_ptr<MainWindow> window_;

  // A project of the small map and n scripted examples, saved and opened in a shown window.
  LearningDock* open(int examples, const QString& file = QStringLiteral("learn.styleirl")) {
    auto lib = styleirl::testing::starter_clips();
    Result<std::shared_ptr<const ScenarioMdp>> m =
        build_scenario(styleirl::testing::small_map(), lib);
    if (!m) return nullptr;
    ProjectData d = new_project(QString::fromStdString(assets_dir() + "/motions"));
    d.environments.push_back(environment_item(styleirl::testing::small_map()));
    for (const ScenarioExample& e : scripted_examples(**m, examples)) {
      d.examples.push_back(example_item(e));
    }
    const QString path = dir_.filePath(file);
    QString error;
    if (!write_project(d, path, &error)) return nullptr;
    return open_path(path);
  }

  LearningDock* open_path(const QString& path) {
    window_ = std::make_unique<MainWindow>();
    window_->set_interactive(false);
    window_->resize(1500, 920);
    window_->show();
    if (!QTest::qWaitForWindowExposed(window_.get()) || !window_->open_project(path)) {
      return nullptr;
    }
    LearningDock* dock = window_->learning();
    dock->show();
    dock->raise();
    if (!QTest::qWaitFor([&] { return dock->feature_order().size() == 8; }, 60000)) {
      return nullptr;
    }
    return dock;
  }

  QTreeWidget* features(LearningDock* dock) {
    return dock->findChild<QTreeWidget*>(QStringLiteral("LearnFeatures"));
  }

  // Clicks a button of the dock and waits for the learning to end.
  bool click_and_wait(LearningDock* dock, const char* button) {
    auto* b = dock->findChild<QPushButton*>(QLatin1String(button));
    if (!b || !b->isEnabled()) return false;
    QTest::mouseClick(b, Qt::LeftButton);
    return QTest::qWaitFor([&] { return !dock->controller()->busy(); }, 900000);
  }

 private slots:
  void cleanup() { window_.reset(); }

  void featuresAreListedWithFormulasAndChoicesUndo() {
    LearningDock* dock = open(2);
    QVERIFY(dock);
    QCOMPARE(dock->scenario(), QStringLiteral("map"));
    QTreeWidget* list = features(dock);
    QCOMPARE(dock->feature_order(), (QStringList{"moving_s", "in_goal", "jump_over", "sidestep",
                                                 "jump", "near_0.5m", "near_1m", "face_obstacle"}));
    for (int i = 0; i < list->topLevelItemCount(); ++i) {
      QVERIFY(!list->topLevelItem(i)->text(1).isEmpty());  // its formula
    }
    QCOMPARE(dock->checked_features().size(), 8);
    QUndoStack* undo = window_->document()->undo_stack();
    const int before = undo->count();
    list->topLevelItem(4)->setCheckState(0, Qt::Unchecked);  // jump
    QCOMPARE(undo->count(), before + 1);
    QCOMPARE(window_->document()->data().settings.learning.scenarios.value("map").off,
             QStringList{"jump"});
    QVERIFY(!dock->checked_features().contains("jump"));
    dock->move_feature(1, -1);  // in_goal first
    QCOMPARE(dock->feature_order().mid(0, 2), (QStringList{"in_goal", "moving_s"}));
    QCOMPARE(undo->count(), before + 2);
    undo->undo();
    QCOMPARE(dock->feature_order().mid(0, 2), (QStringList{"moving_s", "in_goal"}));
    undo->undo();
    QCOMPARE(dock->checked_features().size(), 8);
    QCOMPARE(window_->document()->data().settings.learning, LearnSettings{});
    undo->redo();
    undo->redo();
    // Saved and reopened, the choices are the project's.
    const QString path = dir_.filePath(QStringLiteral("saved.styleirl"));
    QVERIFY(window_->save_project_as(path));
    window_.reset();
    dock = open_path(path);
    QVERIFY(dock);
    QCOMPARE(dock->feature_order().mid(0, 2), (QStringList{"in_goal", "moving_s"}));
    QVERIFY(!dock->checked_features().contains("jump"));
    QCOMPARE(dock->checked_features().size(), 7);
  }

  void learnAddsAStyleThatUndoRemoves() {
    LearningDock* dock = open(4);
    QVERIFY(dock);
    // One example left out (an undoable choice of the project).
    auto* examples = dock->findChild<QListWidget*>(QStringLiteral("LearnExamples"));
    QCOMPARE(examples->count(), 4);
    examples->item(3)->setCheckState(Qt::Unchecked);
    QCOMPARE(window_->document()->data().settings.learning.examples_off, QStringList{"normal 3"});
    QCOMPARE(dock->checked_examples().size(), 3);
    features(dock)->topLevelItem(4)->setCheckState(0, Qt::Unchecked);  // jump
    dock->set_style_name(QStringLiteral("careful"));
    QSignalSpy learned(dock, &LearningDock::learned);
    QVERIFY(click_and_wait(dock, "LearnButton"));
    QCOMPARE(learned.size(), 1);
    const LearnOutcome o = learned.takeFirst().at(0).value<LearnOutcome>();
    QVERIFY2(o.ok, qPrintable(o.message));
    const QVector<ProjectItem>& styles = window_->document()->data().styles;
    QCOMPARE(styles.size(), 1);
    const QJsonObject s = styles[0].json;
    QCOMPARE(styles[0].name, QStringLiteral("careful"));
    QCOMPARE(s.value("scenario").toString(), QStringLiteral("map"));
    QCOMPARE(s.value("features").toArray().size(), 8);
    QCOMPARE(s.value("weights").toArray().size(), 8);
    QCOMPARE(s.value("weights").toArray()[4].toDouble(), 0.0);  // jump, not learned from
    QCOMPARE(s.value("learned_features").toArray().size(), 7);
    QCOMPARE(s.value("examples").toArray().size(), 3);
    QCOMPARE(s.value("trained_on").toArray(), QJsonArray{"small_map"});
    QVERIFY(s.value("certified").isBool());
    QCOMPARE(s.value("certified").toBool(), o.certified);
    QCOMPARE(s.value("algorithm").toString(), QStringLiteral("convex"));
    QVERIFY(dock->status_text().startsWith(QLatin1String("Added style \"careful\"")));
    QCOMPARE(dock->plot()->num_curves(), 1);
    QCOMPARE(dock->plot()->points(0).size(), o.iterations);
    shot(window_.get(), QStringLiteral("learned_small_map"));
    dock->setFloating(true);
    dock->resize(1100, 620);
    QTest::qWait(200);
    shot(dock, QStringLiteral("learned_small_map_dock"));
    dock->setFloating(false);
    window_->document()->undo_stack()->undo();
    QCOMPARE(window_->document()->data().styles.size(), 0);
    window_->document()->undo_stack()->redo();
    QCOMPARE(window_->document()->data().styles.size(), 1);
    // Learning again names the new style apart.
    QVERIFY(click_and_wait(dock, "LearnButton"));
    QCOMPARE(window_->document()->data().styles.size(), 2);
    QCOMPARE(window_->document()->data().styles[1].name, QStringLiteral("careful 2"));
  }

  void compareDrawsOneCurvePerAlgorithm() {
    LearningDock* dock = open(3);
    QVERIFY(dock);
    QVERIFY(click_and_wait(dock, "LearnCompare"));
    QCOMPARE(dock->plot()->num_curves(), 3);
    QCOMPARE(dock->plot()->label(0), QStringLiteral("Convex AL"));
    QCOMPARE(dock->plot()->label(1), QStringLiteral("Projection AL"));
    QCOMPARE(dock->plot()->label(2), QStringLiteral("Max-margin AL"));
    for (int c = 0; c < 3; ++c) QVERIFY(dock->plot()->points(c).size() >= 1);
    QCOMPARE(window_->document()->data().styles.size(), 0);
    dock->findChild<QCheckBox*>()->setChecked(true);
    shot(window_.get(), QStringLiteral("compare_small_map"));
  }

  void dockExplainsMissingExamplesOrFeatures() {
    LearningDock* dock = open(0);
    QVERIFY(dock);
    QVERIFY(click_and_wait(dock, "LearnButton"));
    QVERIFY2(dock->status_text().contains(QLatin1String("no examples")),
             qPrintable(dock->status_text()));
    window_.reset();
    dock = open(2, QStringLiteral("two.styleirl"));
    QVERIFY(dock);
    QTreeWidget* list = features(dock);
    for (int i = 0; i < list->topLevelItemCount(); ++i) {
      list->topLevelItem(i)->setCheckState(0, Qt::Unchecked);
    }
    QVERIFY(click_and_wait(dock, "LearnButton"));
    QVERIFY2(dock->status_text().startsWith(QLatin1String("No features are selected")),
             qPrintable(dock->status_text()));
    QCOMPARE(window_->document()->data().styles.size(), 0);
  }

  // The shipped "normal" map style learned again in the studio from its shipped examples (three
  // training maps, nine examples), then a second Learn cancelled after its first reports.
  // Minutes on a busy host, so not one of ctest's cases: run it by name (docs/performance.md).
  void learnsTheBundledMapStyle() {
    const QString path = dir_.filePath(QStringLiteral("maps.styleirl"));
    ProjectData d = bundled_map_project("normal");
    d.settings.learning.max_iterations = qEnvironmentVariableIntValue("STYLEIRL_LEARN_ITERATIONS");
    if (d.settings.learning.max_iterations <= 0) d.settings.learning.max_iterations = 14;
    QCOMPARE(d.environments.size(), 3);
    QCOMPARE(d.examples.size(), 9);
    QString error;
    QVERIFY2(write_project(d, path, &error), qPrintable(error));
    LearningDock* dock = open_path(path);
    QVERIFY(dock);
    dock->set_style_name(QStringLiteral("normal"));
    window_->playback()->pause();  // the preview's rendering would share the cores
    QElapsedTimer t;
    t.start();
    auto log =
        connect(dock->controller(), &LearnController::progress, this, [&](const LearnProgress& p) {
          qInfo("%.1f s: iteration %d, best distance %.4f, %d solves",
                static_cast<double>(t.elapsed()) / 1000, p.iteration, p.best_distance, p.solves);
        });
    connect(dock->controller(), &LearnController::building, this, [&](const QString& what) {
      qInfo("%.1f s: building %s", static_cast<double>(t.elapsed()) / 1000, qPrintable(what));
    });
    QSignalSpy learned(dock, &LearningDock::learned);
    QVERIFY(click_and_wait(dock, "LearnButton"));
    const LearnOutcome o = learned.takeFirst().at(0).value<LearnOutcome>();
    QVERIFY2(o.ok, qPrintable(o.message));
    qInfo(
        "bundled maps: %d iterations (best at %d), %d solves, distance %.4f, %s, %.1f s in the "
        "worker, %.1f s from the click (building included)",
        o.iterations, o.best_iteration, o.solves, o.distance, qPrintable(o.stop), o.seconds,
        static_cast<double>(t.elapsed()) / 1000);
    QCOMPARE(o.environments.size(), 3);
    QCOMPARE(window_->document()->data().styles.size(), 1);
    // The shipped style came from the same examples: this answer is at least as near.
    QVERIFY(o.distance <= 1.7465556633858805 + 1e-6);
    disconnect(log);
    dock->findChild<QCheckBox*>(QStringLiteral("LearnLogScale"))->setChecked(true);
    dock->setFloating(true);
    dock->resize(1100, 620);
    QTest::qWait(200);
    shot(dock, QStringLiteral("bundled_normal_dock"));
    dock->setFloating(false);
    // Cancelled after three iterations of a fresh Learn: the best so far becomes the style.
    auto* warm = dock->findChild<QCheckBox*>(QStringLiteral("LearnWarm"));
    warm->setChecked(false);
    int reports = 0;
    connect(dock->controller(), &LearnController::progress, this, [&] {
      if (++reports == 3) dock->cancel();
    });
    QVERIFY(click_and_wait(dock, "LearnButton"));
    const LearnOutcome c = learned.takeFirst().at(0).value<LearnOutcome>();
    QVERIFY(c.ok);
    QVERIFY(c.cancelled);
    QVERIFY(c.iterations <= 4);
    qInfo("cancel answered after %.1f ms (at iteration %d)",
          dock->controller()->last_cancel_latency_ms(), c.iterations);
    QVERIFY(dock->status_text().startsWith(QLatin1String("Cancelled after")));
    shot(window_.get(), QStringLiteral("bundled_cancelled"));
  }

  void plotDrawsEveryCurveInItsColour() {
    DistancePlot plot;
    plot.resize(480, 300);
    const int a = plot.add_curve(QStringLiteral("Convex AL"));
    const int b = plot.add_curve(QStringLiteral("Projection AL"));
    for (int i = 1; i <= 20; ++i) {
      plot.add_point(a, i, 3.0 / i);
      plot.add_point(b, i, 3.0 / std::sqrt(i));
    }
    const QImage linear = plot.grab().toImage();
    QVERIFY(colour_pixels(linear, DistancePlot::colour(a)) > 150);
    QVERIFY(colour_pixels(linear, DistancePlot::colour(b)) > 150);
    QVERIFY(colour_pixels(linear, DistancePlot::colour(2)) < 5);  // no third curve
    plot.set_log_scale(true);
    QVERIFY(plot.grab().toImage() != linear);
    QCOMPARE(nice_ticks(0, 10, 5), (QVector<double>{0, 2, 4, 6, 8, 10}));
    QCOMPARE(nice_ticks(0.13, 0.61, 4), (QVector<double>{0.2, 0.4, 0.6}));
    plot.add_point(7, 1, 1);  // no such curve: ignored
    plot.add_point(a, 21, std::nan(""));
    QCOMPARE(plot.points(a).size(), 20);
  }
};

int main(int argc, char** argv) { return run_gui_test<LearningDockTest>(argc, argv); }

#include "learning_dock_test.moc"
