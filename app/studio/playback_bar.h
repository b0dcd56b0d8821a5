#pragma once
// PlaybackBar: the transport under the viewport: play/pause, step one clip, a scrub slider
// over the take, the time and clip playing, and the speed (a project setting: the bar asks for
// a change through speed_edited and shows what the project holds).

#include <QToolBar>

class QAction;
class QDoubleSpinBox;
class QLabel;
class QSlider;

namespace styleirl::studio {

class Playback;

class PlaybackBar : public QToolBar {
  Q_OBJECT

 public:
  PlaybackBar(Playback* playback, QAction* play, QAction* step, QWidget* parent = nullptr);
  QSlider* scrubber() const { return scrub_; }

 public slots:
  void show_speed(double speed);

 signals:
  void speed_edited(double speed);

 private:
  void show_time();

  Playback* playback_;
  QSlider* scrub_;
  QLabel* time_;
  QDoubleSpinBox* speed_;
  bool updating_ = false;
};

}  // namespace styleirl::studio
