#include "app/studio/playback_clock.h"

#include <algorithm>
#include <cmath>

namespace styleirl::studio {

void PlaybackClock::set_duration(double seconds) {
  duration_ = std::isfinite(seconds) ? std::max(seconds, 0.0) : 0.0;
  seek(time_);
}

void PlaybackClock::set_speed(double speed) {
  if (std::isnan(speed)) return;
  speed_ = std::clamp(speed, 0.05, 4.0);
}

void PlaybackClock::seek(double seconds) {
  time_ = std::isfinite(seconds) ? std::clamp(seconds, 0.0, duration_) : 0.0;
}

bool PlaybackClock::advance(double wall_seconds) {
  if (!playing_ || !(wall_seconds > 0) || duration_ <= 0) return false;
  double t = time_ + wall_seconds * speed_;
  if (t > duration_) {
    if (loop_) {
      t = std::fmod(t, duration_);
    } else {
      t = duration_;
      playing_ = false;
    }
  }
  const bool changed = t != time_;
  time_ = t;
  return changed;
}

}  // namespace styleirl::studio
