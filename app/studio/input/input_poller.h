#pragma once
// InputPoller: polls an InputSource (usually an InputMixer of the keyboard and the gamepad) from
// a QTimer on the thread that owns it, the studio's UI thread, and reports changes as signals.
// The time passed to poll() is the time since start(), so an input script plays from start().

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>

#include "app/studio/input/input_state.h"

namespace styleirl::studio {

class InputPoller : public QObject {
  Q_OBJECT

 public:
  // `source` is not owned and must outlive the poller. `interval_ms` > 0.
  explicit InputPoller(InputSource* source, int interval_ms = 10, QObject* parent = nullptr);

  void start();
  void stop() { timer_.stop(); }
  bool running() const { return timer_.isActive(); }
  // Polls once now (the timer calls this).
  void pollNow();

 signals:
  // The reading changed; `pressed` holds the buttons that went down since the last reading.
  void inputChanged(const styleirl::studio::InputState& now,
                    const styleirl::studio::InputState& pressed);
  // The source connected or disconnected (a pad plugged or unplugged), or changed its name.
  void deviceChanged(bool connected, const QString& description);

 private:
  InputSource* source_;
  QTimer timer_;
  QElapsedTimer clock_;
  InputState last_;
  bool last_connected_ = false;
  std::string last_description_;
  bool reported_ = false;
};

}  // namespace styleirl::studio
