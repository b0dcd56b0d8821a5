#pragma once
// The studio's one input interface (issue 18): what the designer asks the character to do,
// read the same way from a gamepad, the keyboard or an input script. docs/input.md lists the
// bindings of each source.

#include <string>

namespace styleirl::studio {

// One reading of an input source. The direction is in the designer's frame: x to the right,
// y forward (away from the camera). It is a unit vector while `speed` > 0 and (0, 0) otherwise.
// Buttons report whether they are held now; a caller that wants a press (record toggles on R)
// compares two readings.
struct InputState {
  float x = 0.0f;
  float y = 0.0f;
  float speed = 0.0f;  // 0 (no steering) .. 1 (stick fully deflected)
  bool jump = false;
  bool stop = false;
  bool run = false;
  bool record = false;

  bool operator==(const InputState&) const = default;
};

// A source of InputStates. poll() is called from one thread (the studio's UI timer); between
// calls the reading is stable.
class InputSource {
 public:
  virtual ~InputSource() = default;

  // Brings the reading up to date: the pad reads SDL's events, the script moves to `seconds`
  // (time since the script started), the keyboard (fed key events) ignores it.
  virtual void poll(double seconds) = 0;
  virtual InputState state() const = 0;
  // False when a pad source has no pad (none plugged, or the one in use was unplugged).
  virtual bool connected() const = 0;
  // For the status bar: "Xbox 360 Controller", "Keyboard", "Script demo.txt".
  virtual std::string description() const = 0;
};

// Applies a radial dead zone to a stick reading (components in [-1, 1], y forward): below
// `dead_zone` of full deflection the result is neutral; beyond it the magnitude is rescaled so
// speed runs from 0 at the dead zone's edge to 1 at full deflection. Requires 0 <= dead_zone < 1.
InputState stickToState(float stick_x, float stick_y, float dead_zone);

}  // namespace styleirl::studio
