#include "app/studio/input/input_poller.h"

#include <cassert>

#include "app/studio/input/input_mixer.h"

namespace styleirl::studio {

InputPoller::InputPoller(InputSource* source, int interval_ms, QObject* parent)
    : QObject(parent), source_(source) {
  assert(source != nullptr && interval_ms > 0);
  timer_.setInterval(interval_ms);
  timer_.setTimerType(Qt::PreciseTimer);
  connect(&timer_, &QTimer::timeout, this, &InputPoller::pollNow);
}

void InputPoller::start() {
  clock_.start();
  timer_.start();
}

void InputPoller::pollNow() {
  const double seconds = clock_.isValid() ? static_cast<double>(clock_.nsecsElapsed()) * 1e-9 : 0.0;
  source_->poll(seconds);
  const InputState now = source_->state();
  const bool connected = source_->connected();
  const std::string description = source_->description();
  if (!reported_ || connected != last_connected_ || description != last_description_) {
    last_connected_ = connected;
    last_description_ = description;
    emit deviceChanged(connected, QString::fromStdString(description));
  }
  if (!reported_ || now != last_) {
    const InputState edges = pressed(last_, now);
    last_ = now;
    emit inputChanged(now, edges);
  }
  reported_ = true;
}

}  // namespace styleirl::studio
