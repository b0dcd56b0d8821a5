#pragma once
// DriveController: the window's Drive mode (issue 18, "Input and modes"). It owns the input
// sources (keyboard, gamepads through SDL, an optional input script), mixed so the one touched
// last is read and polled on the UI thread; the recording (DriveSession) with its worker thread
// (DriveWorker: the MDP build and the bakes); the heads-up line over the viewport (mode, clips
// recorded, the clip that comes next); and recovery of recordings a crashed run left.
//
// Modes: Preview (the window's playback keys) and Drive. R (the Record action, or the pad's
// Start, or "record" in a script) enters Drive and starts recording in the selected
// environment, from its first start or from a given state (take-over); R again stops, and the
// recording becomes examples through one undo command. In Drive, the viewport takes W/A/S/D,
// the arrows, Shift and Space ahead of the window's shortcuts. A pad unplugged while it is the
// input in use pauses the recording (nothing is lost); it goes on when a pad is back.

#include <memory>

#include <QElapsedTimer>
#include <QObject>
#include <QPair>
#include <QPointer>
#include <QThread>

#include "app/studio/drive_session.h"
#include "app/studio/drive_worker.h"
#include "app/studio/input/gamepad_source.h"
#include "app/studio/input/input_mixer.h"
#include "app/studio/input/input_poller.h"
#include "app/studio/input/keyboard_source.h"
#include "app/studio/input/script_source.h"

class QAction;
class QLabel;

namespace styleirl::studio {

class Autosave;
class MotionController;
class Playback;
class ProjectDocument;
class StudioLog;
class ViewportWidget;

// The recovery folder: $STYLEIRL_RECOVERY_DIR when set, else "recovery" in the application's
// data folder.
QString recovery_folder();

class DriveController : public QObject {
  Q_OBJECT

 public:
  enum class Mode { preview, drive };

  DriveController(QWidget* window, ViewportWidget* viewport, Playback* playback,
                  MotionController* motion, StudioLog* log);
  ~DriveController() override;

  // Opens the gamepads (a failure is logged: keyboard only) and starts polling.
  void start_input();
  // An extra source read with the others (--input-script); it plays from start_input().
  void set_script(std::unique_ptr<ScriptSource> script);

  void set_document(ProjectDocument* doc);
  void set_environment(int row);  // the environments dock's selection
  void set_example(int row);      // the examples dock's selection (Rename, Delete)
  QAction* rename_example_action() const { return rename_example_; }
  QAction* delete_example_action() const { return delete_example_; }
  // The environment's MDP has been built (for tests and the integrator's cache).
  ScenarioMdpPtr mdp() const { return mdp_; }

  Mode mode() const { return mode_; }
  bool recording() const { return session_.active(); }
  bool paused() const { return session_.paused(); }
  DriveSession* session() { return &session_; }
  KeyboardSource* keyboard() { return &keyboard_; }
  InputPoller* poller() { return poller_.get(); }
  QAction* record_action() const { return record_; }
  QAction* take_over_action() const { return take_over_; }
  Autosave* autosave() const { return autosave_; }
  QString input_description() const { return input_text_; }
  QString hud_text() const;

  // Builds the selected environment's MDP ahead of recording (off the UI thread); mdp() has it
  // when done.
  void prepare();
  // R: starts recording from the environment's first start, or stops.
  void toggle_recording();
  // Take-over: starts recording from `state` of mdp (the preview's state), which must be this
  // environment's MDP. False with the reason logged when it cannot start.
  bool start_recording_from(const ScenarioMdpPtr& mdp, StateId state);
  // What the playback shows, in MDP terms, so take-over knows the state of each clip: the
  // preview's rollout (the scenario worker's) or the last recording. Cleared when another path
  // plays.
  void set_shown_trajectory(const ScenarioMdpPtr& mdp, const Trajectory& t);
  // T: on a shown trajectory (the preview playing or paused, or a recording played back),
  // pauses the playback and records from the state the clip shown starts in: the state the
  // character is in at that moment. False (logged) when nothing is shown, or it is the goal.
  bool take_over();
  void stop_recording();

  // Recordings a crashed run left in the recovery folder: those of this project are offered
  // (ask: a question box; else taken at once) and added by one undo command each, with a notice;
  // others are left for their own project. An autosaved copy of the project newer than its file
  // is named in a notice. Returns how many recordings were recovered.
  int recover(bool ask);

  // The key bindings of the two modes, for the shortcut sheet.
  static QList<QPair<QString, QString>> bindings();

 signals:
  void mode_changed(styleirl::studio::DriveController::Mode mode);
  void recording_stopped(int examples_added);
  void status(const QString& text);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void request_mdp();
  void on_built(int generation, const ScenarioMdpPtr& mdp, const QString& error);
  bool begin(const ScenarioMdpPtr& mdp, StateId state);
  void set_mode(Mode mode);
  void on_input(const InputState& now, const InputState& pressed);
  void on_device(bool connected, const QString& description);
  void update_hud();
  void update_status();

  QWidget* window_;
  ViewportWidget* viewport_;
  Playback* playback_;
  MotionController* motion_;
  StudioLog* log_;
  QPointer<ProjectDocument> doc_;
  int env_row_ = -1;

  KeyboardSource keyboard_;
  std::unique_ptr<GamepadSource> pad_;
  std::unique_ptr<ScriptSource> script_;
  InputMixer mixer_;
  std::unique_ptr<InputPoller> poller_;
  QString input_text_;

  QThread thread_;
  DriveWorker* worker_ = nullptr;
  int build_generation_ = 0;
  ScenarioMdpPtr mdp_;
  QString mdp_key_;  // what mdp_ was built from
  bool start_when_built_ = false;
  QElapsedTimer build_seconds_;

  DriveSession session_;
  Autosave* autosave_ = nullptr;
  Mode mode_ = Mode::preview;
  QAction* record_ = nullptr;
  QAction* take_over_ = nullptr;
  QAction* rename_example_ = nullptr;
  QAction* delete_example_ = nullptr;
  int example_row_ = -1;
  ScenarioMdpPtr shown_mdp_;
  Trajectory shown_;
  const void* shown_path_ = nullptr;  // the playback's path when shown_ was set
  QLabel* hud_ = nullptr;
  QString next_clip_;
  bool next_chosen_ = false;
  bool paused_by_unplug_ = false;
};

}  // namespace styleirl::studio
