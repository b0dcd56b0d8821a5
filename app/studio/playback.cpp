#include "app/studio/playback.h"

#include <algorithm>
#include <cmath>

namespace styleirl::studio {

Playback::Playback(QObject* parent) : QObject(parent) {
  timer_.setInterval(15);
  connect(&timer_, &QTimer::timeout, this, &Playback::tick);
}

int Playback::current_clip() const {
  if (!path_) return -1;
  const int frame = static_cast<int>(clock_.time() * path_->motion().fps + 1e-6);
  int k = 0;
  while (k + 1 < path_->num_clips() && path_->clip_start(k + 1) <= frame) ++k;
  return k;
}

QString Playback::clip_name(int k) const {
  if (k < 0 || k >= clips_.size()) return {};
  const int clip = clips_[k];
  return clip >= 0 && clip < library_names_.size() ? library_names_[clip] : QString();
}

std::vector<Eigen::Vector3d> Playback::world_positions() const {
  if (!path_) return {};
  std::vector<Eigen::Vector3d> positions(path_->num_joints());
  std::vector<Eigen::Quaterniond> rotations(path_->num_joints());
  path_->world_pose(clock_.time(), positions, rotations);
  return positions;
}

void Playback::set_path(const ClipPathPtr& path, const QVector<int>& clips, const QString& label) {
  path_ = path;
  clips_ = clips;
  label_ = label;
  clock_.set_duration(path ? std::max(path->seconds(), min_duration_) : 0.0);
  clock_.seek(0);
  emit path_changed();
  emit time_changed(clock_.time());
}

void Playback::play() {
  if (clock_.playing() || !path_) return;
  clock_.play();
  wall_.start();
  timer_.start();
  emit playing_changed(true);
}

void Playback::pause() {
  if (!clock_.playing()) return;
  tick();
  clock_.pause();
  timer_.stop();
  emit playing_changed(false);
}

void Playback::toggle() { clock_.playing() ? pause() : play(); }

void Playback::step_clip() {
  pause();
  if (!path_) return;
  const int next = current_clip() + 1;
  seek(next < path_->num_clips() ? path_->clip_start(next) / path_->motion().fps : 0.0);
}

void Playback::seek(double seconds) {
  const double before = clock_.time();
  clock_.seek(seconds);
  wall_.restart();
  if (clock_.time() != before) emit time_changed(clock_.time());
}

void Playback::set_min_duration(double seconds) {
  min_duration_ = std::isfinite(seconds) ? std::max(seconds, 0.0) : 0.0;
  const double before = clock_.time();
  clock_.set_duration(path_ ? std::max(path_->seconds(), min_duration_) : 0.0);
  if (clock_.time() != before) emit time_changed(clock_.time());
}

void Playback::set_speed(double speed) { clock_.set_speed(speed); }

void Playback::tick() {
  if (!clock_.playing()) return;
  const double dt = static_cast<double>(wall_.nsecsElapsed()) * 1e-9;
  wall_.restart();
  if (clock_.advance(dt)) emit time_changed(clock_.time());
}

}  // namespace styleirl::studio
