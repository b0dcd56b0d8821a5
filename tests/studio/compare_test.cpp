// Compare as a user meets it, under Xvfb, on a small map with the demo project's normal and
// playful styles: C splits the viewport, both sides are solved on worker threads (B on its own,
// never the UI thread), both characters are drawn and play in step on the one clock, the two
// policies differ for different styles and agree for the same one; swap and another start
// re-solve B. And the before/after of a refinement: a Learn after a take-over, or a warm
// re-learn, shows the new style on the left and the weights from before on the right.
// With STYLEIRL_COMPARE_SHOTS=DIR set, the window is saved as PNGs there for a look.

#include <QComboBox>
#include <QDir>
#include <QPushButton>
#include <QSplitter>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>
#include <QUndoStack>

#include "app/project/project_file.h"
#include "app/studio/add_style.h"
#include "app/studio/compare_controller.h"
#include "app/studio/compare_dock.h"
#include "app/studio/compare_view.h"
#include "app/studio/drive_controller.h"
#include "app/studio/learning_dock.h"
#include "app/studio/preview_dock.h"
#include "app/studio/viewport_widget.h"
#include "tests/studio/gui_test_util.h"
#include "tests/studio/learn_test_util.h"

using namespace styleirl;
using namespace styleirl::studio;
using namespace styleirl::studio::testing;

namespace {

Qt::HANDLE id_of(QThread* thread) {
  QObject probe;
  probe.moveToThread(thread);
  Qt::HANDLE id = nullptr;
  QMetaObject::invokeMethod(
      &probe, [&id] { id = QThread::currentThreadId(); }, Qt::BlockingQueuedConnection);
  probe.moveToThread(nullptr);
  return id;
}

void shot(QWidget& w, const QString& name) {
  const QString dir = qEnvironmentVariable("STYLEIRL_COMPARE_SHOTS");
  if (!dir.isEmpty()) w.grab().save(QDir(dir).filePath(name + QStringLiteral(".png")));
}

// Both sides shown and solved for what the preview shows.
bool both_ready(MainWindow& w) {
  const PreviewResultPtr& a = w.preview()->current();
  return a && !w.preview()->busy() && w.playback()->path() == a->path &&
         w.compare()->ready_for(a) &&
         w.compare_view()->playback_b()->path() == w.compare()->current()->path;
}

const ProjectItem* style_item(const ProjectData& d, const QString& name) {
  for (const ProjectItem& s : d.styles) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

// Pixels of B's vermillion (the other side's path in A's pane): red over green as 0.44 is, far
// from the orange limbs' 0.69.
int vermillion_pixels(const QImage& image) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const QColor c = image.pixelColor(x, y);
      const double g = c.green() / std::max(1.0, static_cast<double>(c.red()));
      if (c.red() > 120 && c.blue() < 70 && g > 0.3 && g < 0.55) ++n;
    }
  }
  return n;
}

// A Learn's outcome with these weights (over the scenario's features), as the learner gives it.
LearnOutcome outcome(const StyleEntry& like, bool warm) {
  LearnOutcome o;
  o.ok = true;
  o.curve = o.algorithm = QStringLiteral("Convex AL");
  for (const std::string& f : like.features) {
    o.scenario_features << QString::fromStdString(f);
    o.learned_features << QString::fromStdString(f);
  }
  o.weights = like.weights;
  o.warm = warm;
  o.environments = {QStringLiteral("small_map")};
  return o;
}

}  // namespace

class CompareTest : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  std::unique_ptr<MainWindow> window_;

  // The small map and navigation, two scripted examples, and the demo project's map styles
  // normal and playful and navigation styles walk and run.
  MainWindow* open() {
    qputenv("STYLEIRL_RECOVERY_DIR", dir_.filePath(QStringLiteral("recovery")).toUtf8());
    auto lib = styleirl::testing::starter_clips();
    Result<std::shared_ptr<const ScenarioMdp>> m =
        build_scenario(styleirl::testing::small_map(), lib);
    if (!m) return nullptr;
    ProjectData d = new_project(QString::fromStdString(assets_dir() + "/motions"));
    d.environments.push_back(environment_item(styleirl::testing::small_map()));
    d.environments.push_back(environment_item(styleirl::testing::small_navigation()));
    for (const ScenarioExample& e : scripted_examples(**m, 2))
      d.examples.push_back(example_item(e));
    const ProjectRead demo =
        read_project(QString::fromStdString(assets_dir() + "/projects/demo.styleirl"));
    if (!demo.ok) return nullptr;
    for (const char* name : {"normal", "playful", "walk", "run"}) {
      const ProjectItem* s = style_item(demo.data, QLatin1String(name));
      if (!s) return nullptr;
      d.styles.push_back(*s);
    }
    const QString path = dir_.filePath(QStringLiteral("compare.styleirl"));
    QString error;
    if (!write_project(d, path, &error)) return nullptr;
    window_ = project_window(path);
    return window_.get();
  }

 private slots:
  void cleanup() { window_.reset(); }

  void bothStylesPlayInStepOnWorkers() {
    MainWindow* w = open();
    QVERIFY(w);
    QCOMPARE(w->preview_dock()->style_name(), QStringLiteral("normal"));
    QVERIFY(!w->compare_view()->viewport_b()->isVisible());
    // C, with the viewport's focus, splits it; B is the other style of the map scenario.
    w->viewport()->setFocus();
    QTest::keyClick(w->viewport(), Qt::Key_C);
    QVERIFY(w->compare()->enabled());
    QVERIFY(w->compare_view()->comparing());
    QVERIFY(w->compare_view()->viewport_b()->isVisible());
    QCOMPARE(w->compare_dock()->style_b_box()->currentData().toString(), QStringLiteral("playful"));
    QCOMPARE(w->compare_dock()->style_a_box()->currentData().toString(), QStringLiteral("normal"));
    QTRY_VERIFY_WITH_TIMEOUT(both_ready(*w), 120000);
    const PreviewResultPtr a = w->preview()->current();
    const PreviewResultPtr b = w->compare()->current();
    // B was built and solved on its own worker, not on the UI thread nor the preview's.
    QVERIFY(b->work_thread != QThread::currentThreadId());
    QCOMPARE(b->work_thread, id_of(w->compare()->worker()->worker_thread()));
    QVERIFY(b->work_thread != a->work_thread);
    QCOMPARE(b->environment, QStringLiteral("small_map"));
    QCOMPARE(b->label, QStringLiteral("playful in small_map"));
    // Different styles, different policies; both from the one start.
    QVERIFY(a->weights != b->weights);
    QVERIFY(a->policy_hash != b->policy_hash);
    QCOMPARE(a->trajectory.steps.front().state, b->trajectory.steps.front().state);
    QVERIFY(w->compare_dock()->status_text().contains(QStringLiteral("The policies differ")));
    QVERIFY(feature_differences(*a, *a).isEmpty());
    QVERIFY(w->compare_view()->header_a().contains(QStringLiteral("normal in small_map")));
    QVERIFY(w->compare_view()->header_b().contains(QStringLiteral("playful in small_map")));

    // One clock: it runs as long as the longer take; B is moved with it everywhere.
    Playback* pa = w->playback();
    Playback* pb = w->compare_view()->playback_b();
    QCOMPARE(pa->clock().duration(), std::max(a->path->seconds(), b->path->seconds()));
    QVERIFY(!pb->clock().playing());
    auto in_step = [&] {
      return std::abs(pb->clock().time() - std::min(pa->clock().time(), b->path->seconds())) < 1e-9;
    };
    pa->play();
    QTest::qWait(600);
    QVERIFY(pa->clock().time() > 0);
    QVERIFY(in_step());
    pa->pause();
    QVERIFY(in_step());
    pa->seek(0.8 * pa->clock().duration());
    QVERIFY(in_step());
    const std::vector<Eigen::Vector3d> late = pb->world_positions();
    pa->step_clip();
    QVERIFY(in_step());
    pa->seek(0.1);
    QVERIFY(in_step());
    QVERIFY(pose_distance(late, pb->world_positions()) > 0.05);  // B's character moved

    // Both characters are drawn, each in its pane.
    w->compare_view()->snap_cameras();
    QTest::qWait(100);
    const ColourCount in_a = count_limb_colours(w->viewport()->grabFramebuffer());
    const ColourCount in_b = count_limb_colours(w->compare_view()->viewport_b()->grabFramebuffer());
    QVERIFY2(in_a.left > 50 && in_a.right > 50, "A's character is drawn");
    QVERIFY2(in_b.left > 50 && in_b.right > 50, "B's character is drawn");
    // A's pane draws B's controller path in B's colour, with the controller-path overlay only.
    const int with_path = vermillion_pixels(w->viewport()->grabFramebuffer());
    QVERIFY2(with_path > 30, qPrintable(QString::number(with_path)));
    OverlayToggles off = w->viewport()->overlays();
    off.controller_path = false;
    w->viewport()->set_overlays(off);
    QTRY_VERIFY(!w->compare_view()->viewport_b()->overlays().controller_path);
    QVERIFY(vermillion_pixels(w->viewport()->grabFramebuffer()) < with_path / 10);
    off.controller_path = true;
    w->viewport()->set_overlays(off);
    // One view: an orbit in B turns A too.
    w->compare_view()->viewport_b()->camera().orbit(0.4f, 0.0f);
    w->compare_view()->viewport_b()->update();
    QTRY_COMPARE(w->viewport()->camera().yaw, w->compare_view()->viewport_b()->camera().yaw);
    shot(*w, QStringLiteral("compare_small_map"));

    // C again: the viewport alone, and the clock the preview's own length.
    QTest::keyClick(w->viewport(), Qt::Key_C);
    QVERIFY(!w->compare()->enabled());
    QVERIFY(!w->compare_view()->viewport_b()->isVisible());
    QCOMPARE(pa->clock().duration(), a->path->seconds());
  }

  void theSameStyleAgreesAndSwapAndStartReSolve() {
    MainWindow* w = open();
    QVERIFY(w);
    CompareDock* dock = w->compare_dock();
    QVERIFY(dock->select_b(QStringLiteral("normal")));
    dock->toggle_action()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(both_ready(*w), 120000);
    QCOMPARE(w->compare()->current()->policy_hash, w->preview()->current()->policy_hash);
    QVERIFY(dock->status_text().contains(QStringLiteral("same policy")));

    // Playful on the right, then swapped: playful previews on the left, normal on the right.
    dock->style_b_box()->setCurrentIndex(dock->style_b_box()->findData(QStringLiteral("playful")));
    QTRY_VERIFY_WITH_TIMEOUT(both_ready(*w) && w->compare()->current()->label.startsWith("playful"),
                             120000);
    QTest::mouseClick(dock->swap_button(), Qt::LeftButton);
    QCOMPARE(w->preview_dock()->style_name(), QStringLiteral("playful"));
    QTRY_VERIFY_WITH_TIMEOUT(both_ready(*w) && w->preview()->current()->label.startsWith("playful"),
                             120000);
    QCOMPARE(w->compare()->current()->label, QStringLiteral("normal in small_map"));
    QCOMPARE(dock->style_a_box()->currentData().toString(), QStringLiteral("playful"));

    // Another start: B follows the preview there.
    const PreviewResultPtr before = w->compare()->current();
    QVERIFY(w->preview_dock()->select_start(1));
    QTRY_VERIFY_WITH_TIMEOUT(both_ready(*w) && w->compare()->current() != before, 120000);
    QCOMPARE(w->compare()->current()->trajectory.steps.front().state,
             w->preview()->current()->trajectory.steps.front().state);
    QVERIFY(w->compare()->current()->trajectory.steps.front().state !=
            before->trajectory.steps.front().state);
  }

  void bFollowsTheEnvironmentToAnotherScenario() {
    MainWindow* w = open();
    QVERIFY(w);
    w->compare_dock()->toggle_action()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(both_ready(*w), 120000);
    QCOMPARE(w->compare()->current()->label, QStringLiteral("playful in small_map"));
    // Navigation: the preview takes its first style, B another of the same scenario.
    QVERIFY(w->select_environment(QStringLiteral("small_navigation")));
    QTRY_VERIFY_WITH_TIMEOUT(
        both_ready(*w) && w->preview()->current()->environment == "small_navigation", 120000);
    QCOMPARE(w->preview()->current()->label, QStringLiteral("walk in small_navigation"));
    QCOMPARE(w->compare()->current()->label, QStringLiteral("run in small_navigation"));
    QVERIFY(w->compare()->last_error().isEmpty());
    QVERIFY(w->preview()->current()->policy_hash != w->compare()->current()->policy_hash);
    // Their rollouts differ, and the dock names the features that tell them apart.
    QVERIFY(w->preview()->current()->trajectory != w->compare()->current()->trajectory);
    QVERIFY(!feature_differences(*w->preview()->current(), *w->compare()->current()).isEmpty());
    QVERIFY(w->compare_dock()->status_text().contains(QStringLiteral("Along the paths")));
    QCOMPARE(w->playback()->clock().duration(), std::max(w->preview()->current()->path->seconds(),
                                                         w->compare()->current()->path->seconds()));
  }

  void beforeAndAfterARefinement() {
    MainWindow* w = open();
    QVERIFY(w);
    ProjectDocument* doc = w->document();
    Result<StyleEntry> normal = style_of(*style_item(doc->data(), QStringLiteral("normal")));
    Result<StyleEntry> playful = style_of(*style_item(doc->data(), QStringLiteral("playful")));
    QVERIFY(normal && playful);
    // A first Learn (cold, no take-over) refines nothing: Compare stays off.
    auto learn = [&](const StyleEntry& like, bool warm, const QString& name) {
      const LearnOutcome o = outcome(like, warm);
      doc->undo_stack()->push(new AddStyle(doc, style_entry(o, name, QStringLiteral("map"))));
      emit w->learning()->learned(o);
    };
    learn(*normal, false, QStringLiteral("mine"));
    QVERIFY(!w->compare()->enabled());
    // A warm re-learn: "mine 2" on the left, "mine" as it was on the right.
    learn(*playful, true, QStringLiteral("mine 2"));
    QVERIFY(w->compare()->enabled());
    QCOMPARE(w->preview_dock()->style_name(), QStringLiteral("mine 2"));
    QVERIFY(w->compare()->style()->snapshot);
    QCOMPARE(w->compare()->style()->label, QStringLiteral("mine (before refinement)"));
    QCOMPARE(w->compare()->style()->style.weights, normal->weights);
    QTRY_VERIFY_WITH_TIMEOUT(both_ready(*w) && w->preview()->current()->label.startsWith("mine 2"),
                             120000);
    QVERIFY(w->preview()->current()->policy_hash != w->compare()->current()->policy_hash);
    QVERIFY(w->compare_view()->header_b().contains(QStringLiteral("mine (before refinement)")));
    shot(*w, QStringLiteral("compare_before_after"));
    // The snapshot outlives its style: undoing "mine 2" and "mine" keeps it listed.
    doc->undo_stack()->undo();
    doc->undo_stack()->undo();
    QVERIFY(w->compare_dock()->style_b_box()->findData(
                QStringLiteral("mine (before refinement)")) >= 0);

    // Take over, record a correction, and Learn (cold): the style taken over is the before.
    // Beside a recording B shows nothing (there is no preview to match).
    QVERIFY(w->preview_dock()->select_style(QStringLiteral("playful")));
    DriveController* d = w->drive();
    d->prepare();
    QTRY_VERIFY_WITH_TIMEOUT(d->mdp() != nullptr, 60000);
    d->start_input();
    ViewportWidget* v = w->viewport();
    w->activateWindow();
    v->setFocus();
    QTest::keyClick(v, Qt::Key_R);
    QTRY_VERIFY_WITH_TIMEOUT(d->recording(), 30000);
    QTRY_VERIFY(w->compare_view()->header_b().contains(QStringLiteral("beside the preview only")));
    QVERIFY(!w->compare_view()->playback_b()->path());
    QTest::keyPress(v, Qt::Key_W);
    QTRY_VERIFY_WITH_TIMEOUT(d->session()->recording()->steps().size() >= 4, 60000);
    QTest::keyRelease(v, Qt::Key_W);
    QTest::keyClick(v, Qt::Key_R);
    QVERIFY(!d->recording());
    w->playback()->pause();
    const ClipPath& recorded = *w->playback()->path();
    w->playback()->seek(recorded.clip_start(2) / recorded.motion().fps + 0.05);
    QTest::keyClick(v, Qt::Key_T);
    QVERIFY(d->recording());
    QTRY_VERIFY_WITH_TIMEOUT(d->session()->recording()->steps().size() >= 2, 60000);
    QTest::keyClick(v, Qt::Key_R);
    QVERIFY(!d->recording());
    learn(*normal, false, QStringLiteral("corrected"));
    QVERIFY(w->compare()->enabled());
    QCOMPARE(w->preview_dock()->style_name(), QStringLiteral("corrected"));
    QCOMPARE(w->compare()->style()->label, QStringLiteral("playful (before refinement)"));
    QCOMPARE(w->compare()->style()->style.weights, playful->weights);
    QTRY_VERIFY_WITH_TIMEOUT(both_ready(*w) && w->preview()->current()->label.startsWith("corr"),
                             120000);
    QVERIFY(w->preview()->current()->policy_hash != w->compare()->current()->policy_hash);
  }
};

int main(int argc, char** argv) { return run_gui_test<CompareTest>(argc, argv); }

#include "compare_test.moc"
