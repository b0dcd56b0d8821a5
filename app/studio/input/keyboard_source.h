#pragma once
// KeyboardSource: the studio's Drive-mode keys as an InputSource. The viewport forwards its key
// events; W/A/S/D or the arrow keys steer (full speed in the held direction, diagonals
// normalised), Shift runs, Space jumps, R is the record button. Auto-repeated events are
// ignored; release() clears everything (call it when the viewport loses focus so no key sticks).

#include <set>

#include "app/studio/input/input_state.h"

class QKeyEvent;

namespace styleirl::studio {

class KeyboardSource final : public InputSource {
 public:
  // Returns true when the event's key is one of the Drive bindings (the caller then accepts it).
  bool handleKeyEvent(const QKeyEvent& event);
  // The same from a Qt::Key and whether it went down; `autorepeat` events are consumed unused.
  bool handleKey(int qt_key, bool pressed, bool autorepeat = false);
  void release() { held_.clear(); }

  void poll(double) override {}
  InputState state() const override;
  bool connected() const override { return true; }
  std::string description() const override { return "Keyboard"; }

 private:
  std::set<int> held_;  // binding codes (see keyboard_source.cpp), not raw keys
};

}  // namespace styleirl::studio
