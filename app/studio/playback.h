#pragma once
// Playback: the take the viewport shows and the clock it is played by. tick() advances the
// clock by the wall time since the last tick (a timer ticks it while playing; the viewport
// also ticks before drawing). Stepping moves to the start of the next clip of the path.

#include <vector>

#include <Eigen/Core>
#include <QElapsedTimer>
#include <QObject>
#include <QStringList>
#include <QTimer>
#include <QVector>

#include "app/studio/loaded_motion.h"
#include "app/studio/playback_clock.h"

namespace styleirl::studio {

class Playback : public QObject {
  Q_OBJECT

 public:
  explicit Playback(QObject* parent = nullptr);

  const ClipPathPtr& path() const { return path_; }
  QString label() const { return label_; }
  const PlaybackClock& clock() const { return clock_; }
  // The clip of the path playing at the clock's time (index into clips()).
  int current_clip() const;
  const QVector<int>& clips() const { return clips_; }
  // The library's name of the path's clip k (empty when unknown).
  QString clip_name(int k) const;
  // The names of the library's clips, which clips() index.
  void set_library_names(const QStringList& names) { library_names_ = names; }

  // World joint positions at the clock's time (empty with no path).
  std::vector<Eigen::Vector3d> world_positions() const;

 public slots:
  void set_path(const styleirl::studio::ClipPathPtr& path, const QVector<int>& clips,
                const QString& label);
  void play();
  void pause();
  void toggle();
  void step_clip();
  void seek(double seconds);
  void set_speed(double speed);
  // At the end: wrap to the start (the default) or wait there (a recording still growing).
  void set_looping(bool on) { clock_.set_looping(on); }
  // The clock runs at least this long (a longer take shown beside this one, in step: Compare);
  // past its end the take holds its last pose. 0: the take's own length.
  void set_min_duration(double seconds);
  void tick();

 signals:
  void path_changed();
  void time_changed(double seconds);
  void playing_changed(bool playing);

 private:
  ClipPathPtr path_;
  QVector<int> clips_;
  QString label_;
  double min_duration_ = 0;
  QStringList library_names_;
  PlaybackClock clock_;
  QElapsedTimer wall_;
  QTimer timer_;
};

}  // namespace styleirl::studio
