// The studio's preview as a user meets it, under Xvfb: the demo opens on a style moving in its
// environment, solved on the scenario worker's thread (never the UI thread, checked by thread
// identity), with a busy indicator while it works; another style, another start and an
// environment no example came from preview too; a style whose features do not fit gives one
// message and keeps the window as it was.

#include <cmath>

#include <QCheckBox>
#include <QComboBox>
#include <QJsonArray>
#include <QProgressBar>
#include <QSignalSpy>
#include <QSlider>
#include <QStatusBar>
#include <QTest>
#include <QThread>
#include <QUndoStack>

#include "app/studio/add_item.h"
#include "app/studio/blend_dock.h"
#include "app/studio/examples_dock.h"
#include "app/studio/main_window.h"
#include "app/studio/playback.h"
#include "app/studio/preview_controller.h"
#include "app/studio/preview_dock.h"
#include "app/studio/studio_log.h"
#include "tests/studio/gui_test_util.h"

using namespace styleirl::studio;
using namespace styleirl::studio::testing;

namespace {

// The native id of a QThread, read on it.
Qt::HANDLE id_of(QThread* thread) {
  QObject probe;
  probe.moveToThread(thread);
  Qt::HANDLE id = nullptr;
  QMetaObject::invokeMethod(
      &probe, [&id] { id = QThread::currentThreadId(); }, Qt::BlockingQueuedConnection);
  probe.moveToThread(nullptr);
  return id;
}

bool settled(MainWindow& w) { return w.preview()->current() && !w.preview()->busy(); }

}  // namespace

class StudioPreviewTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<MainWindow> window_;

 private slots:
  void cleanup() { window_.reset(); }

  void previewSolvesOnTheWorkerThread() {
    window_ = demo_window();
    QVERIFY(window_);
    MainWindow& w = *window_;
    QTRY_VERIFY_WITH_TIMEOUT(settled(w), 90000);
    const PreviewResultPtr r = w.preview()->current();
    QCOMPARE(r->label, QStringLiteral("normal in map_crates"));
    QCOMPARE(w.playback()->path(), r->path);
    QVERIFY(w.playback()->clock().playing());
    // Built and solved on the worker's thread, which is not the UI thread.
    QVERIFY(r->work_thread != QThread::currentThreadId());
    QCOMPARE(r->work_thread, id_of(w.preview()->worker_thread()));
    QVERIFY(r->built);
    // The controller reaches the goal, and the examples recorded here replay.
    const styleirl::WorldPose end = r->controller_path.back();
    QVERIFY(r->mdp->environment().goal->contains(end.x, end.z));
    QCOMPARE(static_cast<int>(r->example_paths.size()), 3);
    // While the take plays, the solver leaves the renderer a core.
    QCOMPARE(w.preview()->solver_threads(), preview_solver_threads());
    QVERIFY(w.preview_dock()->status_text().contains(QStringLiteral("solved in")));
    QCOMPARE(w.log()->num_warnings(), 0);
  }

  void anotherStyleAndStartSupersede() {
    window_ = demo_window();
    QVERIFY(window_);
    MainWindow& w = *window_;
    QTRY_VERIFY_WITH_TIMEOUT(settled(w), 90000);
    const PreviewResultPtr first = w.preview()->current();
    auto* busy = w.statusBar()->findChild<QProgressBar*>();
    QVERIFY(busy);
    // Two requests at once: the second supersedes the first, and only it is shown.
    const int sent = w.preview()->requests_sent();
    QVERIFY(w.preview_dock()->select_style(QStringLiteral("watchful")));
    QVERIFY(w.preview()->busy());
    QVERIFY(busy->isVisible());
    QVERIFY(w.preview_dock()->select_style(QStringLiteral("playful")));
    QCOMPARE(w.preview()->requests_sent(), sent + 2);
    QTRY_VERIFY_WITH_TIMEOUT(settled(w) && w.preview()->current() != first, 90000);
    QCOMPARE(w.preview()->current()->label, QStringLiteral("playful in map_crates"));
    QVERIFY(!busy->isVisible());
    QVERIFY(!w.preview()->current()->built);  // the MDP came from the cache
    QVERIFY(w.preview()->current()->policy_hash != first->policy_hash);
    // Another start: the character begins there.
    const PreviewResultPtr playful = w.preview()->current();
    QVERIFY(w.preview_dock()->select_start(2));
    QTRY_VERIFY_WITH_TIMEOUT(settled(w) && w.preview()->current() != playful, 90000);
    const styleirl::WorldPose start = w.preview()->current()->controller_path.front();
    QVERIFY(std::abs(start.x - 6.5) < 0.2 && std::abs(start.z - 1.0) < 0.2);
    QCOMPARE(w.playback()->path(), w.preview()->current()->path);
  }

  void anyEnvironmentOfTheScenario() {
    window_ = demo_window();
    QVERIFY(window_);
    MainWindow& w = *window_;
    QTRY_VERIFY_WITH_TIMEOUT(settled(w), 90000);
    // No example was recorded in the garden; the style previews there all the same.
    QVERIFY(w.select_environment(QStringLiteral("map_open_6m")));
    QTRY_VERIFY_WITH_TIMEOUT(
        settled(w) && w.preview()->current()->environment == QStringLiteral("map_open_6m"), 90000);
    QVERIFY(w.preview()->current()->example_paths.empty());
    // The navigation environment takes a navigation style by itself.
    QVERIFY(w.select_environment(QStringLiteral("navigation")));
    QTRY_VERIFY_WITH_TIMEOUT(
        settled(w) && w.preview()->current()->environment == QStringLiteral("navigation"), 90000);
    QCOMPARE(w.preview_dock()->style_name(), QStringLiteral("backward"));
    QCOMPARE(w.playback()->path(), w.preview()->current()->path);
  }

  void aStyleThatDoesNotFitGivesOneMessage() {
    window_ = demo_window();
    QVERIFY(window_);
    MainWindow& w = *window_;
    QTRY_VERIFY_WITH_TIMEOUT(settled(w), 90000);
    const PreviewResultPtr shown = w.preview()->current();
    QSignalSpy messages(w.log(), &StudioLog::message);
    QVERIFY(w.preview_dock()->select_style(QStringLiteral("walk")));  // navigation, on a map
    QTRY_VERIFY_WITH_TIMEOUT(!w.preview()->busy(), 90000);
    QCOMPARE(messages.count(), 1);
    const QString text = messages.front().at(1).toString();
    QVERIFY2(text.contains(QStringLiteral("style 'walk' (navigation) has the features")) &&
                 text.contains(QStringLiteral("cannot be previewed here")),
             qPrintable(text));
    QVERIFY(w.statusBar()->currentMessage().contains(QStringLiteral("style 'walk'")));
    QCOMPARE(w.preview()->current(), shown);  // the last preview still plays
    QCOMPARE(w.playback()->path(), shown->path);
  }

  void anExampleThatNoLongerReplaysIsFlagged() {
    window_ = demo_window();
    QVERIFY(window_);
    MainWindow& w = *window_;
    QTRY_VERIFY_WITH_TIMEOUT(settled(w), 90000);
    auto* examples = w.findChild<ExamplesDock*>();
    QVERIFY(examples);
    const ProjectItem& good = w.document()->data().examples.front();
    QVERIFY(!examples->detail_of(good).contains(QStringLiteral("does not replay")));
    // An example of the normal style whose clips the motion library no longer has.
    QJsonObject broken = good.json;
    broken.insert(QStringLiteral("name"), QStringLiteral("broken"));
    broken.insert(QStringLiteral("clips"), QJsonArray{QStringLiteral("moonwalk:0")});
    w.document()->undo_stack()->push(new AddItem(w.document(), Section::examples,
                                                 {QStringLiteral("broken"), broken},
                                                 QStringLiteral("add")));
    const int warnings = w.log()->num_warnings();
    const qsizetype count = w.document()->data().examples.size();
    QVERIFY(w.preview_dock()->select_start(1));  // a new preview replays the examples again
    QTRY_VERIFY_WITH_TIMEOUT(settled(w) && w.preview()->current()->replays.contains("broken"),
                             90000);
    const ProjectItem& flagged = w.document()->data().examples.back();
    QVERIFY(examples->detail_of(flagged).contains(QStringLiteral("does not replay")));
    QVERIFY(!examples->detail_of(good).contains(QStringLiteral("does not replay")));
    QCOMPARE(w.document()->data().examples.size(), count);  // flagged, not dropped
    QCOMPARE(w.log()->num_warnings(), warnings + 1);
    QVERIFY(w.preview()->current()->example_problems.front().contains(QStringLiteral("moonwalk")));
  }

  void blendSliderChangesThePolicy() {
    window_ = demo_window();
    QVERIFY(window_);
    MainWindow& w = *window_;
    QTRY_VERIFY_WITH_TIMEOUT(settled(w), 90000);
    const PreviewResultPtr normal_style = w.preview()->current();
    const uint64_t normal = normal_style->policy_hash;
    double norm = 0;
    for (double x : normal_style->weights) norm += x * x;
    norm = std::sqrt(norm);
    auto is_normal_alone = [&](const std::vector<double>& w8) {
      if (w8.size() != normal_style->weights.size()) return false;
      for (size_t i = 0; i < w8.size(); ++i) {
        if (std::abs(w8[i] - normal_style->weights[i] / norm) > 1e-9) return false;
      }
      return true;
    };
    BlendDock& b = *w.blend_dock();
    QUndoStack& undo = *w.document()->undo_stack();
    b.chooser(QStringLiteral("normal"))->click();
    b.chooser(QStringLiteral("playful"))->click();
    b.slider(QStringLiteral("normal"))->setValue(50);  // as the keyboard would
    b.on_box()->click();
    QCOMPARE(undo.count(), 4);
    // Normal alone (playful's share 0): the normal style's unit weight vector, and its policy
    // (a warm re-solve gives the policy a cold solve of those weights gives).
    QTRY_VERIFY_WITH_TIMEOUT(settled(w) && w.preview()->current()->label.startsWith(
                                               QStringLiteral("blend of normal 100%, playful 0%")),
                             90000);
    QVERIFY(is_normal_alone(w.preview()->current()->weights));
    QCOMPARE(w.preview()->current()->policy_hash, normal);
    // A drag of playful's slider: live, only the latest value queued behind the running solve,
    // and one undo step.
    const int sent = w.preview()->requests_sent();
    QSlider* playful = b.slider(QStringLiteral("playful"));
    playful->setSliderDown(true);
    for (int v : {10, 30, 50}) playful->setValue(v);
    playful->setSliderDown(false);
    QCOMPARE(undo.count(), 5);
    QTRY_VERIFY_WITH_TIMEOUT(settled(w) && w.preview()->current()->label.startsWith(
                                               QStringLiteral("blend of normal 50%, playful 50%")),
                             90000);
    QCOMPARE(w.preview()->requests_sent(), sent + 2);  // 10 at once, then 50; never 30
    const std::vector<double> blended = w.preview()->current()->weights;
    const uint64_t blended_policy = w.preview()->current()->policy_hash;
    QVERIFY(!is_normal_alone(blended));
    QVERIFY(blended_policy != normal);  // the slider changed the policy
    QCOMPARE(w.playback()->path(), w.preview()->current()->path);
    // Undo puts the slider back and the policy with it; redo brings the blend again.
    undo.undo();
    QCOMPARE(playful->value(), 0);
    QTRY_VERIFY_WITH_TIMEOUT(settled(w) && is_normal_alone(w.preview()->current()->weights), 90000);
    QCOMPARE(w.preview()->current()->policy_hash, normal);
    undo.redo();
    QCOMPARE(playful->value(), 50);
    QTRY_VERIFY_WITH_TIMEOUT(settled(w) && w.preview()->current()->weights == blended, 90000);
    QCOMPARE(w.preview()->current()->policy_hash, blended_policy);
    // Saved as a style: a new entry with the blend's weights, one undo step.
    QString error;
    QVERIFY2(b.save_as_style(QStringLiteral("careful play"), &error), qPrintable(error));
    QCOMPARE(w.document()->data().styles.size(), 10);
    const ProjectItem& saved = w.document()->data().styles.back();
    QCOMPARE(saved.name, QStringLiteral("careful play"));
    styleirl::Result<StyleEntry> style = style_of(saved);
    QVERIFY(style);
    QCOMPARE(style->weights, w.preview()->current()->weights);
    QVERIFY(w.preview_dock()->style_box()->findData(QStringLiteral("careful play")) >= 0);
    QVERIFY(b.chooser(QStringLiteral("careful play")));
    undo.undo();
    QCOMPARE(w.document()->data().styles.size(), 9);
  }
};

int main(int argc, char** argv) { return run_gui_test<StudioPreviewTest>(argc, argv); }

#include "studio_preview_test.moc"
