#pragma once
// GamepadSource: gamepads through SDL2's GameController API (Qt 6 has no gamepad module).
// Opening it initialises only SDL's game-controller subsystem (and what it needs: joystick,
// events), with SDL_HINT_NO_SIGNAL_HANDLERS so SDL never takes SIGINT/SIGTERM from the app.
// The caller polls it from a timer on the thread that opened it; no other SDL call is made.
//
// Default mapping (SDL names the buttons by position, Xbox labels in brackets):
//   left stick             direction and speed, radial dead zone (default 0.2 of full deflection)
//   south [A]              jump
//   east [B]               stop
//   west [X] or right shoulder [RB]   run
//   start [Menu]           record
// Every plugged pad is opened; the one read is the last one touched (a button, or a stick past
// the dead zone), else the last plugged in. Unplugging the pad in use leaves the source
// disconnected (neutral state) until another pad is plugged in or touched.

#include <memory>
#include <vector>

#include "app/studio/input/input_state.h"
#include "core/util/result.h"

namespace styleirl::studio {

struct GamepadOptions {
  float dead_zone = 0.2f;  // fraction of full deflection, in [0, 1)
};

class GamepadSource final : public InputSource {
 public:
  // Fails with SDL's message when the subsystem cannot start (the studio then offers keyboard
  // only), or naming a dead zone outside [0, 1). Pads already plugged in are opened at once.
  static Result<std::unique_ptr<GamepadSource>> open(GamepadOptions options = {});
  ~GamepadSource() override;
  GamepadSource(const GamepadSource&) = delete;
  GamepadSource& operator=(const GamepadSource&) = delete;

  void poll(double seconds) override;
  InputState state() const override;
  bool connected() const override;
  std::string description() const override;  // the pad's name, or "No gamepad"
  int padCount() const { return static_cast<int>(pads_.size()); }

 private:
  struct Pad;
  explicit GamepadSource(GamepadOptions options);
  void addPad(int device_index);
  void removePad(int instance_id);
  Pad* activePad() const;

  GamepadOptions options_;
  std::vector<std::unique_ptr<Pad>> pads_;
  int active_ = -1;  // SDL instance id of the pad in use, -1 for none
};

}  // namespace styleirl::studio
