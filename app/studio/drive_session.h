#pragma once
// DriveSession: one recording while it runs (issue 18, "Recording examples"). The character
// plays continuously; update(), called from the input timer, takes the next step once the
// playback clock is within lead() of the end of the path baked so far (early enough for the
// transition to blend), reading the input once, choosing the clip by the rule
// (core/scenario/steering.h), appending the step to the Recording and one flushed line to the
// journal, and asking for the longer path to be baked (off the UI thread, DriveWorker). The
// baked path replaces the playback's at the same clock time, so the take grows clip by clip.
//
// Paused (a gamepad unplugged), it takes no step and the playback waits; what was recorded is
// kept. end() hands back the examples; the caller pushes them as one undo command and then
// discards the journal. A journal that cannot be written is reported once; the recording goes
// on in memory.

#include <memory>
#include <optional>
#include <vector>

#include <QObject>
#include <QString>

#include "app/studio/drive_worker.h"
#include "app/studio/input/input_state.h"
#include "app/studio/input/recording_journal.h"
#include "app/studio/loaded_motion.h"
#include "app/studio/recording.h"

namespace styleirl::studio {

class Playback;

struct DriveStart {
  ScenarioMdpPtr mdp;
  StateId state = 0;       // where the recording starts
  QString name;            // the example's name
  QString project;         // the project file (journal header), may be empty
  QString journal_folder;  // where the journal goes
};

class DriveSession : public QObject {
  Q_OBJECT

 public:
  // input (usually the InputMixer) and playback are not owned and must outlive the session.
  DriveSession(Playback* playback, InputSource* input, QObject* parent = nullptr);
  ~DriveSession() override;

  // Starts recording: the journal is made (a failure is the error, and nothing starts), the
  // first step is taken at once and its bake requested.
  Result<void> begin(const DriveStart& start);
  // Ends the recording: the examples recorded (empty with no step). The journal stays until
  // discard_journal().
  std::vector<ScenarioExample> end();
  void discard_journal();

  bool active() const { return recording_ != nullptr; }
  bool paused() const { return paused_; }
  void set_paused(bool paused);
  void set_view_yaw(double yaw) { view_yaw_ = yaw; }
  double lead() const { return lead_; }
  void set_lead(double seconds) { lead_ = seconds; }
  const Recording* recording() const { return recording_.get(); }
  QString name() const { return name_; }
  QString journal_path() const { return journal_ ? journal_->path() : QString(); }

  // Takes a step when it is time (see above) and refreshes the next-clip preview.
  void update();

 public slots:
  void on_baked(int generation, const styleirl::studio::ClipPathPtr& path, const QString& error);

 signals:
  void request_bake(int generation, const styleirl::studio::ScenarioMdpPtr& mdp,
                    const styleirl::Trajectory& trajectory);
  // The clip that comes next: the one already chosen while it has not started, else the one
  // the rule would choose for the input held now. Empty when nothing more can be played.
  void next_clip_changed(const QString& clip, bool chosen);
  void stepped(int steps, const QString& clip);
  void goal_reached();
  void problem(const QString& text);

 private:
  void take_step();
  void refresh_next();

  Playback* playback_;
  InputSource* input_;
  std::unique_ptr<Recording> recording_;
  std::unique_ptr<JournalWriter> journal_;
  QString name_;
  double view_yaw_ = 0;
  double lead_ = 0.35;
  bool paused_ = false;
  bool journal_failed_ = false;
  int bake_generation_ = 0;
  int pending_bake_ = 0;
  int baked_clips_ = 0;  // clips in the path the playback has
  double path_seconds_ = 0;
  double next_clip_start_ = 0;  // where the last chosen clip begins in the baked path
  QString shown_next_;
  bool shown_chosen_ = false;
};

}  // namespace styleirl::studio
