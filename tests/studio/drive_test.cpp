// Drive mode and recording, as a designer uses them, under Xvfb: R starts recording in the
// selected environment, the keyboard (Qt Test key events), a gamepad (SDL's virtual joystick)
// or an input script steers, each step's clip is the one the documented rule
// (core/scenario/steering.h) predicts from the input read, stopping adds the example through one
// undo command, and the example replays exactly (its steps and feature expectations are the
// recording's). A pad unplugged mid-recording pauses it and keeps what was recorded; a studio
// killed with SIGKILL mid-recording leaves a journal that the next start recovers.
// STYLEIRL_TEST_SHOTS=DIR saves screenshots of the window while driving.

#include <SDL.h>
#include <signal.h>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QProcess>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include "app/studio/drive_controller.h"
#include "app/studio/example_items.h"
#include "app/studio/examples_dock.h"
#include "app/studio/input/recording_journal.h"
#include "app/studio/main_window.h"
#include "app/studio/mdp_cache.h"
#include "app/studio/motion_controller.h"
#include "app/studio/playback.h"
#include "app/studio/preview_controller.h"
#include "app/studio/viewport_widget.h"
#include "core/scenario/examples.h"
#include "core/scenario/steering.h"
#include "tests/studio/gui_test_util.h"

using namespace styleirl;
using namespace styleirl::studio;
using namespace styleirl::studio::testing;

namespace {

QString fixture() {
  return QStringLiteral(STYLEIRL_SOURCE_DIR "/tests/studio/drive/drive.styleirl");
}

// The fixture with an absolute motion path, written to dir (so it can be locked and saved).
QString project_copy(const QTemporaryDir& dir) {
  QFile in(fixture());
  if (!in.open(QIODevice::ReadOnly)) return {};
  QJsonObject o = QJsonDocument::fromJson(in.readAll()).object();
  QJsonObject lib = o.value(QLatin1String("motion_library")).toObject();
  lib.insert(QLatin1String("path"), QStringLiteral(STYLEIRL_SOURCE_DIR "/assets/motions"));
  o.insert(QLatin1String("motion_library"), lib);
  return write_file(dir, QStringLiteral("drive.styleirl"), QJsonDocument(o).toJson());
}

// project_copy with the demo project's map style "playful", which previews on its map.
QString project_with_style(const QTemporaryDir& dir) {
  const QString copy = project_copy(dir);
  QFile demo(QStringLiteral(STYLEIRL_SOURCE_DIR "/assets/projects/demo.styleirl"));
  QFile in(copy);
  if (copy.isEmpty() || !demo.open(QIODevice::ReadOnly) || !in.open(QIODevice::ReadOnly)) {
    return {};
  }
  QJsonObject o = QJsonDocument::fromJson(in.readAll()).object();
  in.close();
  QJsonArray styles;
  for (const QJsonValue& st :
       QJsonDocument::fromJson(demo.readAll()).object().value(QLatin1String("styles")).toArray()) {
    if (st.toObject().value(QLatin1String("name")).toString() == QLatin1String("playful")) {
      styles.append(st);
    }
  }
  if (styles.isEmpty()) return {};
  o.insert(QLatin1String("styles"), styles);
  return write_file(dir, QStringLiteral("drive.styleirl"), QJsonDocument(o).toJson());
}

void save_shot(MainWindow& w, const QString& name) {
  const QString dir = qEnvironmentVariable("STYLEIRL_TEST_SHOTS");
  if (dir.isEmpty()) return;
  QDir().mkpath(dir);
  w.grab().save(QDir(dir).filePath(name + QStringLiteral(".png")));
}

int steps_of(DriveController* d) {
  return d->recording() ? static_cast<int>(d->session()->recording()->steps().size()) : -1;
}

double discounted_sum(const ScenarioMdp& m, const Trajectory& t, int k) {
  double sum = 0, g = 1;
  for (const Step& s : t.steps) {
    sum += g * m.mdp().phi(m.mdp().first_edge(s.state) + s.action)[k];
    g *= m.mdp().gamma();
  }
  return sum;
}

}  // namespace

class DriveTest : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir dir_;
  std::unique_ptr<MainWindow> window_;

  // A shown window on the drive fixture with `env` selected and its MDP built.
  MainWindow* open(const QString& env, const QString& project = QString(), bool input = true) {
    qputenv("STYLEIRL_RECOVERY_DIR", dir_.filePath(QStringLiteral("recovery")).toUtf8());
    window_ = std::make_unique<MainWindow>();
    window_->set_interactive(false);
    window_->resize(1500, 920);
    window_->show();
    if (!QTest::qWaitForWindowExposed(window_.get())) return nullptr;
    window_->activateWindow();
    if (!QTest::qWaitForWindowActive(window_.get())) return nullptr;
    if (!window_->open_project(project.isEmpty() ? fixture() : project)) return nullptr;
    if (!window_->select_environment(env)) return nullptr;
    if (!QTest::qWaitFor([&] { return window_->motion()->motion() != nullptr; }, 60000)) {
      return nullptr;
    }
    window_->drive()->prepare();
    if (!QTest::qWaitFor([&] { return window_->drive()->mdp() != nullptr; }, 120000)) {
      return nullptr;
    }
    if (input) window_->drive()->start_input();
    return window_.get();
  }

  // Every step's clip is the rule's choice for the input it read, from the state the MDP says
  // the step before led to (the map: the stick's world heading from the camera's yaw).
  static void check_rule(const ScenarioMdp& m, StateId start,
                         const std::vector<RecordedStep>& steps, double yaw) {
    StateId s = start;
    for (size_t k = 0; k < steps.size(); ++k) {
      const RecordedStep& r = steps[k];
      const InputState& in = r.input;
      if (m.kind() == ScenarioKind::kMap) QCOMPARE(r.state, s);
      SteeringInput si;
      si.direction = steering_direction(m, r.state, stick_heading(in.x, in.y, yaw));
      si.speed = in.speed;
      si.jump = in.jump;
      si.stop = in.stop;
      si.run = in.run;
      const ClipScore c = choose_clip(m, r.state, si);
      QCOMPARE(c.clip, r.clip);
      QCOMPARE(c.action, r.action);
      s = m.mdp().next(m.mdp().first_edge(r.state) + r.action);
    }
  }

  // The examples added replay exactly: the recording's pieces, step for step, and their
  // feature expectations.
  static void check_replay(const ScenarioMdp& m, const QVector<ProjectItem>& items,
                           const std::vector<Trajectory>& pieces) {
    QCOMPARE(static_cast<size_t>(items.size()), pieces.size());
    for (qsizetype i = 0; i < items.size(); ++i) {
      QString error;
      const std::optional<ScenarioExample> ex = item_example(items[i], &error);
      QVERIFY2(ex.has_value(), qPrintable(error));
      Result<Trajectory> t = encode_example(m, *ex);
      QVERIFY2(t.ok(), t.ok() ? "" : t.error().c_str());
      Trajectory head = *t;
      head.steps.resize(std::min(head.steps.size(), pieces[i].steps.size()));
      QVERIFY(head == pieces[i]);
      for (int k = 0; k < m.mdp().num_features(); ++k) {
        QCOMPARE(discounted_sum(m, head, k), discounted_sum(m, pieces[i], k));
      }
    }
  }

 private slots:
  void cleanup() { window_.reset(); }

  void keyboardRecordingFollowsTheRuleAndReplays() {
    MainWindow* w = open(QStringLiteral("Open map"));
    QVERIFY(w);
    DriveController* d = w->drive();
    ViewportWidget* v = w->viewport();
    QTRY_VERIFY_WITH_TIMEOUT(v->hasFocus(), 5000);  // a designer can drive at once
    const double yaw = v->camera().yaw;
    const qsizetype before = w->document()->data().examples.size();
    QTest::keyClick(v, Qt::Key_R);
    QTRY_VERIFY_WITH_TIMEOUT(d->recording(), 30000);
    QCOMPARE(d->mode(), DriveController::Mode::drive);
    const StateId start = d->session()->recording()->start();
    QTest::keyPress(v, Qt::Key_W);
    QTRY_VERIFY_WITH_TIMEOUT(steps_of(d) >= 6, 60000);
    {
      // Space is jump in Drive, not the preview's play / pause: nothing pauses the playback.
      QSignalSpy playing(w->playback(), &Playback::playing_changed);
      QTest::keyClick(v, Qt::Key_Space);
      QTest::qWait(50);
      for (const QList<QVariant>& e : playing) QVERIFY(e.at(0).toBool());
    }
    save_shot(*w, QStringLiteral("drive_keyboard_forward"));
    QVERIFY(d->hud_text().contains(QStringLiteral("REC")));
    QVERIFY(d->hud_text().contains(QStringLiteral("next")));
    QTest::keyPress(v, Qt::Key_D);
    const int at_d = steps_of(d);
    QTRY_VERIFY_WITH_TIMEOUT(steps_of(d) >= at_d + 4, 60000);
    QTest::keyRelease(v, Qt::Key_D);
    QTest::keyRelease(v, Qt::Key_W);
    save_shot(*w, QStringLiteral("drive_keyboard_turn"));
    const std::vector<RecordedStep> steps = d->session()->recording()->steps();
    const std::vector<Trajectory> pieces = d->session()->recording()->pieces();
    const ScenarioMdpPtr mdp = d->session()->recording()->mdp_ptr();
    QTest::keyClick(v, Qt::Key_R);
    QVERIFY(!d->recording());
    QCOMPARE(d->mode(), DriveController::Mode::preview);

    // The keys were read: W is forward in the view, W with D the diagonal.
    int forward = 0, diagonal = 0;
    for (const RecordedStep& r : steps) {
      forward += r.input.y == 1.0f ? 1 : 0;
      diagonal += r.input.x > 0.7f && r.input.y > 0.7f ? 1 : 0;
    }
    QVERIFY(forward >= 3);
    QVERIFY(diagonal >= 3);
    check_rule(*mdp, start, steps, yaw);

    // One undo command added one example (a map recording is one piece) with every clip.
    const QVector<ProjectItem>& now = w->document()->data().examples;
    QCOMPARE(now.size(), before + 1);
    QVERIFY(w->document()->undo_stack()->undoText().startsWith(QStringLiteral("Record")));
    const std::vector<Trajectory> stored_pieces = pieces;
    QVERIFY(steps.size() >= stored_pieces.front().steps.size());
    check_replay(*mdp, now.mid(before), stored_pieces);
    w->document()->undo_stack()->undo();
    QCOMPARE(w->document()->data().examples.size(), before);
    w->document()->undo_stack()->redo();
    QCOMPARE(w->document()->data().examples.size(), before + 1);
    // The journal is gone: the example is safe in the project.
    QVERIFY(findAbandonedJournals(dir_.filePath(QStringLiteral("recovery"))).empty());
  }

  void navigationStickSetsTheDesiredDirection() {
    MainWindow* w = open(QStringLiteral("Open ground"));
    QVERIFY(w);
    DriveController* d = w->drive();
    ViewportWidget* v = w->viewport();
    const double yaw = v->camera().yaw;
    QTest::keyClick(v, Qt::Key_R);
    QTRY_VERIFY_WITH_TIMEOUT(d->recording(), 30000);
    const StateId start = d->session()->recording()->start();
    QTest::keyPress(v, Qt::Key_D);
    QTRY_VERIFY_WITH_TIMEOUT(steps_of(d) >= 5, 60000);
    QTest::keyRelease(v, Qt::Key_D);
    QTest::keyPress(v, Qt::Key_A);
    const int at_a = steps_of(d);
    QTRY_VERIFY_WITH_TIMEOUT(steps_of(d) >= at_a + 5, 60000);
    QTest::keyRelease(v, Qt::Key_A);
    save_shot(*w, QStringLiteral("drive_navigation"));
    const Recording& rec = *d->session()->recording();
    const std::vector<RecordedStep> steps = rec.steps();
    const std::vector<Trajectory> pieces = rec.pieces();
    const ScenarioMdpPtr mdp = rec.mdp_ptr();
    // The first step with D held: its state holds the stick's direction relative to the
    // character's facing then.
    const ScenarioMdp& m = *mdp;
    const double slot = 2 * M_PI / m.environment().grid.direction_slots;
    double facing = m.world_pose(start).heading;
    bool checked = false;
    for (const RecordedStep& r : steps) {
      if (!checked && r.input.x == 1.0f) {
        const double want = wrap_angle(stick_heading(1, 0, yaw) - facing);
        QVERIFY(std::abs(wrap_angle(steering_direction(m, r.state, 0) - want)) <= slot / 2 + 1e-9);
        QVERIFY(r.new_piece || r.state == steps.front().state);
        checked = true;
      }
      facing += m.landing(m.mdp().first_edge(r.state) + r.action)->target.dtheta;
    }
    QVERIFY(checked);
    check_rule(m, start, steps, yaw);
    QVERIFY(pieces.size() >= 2);  // D, then A: the desired direction changed
    const qsizetype before = w->document()->data().examples.size();
    QTest::keyClick(v, Qt::Key_R);
    QVERIFY(!d->recording());
    const QVector<ProjectItem>& now = w->document()->data().examples;
    QCOMPARE(now.size(), before + static_cast<qsizetype>(pieces.size()));
    check_replay(m, now.mid(before), pieces);
    w->document()->undo_stack()->undo();  // one command for all the pieces
    QCOMPARE(w->document()->data().examples.size(), before);
  }

  void gamepadRecordingPausesWhenUnplugged() {
    MainWindow* w = open(QStringLiteral("Open map"));
    QVERIFY(w);
    DriveController* d = w->drive();
    SDL_VirtualJoystickDesc desc;
    SDL_zero(desc);
    desc.version = SDL_VIRTUAL_JOYSTICK_DESC_VERSION;
    desc.type = SDL_JOYSTICK_TYPE_GAMECONTROLLER;
    desc.naxes = SDL_CONTROLLER_AXIS_MAX;
    desc.nbuttons = SDL_CONTROLLER_BUTTON_MAX;
    desc.name = "Drive test pad";
    QVERIFY(SDL_JoystickAttachVirtualEx(&desc) >= 0);
    QTRY_VERIFY_WITH_TIMEOUT(d->input_description().contains(QStringLiteral("Drive test pad")),
                             5000);
    SDL_Joystick* pad = SDL_JoystickFromInstanceID(SDL_JoystickGetDeviceInstanceID(0));
    QVERIFY(pad);
    // Start [Menu] records; the stick pushed forward steers.
    SDL_JoystickSetVirtualButton(pad, SDL_CONTROLLER_BUTTON_START, 1);
    QTRY_VERIFY_WITH_TIMEOUT(d->recording(), 30000);
    SDL_JoystickSetVirtualButton(pad, SDL_CONTROLLER_BUTTON_START, 0);
    const StateId start = d->session()->recording()->start();
    SDL_JoystickSetVirtualAxis(pad, SDL_CONTROLLER_AXIS_LEFTY, -32767);
    QTRY_VERIFY_WITH_TIMEOUT(steps_of(d) >= 5, 60000);
    QVERIFY(w->statusBar()
                ->findChild<QLabel*>(QStringLiteral("InputLabel"))
                ->text()
                .contains(QStringLiteral("Drive test pad")));

    // Unplugged: paused, nothing lost, nothing added while it is out.
    QVERIFY(SDL_JoystickDetachVirtual(0) == 0);
    QTRY_VERIFY_WITH_TIMEOUT(d->paused(), 5000);
    const int kept = steps_of(d);
    QVERIFY(kept >= 5);
    QVERIFY(d->hud_text().contains(QStringLiteral("PAUSED")));
    save_shot(*w, QStringLiteral("drive_pad_unplugged"));
    QTest::qWait(1500);
    QCOMPARE(steps_of(d), kept);
    QVERIFY(!w->playback()->clock().playing());
    const std::vector<RecordedStep> steps = d->session()->recording()->steps();
    const double yaw = w->viewport()->camera().yaw;
    check_rule(*d->mdp(), start, steps, yaw);
    int forward = 0;
    for (const RecordedStep& r : steps) forward += r.input.y > 0.99f ? 1 : 0;
    QVERIFY(forward >= 3);

    // Plugged back in: it goes on. R stops, keeping everything.
    QVERIFY(SDL_JoystickAttachVirtualEx(&desc) >= 0);
    QTRY_VERIFY_WITH_TIMEOUT(!d->paused(), 5000);
    const qsizetype before = w->document()->data().examples.size();
    QTest::keyClick(w->viewport(), Qt::Key_R);
    QVERIFY(!d->recording());
    QCOMPARE(w->document()->data().examples.size(), before + 1);
    std::optional<ScenarioExample> ex = item_example(w->document()->data().examples.back());
    QVERIFY(ex && ex->clips.size() >= static_cast<size_t>(kept));
    SDL_JoystickDetachVirtual(0);
  }

  void scriptRecordingFollowsTheRule() {
    MainWindow* w = open(QStringLiteral("Open map"), QString(), false);
    QVERIFY(w);
    DriveController* d = w->drive();
    Result<ScriptSource> script = ScriptSource::parse(
        "0.1 record\n1.5 dir=0,1\n4.0 dir=-1,1\n6.0 dir=-1,1 record\n8.0 dir=-1,1\n", "drive.txt");
    QVERIFY(script.ok());
    d->set_script(std::make_unique<ScriptSource>(std::move(*script)));
    QSignalSpy stopped(d, &DriveController::recording_stopped);
    std::vector<RecordedStep> steps;
    StateId start = 0;
    connect(d->session(), &DriveSession::stepped, this, [&] {
      steps = d->session()->recording()->steps();
      start = d->session()->recording()->start();
    });
    const qsizetype before = w->document()->data().examples.size();
    d->start_input();
    QTRY_VERIFY_WITH_TIMEOUT(stopped.count() == 1, 60000);
    QCOMPARE(w->document()->data().examples.size(), before + 1);
    QVERIFY(steps.size() >= 4);
    check_rule(*d->mdp(), start, steps, w->viewport()->camera().yaw);
    int left_forward = 0;
    for (const RecordedStep& r : steps) left_forward += r.input.x < -0.7f ? 1 : 0;
    QVERIFY(left_forward >= 1);
  }

  void killedRecordingIsRecovered() {
    QTemporaryDir dir;
    const QString project = project_copy(dir);
    QVERIFY(!project.isEmpty());
    const QString recovery = dir.filePath(QStringLiteral("recovery"));
    const QString script = write_file(dir, QStringLiteral("drive.txt"),
                                      "0.2 record\n2.5 dir=0,1\n5.0 dir=1,1\n8.0 dir=-1,1\n");
    QProcess child;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("STYLEIRL_RECOVERY_DIR"), recovery);
    env.insert(QStringLiteral("XDG_CONFIG_HOME"), dir.filePath(QStringLiteral("config")));
    env.insert(QStringLiteral("XDG_DATA_HOME"), dir.filePath(QStringLiteral("data")));
    child.setProcessEnvironment(env);
    child.start(QStringLiteral(STYLEIRL_STUDIO_BIN),
                {project, QStringLiteral("--environment"), QStringLiteral("Open map"),
                 QStringLiteral("--input-script"), script});
    QVERIFY(child.waitForStarted());
    // Kill it once the journal holds six steps (two header lines before them). The script holds
    // record for seconds: a studio starting on a busy machine may not poll for a while, and a
    // script is read at the time of each poll.
    auto journal_lines = [&] {
      const QStringList files = QDir(recovery).entryList({QStringLiteral("*.journal")});
      if (files.isEmpty()) return 0;
      QFile f(QDir(recovery).filePath(files.front()));
      if (!f.open(QIODevice::ReadOnly)) return 0;
      return static_cast<int>(f.readAll().count('\n'));
    };
    QTRY_VERIFY_WITH_TIMEOUT(journal_lines() >= 8, 120000);
    QCOMPARE(::kill(static_cast<pid_t>(child.processId()), SIGKILL), 0);
    QVERIFY(child.waitForFinished());
    QCOMPARE(child.exitStatus(), QProcess::CrashExit);
    const std::vector<AbandonedJournal> left = findAbandonedJournals(recovery);
    QCOMPARE(left.size(), size_t{1});
    QVERIFY(left.front().contents.ok());
    const size_t written = left.front().contents->steps.size();
    QVERIFY(written >= 6);

    // The next start recovers every complete step, as one example that replays.
    MainWindow* w = open(QStringLiteral("Open map"), project);
    QVERIFY(w);
    qputenv("STYLEIRL_RECOVERY_DIR", recovery.toUtf8());
    QCOMPARE(w->drive()->recover(false), 1);
    const QVector<ProjectItem>& ex = w->document()->data().examples;
    QCOMPARE(ex.size(), qsizetype{1});
    std::optional<ScenarioExample> e = item_example(ex.front());
    QVERIFY(e.has_value());
    QCOMPARE(e->clips.size(), written);
    Result<Trajectory> t = encode_example(*w->drive()->mdp(), *e);
    QVERIFY2(t.ok(), t.ok() ? "" : t.error().c_str());
    QVERIFY(w->document()->undo_stack()->undoText().startsWith(QStringLiteral("Recover")));
    QVERIFY(findAbandonedJournals(recovery).empty());
  }

  void takeOverFromThePausedPreview() {
    MainWindow* w = open(QStringLiteral("Open map"));
    QVERIFY(w);
    DriveController* d = w->drive();
    ViewportWidget* v = w->viewport();
    QVERIFY(!d->take_over());  // the wander plays: no MDP state to take over from
    QVERIFY(!d->recording());
    QTest::keyClick(v, Qt::Key_R);
    QTRY_VERIFY_WITH_TIMEOUT(d->recording(), 30000);
    QTest::keyPress(v, Qt::Key_W);
    QTRY_VERIFY_WITH_TIMEOUT(steps_of(d) >= 6, 60000);
    QTest::keyRelease(v, Qt::Key_W);
    const std::vector<Trajectory> pieces = d->session()->recording()->pieces();
    QTest::keyClick(v, Qt::Key_R);
    QVERIFY(!d->recording());
    // Pause the recording's playback inside its fourth clip and take over there.
    w->playback()->pause();
    const ClipPath& path = *w->playback()->path();
    w->playback()->seek(path.clip_start(3) / path.motion().fps + 0.05);
    QCOMPARE(w->playback()->current_clip(), 3);
    QTest::keyClick(v, Qt::Key_T);
    QVERIFY(d->recording());
    const StateId from = pieces.front().steps[3].state;
    QCOMPARE(d->session()->recording()->start(), from);
    QTRY_VERIFY_WITH_TIMEOUT(steps_of(d) >= 3, 60000);
    const std::vector<Trajectory> correction = d->session()->recording()->pieces();
    QTest::keyClick(v, Qt::Key_R);
    QCOMPARE(correction.front().steps.front().state, from);
    const ScenarioMdp& m = *d->mdp();
    std::optional<ScenarioExample> ex = item_example(w->document()->data().examples.back());
    QVERIFY(ex.has_value());
    QVERIFY(ex->start == decode_trajectory(m, correction.front(), "").start);
    check_replay(m, {w->document()->data().examples.back()}, correction);

    // Edit > Delete Example removes the selected one, as an undo step.
    const qsizetype n = w->document()->data().examples.size();
    QVERIFY(!d->delete_example_action()->isEnabled());
    w->findChild<ExamplesDock*>()->select(static_cast<int>(n - 1));
    QVERIFY(d->delete_example_action()->isEnabled());
    d->delete_example_action()->trigger();
    QCOMPARE(w->document()->data().examples.size(), n - 1);
    QVERIFY(w->document()->undo_stack()->undoText().startsWith(QStringLiteral("Delete")));
    w->document()->undo_stack()->undo();
    QCOMPARE(w->document()->data().examples.size(), n);
  }

  // Refinement (issue 18): while a style previews, T takes over at the moment shown, from the
  // state the character is in there; the designer steers with a (virtual) pad and stops, and
  // the correction is an example in that environment that replays exactly. The preview's MDP
  // is the recorder's: the shared cache built it once.
  void takeOverFromThePlayingPreview() {
    QTemporaryDir dir;
    const QString project = project_with_style(dir);
    QVERIFY(!project.isEmpty());
    MainWindow* w = open(QStringLiteral("Open map"), project);
    QVERIFY(w);
    DriveController* d = w->drive();
    ViewportWidget* v = w->viewport();
    QTRY_VERIFY_WITH_TIMEOUT(w->preview()->current() && !w->preview()->busy(), 120000);
    const PreviewResultPtr r = w->preview()->current();
    QCOMPARE(r->label, QStringLiteral("playful in Open map"));
    // One MDP object for the preview and the recorder (the shared cache's), whichever asked first.
    QCOMPARE(r->mdp.get(), d->mdp().get());
    const int builds = MdpCache::shared()->builds();
    QCOMPARE(w->playback()->path(), r->path);

    // Let the preview play into its third clip, then T while it plays.
    const ClipPath& path = *r->path;
    QVERIFY(path.num_clips() > 4);
    QTRY_VERIFY_WITH_TIMEOUT(w->playback()->current_clip() >= 2, 30000);
    QVERIFY(w->playback()->clock().playing());
    int clip_at_t = -1;
    double t = -1;
    const QMetaObject::Connection paused =
        connect(w->playback(), &Playback::playing_changed, this, [&](bool playing) {
          if (playing || clip_at_t >= 0) return;
          clip_at_t = w->playback()->current_clip();
          t = w->playback()->clock().time();
        });
    QTest::keyClick(v, Qt::Key_T);
    disconnect(paused);
    QVERIFY(d->recording());
    QVERIFY(clip_at_t >= 2);
    QVERIFY(t >= path.clip_start(clip_at_t) / path.motion().fps);
    const StateId from = r->trajectory.steps[static_cast<size_t>(clip_at_t)].state;
    QCOMPARE(d->session()->recording()->start(), from);
    QCOMPARE(d->mode(), DriveController::Mode::drive);

    // The correction, steered with the virtual pad: stick right, then R stops it.
    SDL_VirtualJoystickDesc desc;
    SDL_zero(desc);
    desc.version = SDL_VIRTUAL_JOYSTICK_DESC_VERSION;
    desc.type = SDL_JOYSTICK_TYPE_GAMECONTROLLER;
    desc.naxes = SDL_CONTROLLER_AXIS_MAX;
    desc.nbuttons = SDL_CONTROLLER_BUTTON_MAX;
    desc.name = "Take-over pad";
    QVERIFY(SDL_JoystickAttachVirtualEx(&desc) >= 0);
    QTRY_VERIFY_WITH_TIMEOUT(d->input_description().contains(QStringLiteral("Take-over pad")),
                             5000);
    SDL_Joystick* pad = SDL_JoystickFromInstanceID(SDL_JoystickGetDeviceInstanceID(0));
    QVERIFY(pad);
    SDL_JoystickSetVirtualAxis(pad, SDL_CONTROLLER_AXIS_LEFTX, 32767);
    QTRY_VERIFY_WITH_TIMEOUT(steps_of(d) >= 4, 60000);
    const StateId start = d->session()->recording()->start();
    const std::vector<RecordedStep> steps = d->session()->recording()->steps();
    const std::vector<Trajectory> correction = d->session()->recording()->pieces();
    int right = 0;
    for (const RecordedStep& step : steps) right += step.input.x > 0.99f ? 1 : 0;
    QVERIFY(right >= 2);
    const qsizetype before = w->document()->data().examples.size();
    QTest::keyClick(v, Qt::Key_R);
    QVERIFY(!d->recording());
    SDL_JoystickDetachVirtual(0);
    check_rule(*r->mdp, start, steps, v->camera().yaw);

    // One example more, in the previewed environment, starting where the preview was at t.
    QCOMPARE(w->document()->data().examples.size(), before + 1);
    QVERIFY(w->document()->undo_stack()->undoText().startsWith(QStringLiteral("Record")));
    const ProjectItem& added = w->document()->data().examples.back();
    QCOMPARE(added.json.value(QLatin1String("environment")).toString(), QStringLiteral("Open map"));
    QCOMPARE(correction.front().steps.front().state, from);
    check_replay(*r->mdp, {added}, correction);
    QCOMPARE(MdpCache::shared()->builds(), builds);  // taking over built nothing
    window_.reset();  // before dir goes: the project's lock file is in it
  }

  void driveBindingsAreInTheShortcutSheet() {
    MainWindow* w = open(QStringLiteral("Open map"));
    QVERIFY(w);
    bool record = false;
    for (QAction* a : w->menu_actions()) {
      record |= a->shortcut() == QKeySequence(Qt::Key_R);
    }
    QVERIFY(record);
    QString all;
    for (const auto& [what, keys] : DriveController::bindings()) all += what + keys;
    for (const char* word : {"W A S D", "Shift", "Space", "left stick", "Start"}) {
      QVERIFY2(all.contains(QLatin1String(word)), word);
    }
  }
};

int main(int argc, char** argv) { return run_gui_test<DriveTest>(argc, argv); }

#include "drive_test.moc"
