#include "app/studio/drive_session.h"

#include "app/studio/playback.h"
#include "app/studio/recording_log.h"

namespace styleirl::studio {

DriveSession::DriveSession(Playback* playback, InputSource* input, QObject* parent)
    : QObject(parent), playback_(playback), input_(input) {}

DriveSession::~DriveSession() = default;

Result<void> DriveSession::begin(const DriveStart& start) {
  auto rec = std::make_unique<Recording>(start.mdp, start.state);
  if (rec->finished()) return Error{"the recording would start in the goal"};
  Result<std::unique_ptr<JournalWriter>> journal = JournalWriter::create(
      start.journal_folder, journal_header(*rec, start.name.toStdString(), start.project));
  if (!journal) return Error{"cannot start recording: " + journal.error()};
  recording_ = std::move(rec);
  journal_ = std::move(*journal);
  name_ = start.name;
  paused_ = false;
  journal_failed_ = false;
  pending_bake_ = 0;
  baked_clips_ = 0;
  path_seconds_ = 0;
  next_clip_start_ = 0;
  shown_next_.clear();
  playback_->set_looping(false);
  take_step();
  return {};
}

std::vector<ScenarioExample> DriveSession::end() {
  if (!recording_) return {};
  std::vector<ScenarioExample> out = recording_->examples(name_.toStdString());
  recording_.reset();
  ++bake_generation_;  // a bake still out is no longer wanted
  pending_bake_ = 0;
  playback_->set_looping(true);
  emit next_clip_changed(QString(), false);
  return out;
}

void DriveSession::discard_journal() {
  if (journal_) journal_->discard();
  journal_.reset();
}

void DriveSession::set_paused(bool paused) {
  if (!recording_ || paused == paused_) return;
  paused_ = paused;
  if (paused) {
    playback_->pause();
  } else if (baked_clips_ > 0) {
    playback_->play();
  }
}

void DriveSession::update() {
  if (!recording_ || paused_) return;
  if (!pending_bake_ && !recording_->finished() &&
      playback_->clock().time() >= path_seconds_ - lead_) {
    take_step();
  }
  refresh_next();
}

void DriveSession::take_step() {
  const RecordedStep step = recording_->step(input_->state(), view_yaw_);
  if (step.action < 0) return;
  const int index = static_cast<int>(recording_->steps().size()) - 1;
  if (journal_ && !journal_failed_) {
    Result<void> ok = journal_->append(journal_step(*recording_, step, index));
    if (!ok) {
      journal_failed_ = true;
      emit problem(tr("The recording's journal cannot be written (%1); the recording goes on, "
                      "but a crash now would lose it")
                       .arg(QString::fromStdString(ok.error())));
    }
  }
  pending_bake_ = ++bake_generation_;
  emit request_bake(pending_bake_, recording_->mdp_ptr(), recording_->playback_trajectory());
  emit stepped(index + 1, QString::fromStdString(recording_->mdp().clip(step.clip).name));
}

void DriveSession::on_baked(int generation, const ClipPathPtr& path, const QString& error) {
  if (!recording_ || generation != bake_generation_) return;
  pending_bake_ = 0;
  if (!path) {
    emit problem(tr("The recording's motion cannot be played: %1").arg(error));
    return;
  }
  const double t = baked_clips_ > 0 ? playback_->clock().time() : 0.0;
  QVector<int> clips;
  for (const RecordedStep& s : recording_->steps()) {
    clips.push_back(recording_->mdp().library_clip(s.clip));
  }
  playback_->set_path(path, clips, tr("Recording: %1").arg(name_));
  playback_->seek(t);
  baked_clips_ = path->num_clips();
  path_seconds_ = path->seconds();
  next_clip_start_ = path->clip_start(baked_clips_ - 1) / path->motion().fps;
  if (!paused_) playback_->play();
  refresh_next();
  if (recording_->finished()) emit goal_reached();
}

void DriveSession::refresh_next() {
  QString next;
  bool chosen = false;
  if (baked_clips_ > 0 && playback_->clock().time() < next_clip_start_) {
    next = QString::fromStdString(recording_->mdp().clip(recording_->steps().back().clip).name);
    chosen = true;
  } else if (!recording_->finished()) {
    const ClipScore c = recording_->preview(input_->state(), view_yaw_);
    if (c.action >= 0) next = QString::fromStdString(recording_->mdp().clip(c.clip).name);
  }
  if (next == shown_next_ && chosen == shown_chosen_) return;
  shown_next_ = next;
  shown_chosen_ = chosen;
  emit next_clip_changed(next, chosen);
}

}  // namespace styleirl::studio
