#include "app/studio/playback_bar.h"

#include <cmath>

#include <QDoubleSpinBox>
#include <QLabel>
#include <QSlider>

#include "app/studio/playback.h"

namespace styleirl::studio {

namespace {
constexpr int kTicksPerSecond = 100;
}

PlaybackBar::PlaybackBar(Playback* playback, QAction* play, QAction* step, QWidget* parent)
    : QToolBar(tr("Playback"), parent), playback_(playback) {
  setObjectName(QStringLiteral("PlaybackBar"));
  addAction(play);
  addAction(step);
  scrub_ = new QSlider(Qt::Horizontal, this);
  scrub_->setToolTip(tr("Scrub through the take"));
  scrub_->setMinimumWidth(240);
  addWidget(scrub_);
  time_ = new QLabel(this);
  time_->setMinimumWidth(280);
  addWidget(time_);
  addWidget(new QLabel(tr(" Speed "), this));
  speed_ = new QDoubleSpinBox(this);
  speed_->setRange(0.05, 4);
  speed_->setSingleStep(0.25);
  speed_->setSuffix(tr("×"));
  speed_->setValue(1);
  addWidget(speed_);
  connect(scrub_, &QSlider::valueChanged, this, [this](int v) {
    if (!updating_) playback_->seek(static_cast<double>(v) / kTicksPerSecond);
  });
  connect(speed_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
    if (!updating_) emit speed_edited(v);
  });
  connect(playback_, &Playback::time_changed, this, &PlaybackBar::show_time);
  connect(playback_, &Playback::path_changed, this, &PlaybackBar::show_time);
  show_time();
}

void PlaybackBar::show_speed(double speed) {
  updating_ = true;
  speed_->setValue(speed);
  updating_ = false;
}

void PlaybackBar::show_time() {
  const double t = playback_->clock().time(), d = playback_->clock().duration();
  updating_ = true;
  scrub_->setRange(0, static_cast<int>(std::lround(d * kTicksPerSecond)));
  scrub_->setValue(static_cast<int>(std::lround(t * kTicksPerSecond)));
  updating_ = false;
  const int k = playback_->current_clip();
  time_->setText(k < 0 ? tr("No take")
                       : tr("%1 / %2 s  %3, clip %4 of %5")
                             .arg(t, 0, 'f', 2)
                             .arg(d, 0, 'f', 2)
                             .arg(playback_->label())
                             .arg(k + 1)
                             .arg(playback_->path()->num_clips()));
}

}  // namespace styleirl::studio
