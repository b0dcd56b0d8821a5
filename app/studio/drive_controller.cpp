#include "app/studio/drive_controller.h"

#include <QAction>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QInputDialog>
#include <QJsonDocument>
#include <QKeyEvent>
#include <QLabel>
#include <QMessageBox>
#include <QStandardPaths>
#include <QTimer>

#include "app/studio/autosave.h"
#include "app/studio/edit_examples.h"
#include "app/studio/example_items.h"
#include "app/studio/motion_controller.h"
#include "app/studio/playback.h"
#include "app/studio/project_document.h"
#include "app/studio/recording_log.h"
#include "app/studio/studio_log.h"
#include "app/studio/viewport_widget.h"

namespace styleirl::studio {

QString recovery_folder() {
  const QString env = qEnvironmentVariable("STYLEIRL_RECOVERY_DIR");
  if (!env.isEmpty()) return env;
  return QDir(QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation))
      .filePath(QStringLiteral("recovery"));
}

namespace {

// The keys Drive mode takes ahead of the window's shortcuts (R stays the Record action's).
bool is_drive_key(int key) {
  switch (key) {
    case Qt::Key_W:
    case Qt::Key_A:
    case Qt::Key_S:
    case Qt::Key_D:
    case Qt::Key_Up:
    case Qt::Key_Down:
    case Qt::Key_Left:
    case Qt::Key_Right:
    case Qt::Key_Shift:
    case Qt::Key_Space:
      return true;
    default:
      return false;
  }
}

}  // namespace

DriveController::DriveController(QWidget* window, ViewportWidget* viewport, Playback* playback,
                                 MotionController* motion, StudioLog* log)
    : QObject(window),
      window_(window),
      viewport_(viewport),
      playback_(playback),
      motion_(motion),
      log_(log),
      session_(playback, &mixer_) {
  qRegisterMetaType<ScenarioMdpPtr>();
  qRegisterMetaType<Trajectory>();
  qRegisterMetaType<ClipPathPtr>();
  qRegisterMetaType<LoadedMotionPtr>();
  mixer_.add(&keyboard_);
  worker_ = new DriveWorker;
  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
  connect(&session_, &DriveSession::request_bake, worker_, &DriveWorker::bake);
  connect(worker_, &DriveWorker::baked, &session_, &DriveSession::on_baked);
  connect(worker_, &DriveWorker::built, this, &DriveController::on_built);
  thread_.setObjectName(QStringLiteral("drive worker"));
  thread_.start();

  record_ = new QAction(tr("&Record / Stop Recording"), window);
  record_->setObjectName(QStringLiteral("Record"));
  record_->setShortcut(QKeySequence(Qt::Key_R));
  record_->setShortcutContext(Qt::WindowShortcut);
  connect(record_, &QAction::triggered, this, &DriveController::toggle_recording);
  window->addAction(record_);
  take_over_ = new QAction(tr("&Take Over Here"), window);
  take_over_->setObjectName(QStringLiteral("TakeOver"));
  take_over_->setShortcut(QKeySequence(Qt::Key_T));
  take_over_->setShortcutContext(Qt::WindowShortcut);
  connect(take_over_, &QAction::triggered, this, &DriveController::take_over);
  window->addAction(take_over_);
  rename_example_ = new QAction(tr("Re&name Example…"), window);
  rename_example_->setObjectName(QStringLiteral("RenameExample"));
  rename_example_->setShortcut(QKeySequence(Qt::Key_F2));
  connect(rename_example_, &QAction::triggered, this, [this] {
    if (!doc_ || example_row_ < 0 || example_row_ >= doc_->data().examples.size()) return;
    bool ok = false;
    const QString name =
        QInputDialog::getText(window_, tr("Rename Example"), tr("Name:"), QLineEdit::Normal,
                              doc_->data().examples[example_row_].name, &ok);
    if (!ok) return;
    QString error;
    if (QUndoCommand* c = rename_example(doc_, example_row_, name, &error)) {
      doc_->undo_stack()->push(c);
    } else {
      log_->warning(tr("Cannot rename the example: %1").arg(error));
    }
  });
  delete_example_ = new QAction(tr("&Delete Example"), window);
  delete_example_->setObjectName(QStringLiteral("DeleteExample"));
  delete_example_->setShortcut(QKeySequence::Delete);
  connect(delete_example_, &QAction::triggered, this, [this] {
    if (!doc_ || example_row_ < 0 || example_row_ >= doc_->data().examples.size()) return;
    doc_->undo_stack()->push(new DeleteExample(doc_, example_row_));
    example_row_ = -1;
  });
  for (QAction* a : {rename_example_, delete_example_}) {
    a->setShortcutContext(Qt::WindowShortcut);
    a->setEnabled(false);
    window->addAction(a);
  }
  connect(playback_, &Playback::path_changed, this, [this] {
    if (playback_->path().get() != shown_path_) shown_mdp_.reset();
    // A recording's take, as it grows: the viewport draws its hazards too.
    if (session_.active()) {
      set_shown_trajectory(session_.recording()->mdp_ptr(),
                           session_.recording()->playback_trajectory());
    }
  });

  autosave_ = new Autosave(recovery_folder(), this);
  connect(autosave_, &Autosave::failed, log_, &StudioLog::warning);
  hud_ = new QLabel(viewport);
  hud_->setObjectName(QStringLiteral("DriveHud"));
  hud_->setStyleSheet(
      QStringLiteral("QLabel { background: rgba(20, 20, 24, 190); color: white; "
                     "padding: 6px 10px; border-radius: 4px; font-size: 13px; }"));
  hud_->setAttribute(Qt::WA_TransparentForMouseEvents);
  hud_->hide();
  viewport->setFocusPolicy(Qt::StrongFocus);
  viewport->installEventFilter(this);

  connect(&session_, &DriveSession::next_clip_changed, this,
          [this](const QString& clip, bool chosen) {
            next_clip_ = clip;
            next_chosen_ = chosen;
            update_hud();
          });
  connect(&session_, &DriveSession::stepped, this, &DriveController::update_hud);
  connect(&session_, &DriveSession::problem, log_, &StudioLog::warning);
  connect(
      &session_, &DriveSession::goal_reached, this,
      [this] {
        log_->info(tr("The goal is reached: the recording stops there"));
        stop_recording();
      },
      Qt::QueuedConnection);
  connect(motion_, &MotionController::library_changed, this, [this](const LoadedMotionPtr& m) {
    if (!start_when_built_) return;
    if (m) {
      request_mdp();
    } else {
      start_when_built_ = false;
      log_->error(tr("Cannot drive: the project's motion library could not be loaded"));
      set_mode(Mode::preview);
    }
  });
  auto* tick = new QTimer(this);
  tick->setInterval(10);
  tick->setTimerType(Qt::PreciseTimer);
  connect(tick, &QTimer::timeout, this, [this] {
    update_status();
    if (!session_.active()) return;
    session_.set_view_yaw(viewport_->camera().yaw);
    session_.update();
  });
  tick->start();
}

DriveController::~DriveController() {
  thread_.quit();
  thread_.wait();
}

void DriveController::set_script(std::unique_ptr<ScriptSource> script) {
  script_ = std::move(script);
}

void DriveController::start_input() {
  if (poller_) return;
  Result<std::unique_ptr<GamepadSource>> pad = GamepadSource::open();
  if (pad) {
    pad_ = std::move(*pad);
    mixer_.add(pad_.get());
  } else {
    log_->warning(tr("Gamepads are not available (%1); the keyboard drives")
                      .arg(QString::fromStdString(pad.error())));
  }
  if (script_) mixer_.add(script_.get());
  poller_ = std::make_unique<InputPoller>(&mixer_, 10);
  connect(poller_.get(), &InputPoller::inputChanged, this, &DriveController::on_input);
  connect(poller_.get(), &InputPoller::deviceChanged, this, &DriveController::on_device);
  poller_->start();
}

void DriveController::set_document(ProjectDocument* doc) {
  if (session_.active()) {
    // The old document is going: its recording stays in the recovery folder.
    log_->warning(tr("Recording '%1' was not added (another project was opened); it stays in "
                     "the recovery folder: %2")
                      .arg(session_.name(), session_.journal_path()));
    session_.end();
    set_mode(Mode::preview);
  }
  doc_ = doc;
  autosave_->set_document(doc);
  set_example(-1);
  if (doc) {
    connect(doc, &ProjectDocument::section_changed, this, [this](Section s) {
      if (s == Section::examples) set_example(-1);  // the rows moved: select again
    });
  }
  env_row_ = -1;
  start_when_built_ = false;
  // Once the window shows, the viewport has the keys: a designer can drive at once.
  QTimer::singleShot(0, viewport_, [v = viewport_] { v->setFocus(Qt::OtherFocusReason); });
}

void DriveController::set_example(int row) {
  example_row_ = row;
  rename_example_->setEnabled(row >= 0);
  delete_example_->setEnabled(row >= 0);
}

void DriveController::set_environment(int row) {
  env_row_ = row;
  viewport_->setFocus(Qt::OtherFocusReason);
}

void DriveController::toggle_recording() {
  if (session_.active()) {
    stop_recording();
  } else if (start_when_built_) {
    start_when_built_ = false;  // R again while preparing: never mind
    set_mode(Mode::preview);
  } else {
    start_when_built_ = true;
    request_mdp();
  }
}

void DriveController::prepare() {
  if (!session_.active() && !start_when_built_) request_mdp();
}

void DriveController::request_mdp() {
  if (!doc_ || env_row_ < 0 || env_row_ >= doc_->data().environments.size()) {
    log_->warning(tr("Select an environment to drive in first"));
    start_when_built_ = false;
    return;
  }
  if (!motion_->motion()) {
    // Loading: the recording starts once the library is in (library_changed).
    if (start_when_built_) set_mode(Mode::drive);
    return;
  }
  const ProjectItem& env = doc_->data().environments[env_row_];
  const LoadedMotionPtr motion = motion_->motion();
  const QString key = env.name + QJsonDocument(env.json).toJson(QJsonDocument::Compact) +
                      QString::number(reinterpret_cast<quintptr>(motion.get()));
  if (mdp_ && key == mdp_key_) {
    if (start_when_built_) {
      start_when_built_ = false;
      begin(mdp_, mdp_->mdp().start_states()[0]);
    }
    return;
  }
  if (!mdp_ && key == mdp_key_) {  // being built: it starts when it is in
    if (start_when_built_) set_mode(Mode::drive);
    return;
  }
  mdp_key_ = key;
  mdp_.reset();
  const int generation = ++build_generation_;
  build_seconds_.start();
  if (start_when_built_) set_mode(Mode::drive);
  QMetaObject::invokeMethod(
      worker_,
      [w = worker_, generation, name = env.name, json = env.json, motion] {
        w->build(generation, name, json, motion);
      },
      Qt::QueuedConnection);
}

void DriveController::on_built(int generation, const ScenarioMdpPtr& mdp, const QString& error) {
  if (generation != build_generation_) return;
  if (!mdp) {
    mdp_key_.clear();
    log_->error(tr("Cannot drive here: %1").arg(error));
    start_when_built_ = false;
    set_mode(Mode::preview);
    return;
  }
  mdp_ = mdp;
  log_->info(tr("%1 is ready to drive in: %2 states, %3 actions (built in %4 s)")
                 .arg(QString::fromStdString(mdp->environment().name))
                 .arg(mdp->mdp().num_states())
                 .arg(mdp->mdp().num_edges())
                 .arg(static_cast<double>(build_seconds_.elapsed()) / 1000.0, 0, 'f', 1));
  if (!start_when_built_) return;
  start_when_built_ = false;
  begin(mdp_, mdp_->mdp().start_states()[0]);
}

bool DriveController::start_recording_from(const ScenarioMdpPtr& mdp, StateId state) {
  if (session_.active() || !mdp || state >= mdp->mdp().num_states()) return false;
  return begin(mdp, state);
}

void DriveController::set_shown_trajectory(const ScenarioMdpPtr& mdp, const Trajectory& t) {
  shown_mdp_ = mdp;
  shown_ = t;
  shown_path_ = playback_->path().get();
  std::vector<StateId> states;
  for (const Step& step : t.steps) states.push_back(step.state);
  viewport_->set_shown_states(mdp, states, shown_path_);
}

bool DriveController::take_over() {
  if (session_.active()) return false;
  if (!shown_mdp_) {
    log_->warning(
        tr("Take over: preview a style (or play a recording) first, then press T "
           "where the character should do better"));
    return false;
  }
  // Playing or paused alike: the moment shown is where the designer takes over.
  if (playback_->clock().playing()) playback_->pause();
  const int k = playback_->current_clip();
  if (k < 0 || k >= static_cast<int>(shown_.steps.size())) {
    log_->warning(tr("Take over: the take has no state at this moment"));
    return false;
  }
  const StateId from = shown_.steps[static_cast<size_t>(k)].state;
  if (shown_mdp_->is_goal(from)) {
    log_->warning(tr("Take over: the character is in the goal here; go back a little"));
    return false;
  }
  log_->info(
      tr("Taking over at clip %1 (%2 s)").arg(k + 1).arg(playback_->clock().time(), 0, 'f', 2));
  return start_recording_from(shown_mdp_, from);
}

bool DriveController::begin(const ScenarioMdpPtr& mdp, StateId state) {
  if (!doc_) return false;
  QString name;
  for (int n = 1;; ++n) {
    name = tr("Recording %1").arg(n);
    if (unused_name(doc_->data().examples, name) == name) break;
  }
  Result<void> ok = session_.begin({mdp, state, name, doc_->file_path(), recovery_folder()});
  if (!ok) {
    log_->error(QString::fromStdString(ok.error()));
    set_mode(Mode::preview);
    return false;
  }
  paused_by_unplug_ = false;
  log_->info(tr("Recording '%1' in %2 (R stops)")
                 .arg(name, QString::fromStdString(mdp->environment().name)));
  set_mode(Mode::drive);
  viewport_->setFocus(Qt::OtherFocusReason);
  return true;
}

void DriveController::stop_recording() {
  if (!session_.active()) return;
  const QString name = session_.name();
  const int steps = static_cast<int>(session_.recording()->steps().size());
  const ScenarioMdpPtr rec_mdp = session_.recording()->mdp_ptr();
  const Trajectory shown = session_.recording()->playback_trajectory();
  const std::vector<ScenarioExample> examples = session_.end();
  set_shown_trajectory(rec_mdp, shown);
  QVector<ProjectItem> items;
  QVector<ProjectItem> taken = doc_->data().examples;
  for (const ScenarioExample& e : examples) {
    ProjectItem item = example_item(e);
    item.name = unused_name(taken, item.name);
    item.json.insert(QLatin1String("name"), item.name);
    taken.push_back(item);
    items.push_back(item);
  }
  if (!items.isEmpty()) {
    doc_->undo_stack()->push(
        new AddExamples(doc_, items, tr("Record '%1' (%n clip(s))", nullptr, steps).arg(name)));
  }
  session_.discard_journal();
  log_->info(tr("Recorded '%1': %n clip(s)", nullptr, steps).arg(name));
  set_mode(Mode::preview);
  emit recording_stopped(static_cast<int>(items.size()));
}

void DriveController::set_mode(Mode mode) {
  if (mode == mode_) {
    update_hud();
    return;
  }
  mode_ = mode;
  if (mode == Mode::preview) keyboard_.release();
  update_hud();
  emit mode_changed(mode);
}

void DriveController::on_input(const InputState&, const InputState& pressed) {
  if (pressed.record) toggle_recording();
}

void DriveController::update_status() {
  if (!poller_) return;
  const QString current = QString::fromStdString(mixer_.description());
  QString text = mixer_.connected() ? tr("Input: %1").arg(current)
                                    : tr("Input: %1 (disconnected)").arg(current);
  if (pad_ && pad_->connected() && mixer_.current() != pad_.get()) {
    text += tr(" · gamepad: %1").arg(QString::fromStdString(pad_->description()));
  }
  if (text == input_text_) return;
  input_text_ = text;
  emit status(text);
}

void DriveController::on_device(bool connected, const QString& description) {
  update_status();
  if (!session_.active()) return;
  if (!connected && !session_.paused()) {
    session_.set_paused(true);
    paused_by_unplug_ = true;
    log_->warning(
        tr("Recording paused: the gamepad was unplugged. The %n clip(s) recorded are "
           "kept; plug it back in to go on, or press R to stop.",
           nullptr, static_cast<int>(session_.recording()->steps().size())));
  } else if (connected && paused_by_unplug_) {
    paused_by_unplug_ = false;
    session_.set_paused(false);
    log_->info(tr("Recording goes on: %1").arg(description));
  }
  update_hud();
}

QString DriveController::hud_text() const {
  if (mode_ != Mode::drive) return {};
  if (!session_.active()) return tr("Drive — preparing the environment…");
  const int steps = static_cast<int>(session_.recording()->steps().size());
  QString text = session_.paused()
                     ? tr("❚❚ PAUSED — gamepad unplugged · %n clip(s) kept — "
                          "plug it back in, or R to stop",
                          nullptr, steps)
                     : tr("● REC  %1 · %n clip(s)", nullptr, steps).arg(session_.name());
  if (!session_.paused() && !next_clip_.isEmpty()) {
    text += next_chosen_ ? tr(" · next: %1").arg(next_clip_)
                         : tr(" · next (as you steer): %1").arg(next_clip_);
  }
  return text;
}

void DriveController::update_hud() {
  const QString text = hud_text();
  hud_->setVisible(!text.isEmpty());
  if (text.isEmpty()) return;
  hud_->setText(text);
  hud_->adjustSize();
  hud_->move(viewport_->width() - hud_->width() - 12, 12);  // top right, clear of the state
}

bool DriveController::eventFilter(QObject* watched, QEvent* event) {
  if (watched != viewport_) return false;
  switch (event->type()) {
    case QEvent::ShortcutOverride:
    case QEvent::KeyPress:
    case QEvent::KeyRelease: {
      if (mode_ != Mode::drive) return false;
      auto* key = static_cast<QKeyEvent*>(event);
      if (!is_drive_key(key->key())) return false;
      if (event->type() == QEvent::ShortcutOverride) {
        event->accept();  // the key comes to the viewport as a press, not as a shortcut
        return true;
      }
      keyboard_.handleKeyEvent(*key);
      return true;
    }
    case QEvent::FocusOut:
      keyboard_.release();
      return false;
    case QEvent::Resize:
      update_hud();
      return false;
    default:
      return false;
  }
}

int DriveController::recover(bool ask) {
  if (!doc_) return 0;
  const QFileInfo copy(autosave_->copy_path(*doc_));
  if (copy.exists() && !doc_->file_path().isEmpty() &&
      copy.lastModified() > QFileInfo(doc_->file_path()).lastModified()) {
    log_->warning(tr("An autosaved copy of %1 is newer than the file: %2 (File > Open it to get "
                     "the unsaved changes back)")
                      .arg(doc_->display_name(), copy.filePath()));
  }
  int recovered = 0;
  for (AbandonedJournal& j : findAbandonedJournals(recovery_folder())) {
    if (!j.contents) {
      log_->warning(tr("A recording journal cannot be read: %1")
                        .arg(QString::fromStdString(j.contents.error())));
      continue;
    }
    Result<RecoveredRecording> r = recover_recording(j.contents->header, j.contents->steps);
    if (!r) {
      log_->warning(tr("%1: %2").arg(j.path, QString::fromStdString(r.error())));
      continue;
    }
    if (r->project != doc_->file_path()) {
      log_->info(tr("A recording of %1 was left by a run that ended unexpectedly; it is "
                    "recovered when that project is open")
                     .arg(r->project.isEmpty() ? tr("an untitled project") : r->project));
      continue;
    }
    const QString name = QString::fromStdString(r->name);
    const QString what = tr("'%1' in %2, %n clip(s)", nullptr, r->steps)
                             .arg(name, QString::fromStdString(r->environment));
    if (ask && QMessageBox::question(window_, tr("Recover a recording"),
                                     tr("A recording was left by a run that ended unexpectedly: "
                                        "%1. Recover it as an example?")
                                         .arg(what)) != QMessageBox::Yes) {
      continue;
    }
    QVector<ProjectItem> items, taken = doc_->data().examples;
    for (const ScenarioExample& e : r->examples) {
      ProjectItem item = example_item(e);
      item.name = unused_name(taken, item.name);
      item.json.insert(QLatin1String("name"), item.name);
      taken.push_back(item);
      items.push_back(item);
    }
    if (items.isEmpty()) {
      log_->info(tr("Recording %1 had no complete step; nothing to recover").arg(name));
    } else {
      doc_->undo_stack()->push(new AddExamples(doc_, items, tr("Recover %1").arg(what)));
      log_->warning(tr("Recovered %1").arg(what));
      ++recovered;
    }
    QFile::remove(j.path);
    QFile::remove(j.path + QStringLiteral(".lock"));
  }
  return recovered;
}

QList<QPair<QString, QString>> DriveController::bindings() {
  return {
      {tr("Drive: start or stop recording (enters Drive mode)"), tr("R, or the pad's Start")},
      {tr("Drive: steer"), tr("W A S D or the arrow keys, or the left stick")},
      {tr("Drive: run"), tr("Shift, or the pad's west button [X] or right shoulder")},
      {tr("Drive: jump"), tr("Space, or the pad's south button [A]")},
      {tr("Drive: stop"), tr("the pad's east button [B]")},
      {tr("Take over from the paused preview (records from the clip shown)"), tr("T")},
      {tr("Preview: play / pause"), tr("Space (outside Drive mode)")},
  };
}

}  // namespace styleirl::studio
