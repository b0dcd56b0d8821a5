#include "app/studio/input/keyboard_source.h"

#include <QKeyEvent>
#include <cmath>

namespace styleirl::studio {
namespace {

enum Binding { kForward, kBack, kLeft, kRight, kRun, kJump, kRecord, kNone };

Binding bindingOf(int key) {
  switch (key) {
    case Qt::Key_W:
    case Qt::Key_Up:
      return kForward;
    case Qt::Key_S:
    case Qt::Key_Down:
      return kBack;
    case Qt::Key_A:
    case Qt::Key_Left:
      return kLeft;
    case Qt::Key_D:
    case Qt::Key_Right:
      return kRight;
    case Qt::Key_Shift:
      return kRun;
    case Qt::Key_Space:
      return kJump;
    case Qt::Key_R:
      return kRecord;
    default:
      return kNone;
  }
}

}  // namespace

bool KeyboardSource::handleKeyEvent(const QKeyEvent& event) {
  const bool pressed = event.type() == QEvent::KeyPress;
  if (!pressed && event.type() != QEvent::KeyRelease) return false;
  return handleKey(event.key(), pressed, event.isAutoRepeat());
}

bool KeyboardSource::handleKey(int qt_key, bool pressed, bool autorepeat) {
  const Binding binding = bindingOf(qt_key);
  if (binding == kNone) return false;
  if (autorepeat) return true;
  if (pressed) {
    held_.insert(binding);
  } else {
    held_.erase(binding);
  }
  return true;
}

InputState KeyboardSource::state() const {
  auto held = [this](Binding b) { return held_.count(b) > 0; };
  const float x = (held(kRight) ? 1.0f : 0.0f) - (held(kLeft) ? 1.0f : 0.0f);
  const float y = (held(kForward) ? 1.0f : 0.0f) - (held(kBack) ? 1.0f : 0.0f);
  InputState state;
  if (x != 0.0f || y != 0.0f) {
    const float length = std::hypot(x, y);
    state.x = x / length;
    state.y = y / length;
    state.speed = 1.0f;
  }
  state.run = held(kRun);
  state.jump = held(kJump);
  state.record = held(kRecord);
  return state;
}

}  // namespace styleirl::studio
