// The gamepad source through SDL's virtual joystick (no device, no display): the stick and the
// default button mapping read with the dead zone applied, the last pad touched is the one used,
// and an unplugged pad reports disconnected.
#include <SDL.h>
#include <signal.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "app/studio/input/gamepad_source.h"

using styleirl::studio::GamepadSource;
using styleirl::studio::InputState;

namespace {

constexpr Sint16 kFull = 32767;

Sint16 deflection(float fraction) { return static_cast<Sint16>(fraction * kFull); }

// Plugs in a virtual pad called `name` with the standard game-controller layout; returns its
// instance id.
SDL_JoystickID plugPad(const std::string& name) {
  SDL_VirtualJoystickDesc desc;
  SDL_zero(desc);
  desc.version = SDL_VIRTUAL_JOYSTICK_DESC_VERSION;
  desc.type = SDL_JOYSTICK_TYPE_GAMECONTROLLER;
  desc.naxes = SDL_CONTROLLER_AXIS_MAX;
  desc.nbuttons = SDL_CONTROLLER_BUTTON_MAX;
  desc.name = name.c_str();
  const int index = SDL_JoystickAttachVirtualEx(&desc);
  REQUIRE(index >= 0);
  // SDL gives a virtual joystick of the game-controller type its own mapping, buttons and axes
  // in SDL_GameControllerButton and SDL_GameControllerAxis order; the test relies on that.
  char* mapping = SDL_GameControllerMappingForDeviceIndex(index);
  REQUIRE(mapping != nullptr);
  const std::string text = mapping;
  SDL_free(mapping);
  for (const char* entry : {",a:b0,", ",b:b1,", ",x:b2,", ",start:b6,", ",rightshoulder:b10,",
                            ",leftx:a0,", ",lefty:a1,"}) {
    INFO(text);
    REQUIRE(text.find(entry) != std::string::npos);
  }
  return SDL_JoystickGetDeviceInstanceID(index);
}

// The virtual joystick's handle, opened by SDL when the source opened the controller.
SDL_Joystick* joystick(SDL_JoystickID id) {
  SDL_Joystick* stick = SDL_JoystickFromInstanceID(id);
  REQUIRE(stick != nullptr);
  return stick;
}

void unplugPad(SDL_JoystickID id) {
  for (int i = 0; i < SDL_NumJoysticks(); ++i) {
    if (SDL_JoystickGetDeviceInstanceID(i) == id) {
      REQUIRE(SDL_JoystickDetachVirtual(i) == 0);
      return;
    }
  }
  FAIL("no virtual pad " << id);
}

void setStick(SDL_JoystickID id, Sint16 x, Sint16 y) {
  REQUIRE(SDL_JoystickSetVirtualAxis(joystick(id), SDL_CONTROLLER_AXIS_LEFTX, x) == 0);
  REQUIRE(SDL_JoystickSetVirtualAxis(joystick(id), SDL_CONTROLLER_AXIS_LEFTY, y) == 0);
}

void setButton(SDL_JoystickID id, SDL_GameControllerButton button, bool down) {
  REQUIRE(SDL_JoystickSetVirtualButton(joystick(id), button, down ? 1 : 0) == 0);
}

}  // namespace

TEST_CASE("gamepad: the left stick gives direction and speed past the dead zone",
          "[input][gamepad]") {
  auto source = GamepadSource::open({0.2f});
  REQUIRE(source.ok());
  GamepadSource& pad = **source;
  const SDL_JoystickID id = plugPad("StyleIRL test pad");
  pad.poll(0);
  REQUIRE(pad.connected());
  CHECK(pad.description() == "StyleIRL test pad");

  setStick(id, deflection(0.15f), deflection(-0.1f));  // inside the dead zone (|v| = 0.18)
  pad.poll(0);
  CHECK(pad.state() == InputState{});
  setStick(id, kFull, 0);  // full right
  pad.poll(0);
  CHECK(pad.state().x == Approx(1.0f));
  CHECK(pad.state().y == Approx(0.0f).margin(1e-4));
  CHECK(pad.state().speed == Approx(1.0f));
  setStick(id, 0, deflection(-0.6f));  // SDL's up is negative: forward, (0.6 - 0.2) / 0.8
  pad.poll(0);
  CHECK(pad.state().x == Approx(0.0f).margin(1e-4));
  CHECK(pad.state().y == Approx(1.0f));
  CHECK(pad.state().speed == Approx(0.5f).margin(1e-3));
  setStick(id, deflection(-0.5f), deflection(0.5f));  // back-left, |v| = 0.707
  pad.poll(0);
  CHECK(pad.state().x == Approx(-std::sqrt(0.5f)).margin(1e-3));
  CHECK(pad.state().y == Approx(-std::sqrt(0.5f)).margin(1e-3));
  CHECK(pad.state().speed == Approx((std::sqrt(0.5f) - 0.2f) / 0.8f).margin(1e-3));
  unplugPad(id);
  pad.poll(0);
}

TEST_CASE("gamepad: the default mapping gives jump, stop, run and record", "[input][gamepad]") {
  auto source = GamepadSource::open();
  REQUIRE(source.ok());
  GamepadSource& pad = **source;
  const SDL_JoystickID id = plugPad("StyleIRL test pad");
  pad.poll(0);
  const struct {
    SDL_GameControllerButton button;
    InputState expected;
  } cases[] = {
      {SDL_CONTROLLER_BUTTON_A, {0, 0, 0, true, false, false, false}},
      {SDL_CONTROLLER_BUTTON_B, {0, 0, 0, false, true, false, false}},
      {SDL_CONTROLLER_BUTTON_X, {0, 0, 0, false, false, true, false}},
      {SDL_CONTROLLER_BUTTON_RIGHTSHOULDER, {0, 0, 0, false, false, true, false}},
      {SDL_CONTROLLER_BUTTON_START, {0, 0, 0, false, false, false, true}},
      {SDL_CONTROLLER_BUTTON_Y, {}},  // not bound
  };
  for (const auto& c : cases) {
    INFO("button " << SDL_GameControllerGetStringForButton(c.button));
    setButton(id, c.button, true);
    pad.poll(0);
    CHECK(pad.state() == c.expected);
    setButton(id, c.button, false);
    pad.poll(0);
    CHECK(pad.state() == InputState{});
  }
  unplugPad(id);
  pad.poll(0);
}

TEST_CASE("gamepad: the last pad touched is used, unplugging it reports disconnected",
          "[input][gamepad]") {
  auto source = GamepadSource::open();
  REQUIRE(source.ok());
  GamepadSource& pad = **source;
  CHECK_FALSE(pad.connected());
  CHECK(pad.description() == "No gamepad");
  const SDL_JoystickID first = plugPad("First pad");
  const SDL_JoystickID second = plugPad("Second pad");
  pad.poll(0);
  CHECK(pad.padCount() == 2);
  CHECK(pad.description() == "Second pad");  // the last plugged in, until one is touched

  setStick(first, kFull, 0);  // touching the first pad's stick makes it the one in use
  pad.poll(0);
  CHECK(pad.description() == "First pad");
  CHECK(pad.state().speed == Approx(1.0f));
  setButton(second, SDL_CONTROLLER_BUTTON_A, true);  // a button on the second takes over
  pad.poll(0);
  CHECK(pad.description() == "Second pad");
  CHECK(pad.state() == InputState{0, 0, 0, true, false, false, false});

  unplugPad(second);  // the pad in use goes: disconnected, neutral, until another is touched
  pad.poll(0);
  CHECK_FALSE(pad.connected());
  CHECK(pad.state() == InputState{});
  CHECK(pad.description() == "No gamepad");
  CHECK(pad.padCount() == 1);
  setButton(first, SDL_CONTROLLER_BUTTON_B, true);
  pad.poll(0);
  CHECK(pad.connected());
  CHECK(pad.state().stop);

  unplugPad(first);
  pad.poll(0);
  CHECK_FALSE(pad.connected());
  CHECK(pad.padCount() == 0);
  const SDL_JoystickID third = plugPad("Third pad");  // hot-plug: a new pad is used at once
  pad.poll(0);
  CHECK(pad.connected());
  CHECK(pad.description() == "Third pad");
  unplugPad(third);
  pad.poll(0);
}

TEST_CASE("gamepad: SDL starts only the game-controller subsystem and takes no signals",
          "[input][gamepad]") {
  // SDL leaves a signal alone when a handler is already set (Catch2 sets some), so the default
  // handlers go in for the check and the test's own come back after it.
  struct sigaction dfl = {};
  struct sigaction catch_int = {};
  struct sigaction catch_term = {};
  struct sigaction after_int = {};
  struct sigaction after_term = {};
  dfl.sa_handler = SIG_DFL;
  REQUIRE(sigaction(SIGINT, &dfl, &catch_int) == 0);
  REQUIRE(sigaction(SIGTERM, &dfl, &catch_term) == 0);
  auto source = GamepadSource::open();
  sigaction(SIGINT, &catch_int, &after_int);
  sigaction(SIGTERM, &catch_term, &after_term);
  REQUIRE(source.ok());
  CHECK(SDL_WasInit(SDL_INIT_GAMECONTROLLER) == SDL_INIT_GAMECONTROLLER);
  CHECK(SDL_WasInit(SDL_INIT_VIDEO | SDL_INIT_AUDIO | SDL_INIT_HAPTIC | SDL_INIT_SENSOR) == 0);
  CHECK(after_int.sa_handler == SIG_DFL);
  CHECK(after_term.sa_handler == SIG_DFL);
  source->reset();  // closing it shuts the subsystem down again
  CHECK(SDL_WasInit(SDL_INIT_GAMECONTROLLER) == 0);
}

TEST_CASE("gamepad: a dead zone below 0 or from 1 up is refused by name", "[input][gamepad]") {
  for (float bad : {-0.1f, 1.0f, 2.0f, std::nanf("")}) {
    auto source = GamepadSource::open({bad});
    REQUIRE_FALSE(source.ok());
    CHECK(source.error().rfind("the gamepad dead zone must be at least 0 and below 1, not ", 0) ==
          0);
  }
  CHECK(GamepadSource::open({0.0f}).ok());
}
