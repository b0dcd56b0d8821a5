#pragma once
// PlaybackClock: the time a take is played at, independent of frame rate and wall time. The
// owner feeds it elapsed wall seconds (advance); it moves at speed() while playing, and wraps
// to the start at the end when looping. Times are clamped to [0, duration].

namespace styleirl::studio {

class PlaybackClock {
 public:
  void set_duration(double seconds);  // also clamps the time
  double duration() const { return duration_; }
  double time() const { return time_; }
  bool playing() const { return playing_; }
  double speed() const { return speed_; }
  bool looping() const { return loop_; }

  void play() { playing_ = true; }
  void pause() { playing_ = false; }
  void set_speed(double speed);  // clamped to [0.05, 4]; NaN ignored
  void set_looping(bool loop) { loop_ = loop; }
  void seek(double seconds);
  // Adds wall_seconds * speed while playing; false when the time did not change.
  bool advance(double wall_seconds);

 private:
  double duration_ = 0, time_ = 0, speed_ = 1;
  bool playing_ = false, loop_ = true;
};

}  // namespace styleirl::studio
