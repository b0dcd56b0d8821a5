#include "app/studio/input/gamepad_source.h"

#include <SDL.h>

#include <algorithm>
#include <string>

namespace styleirl::studio {

struct GamepadSource::Pad {
  SDL_GameController* controller = nullptr;
  int instance_id = -1;
  std::string name;
  ~Pad() { SDL_GameControllerClose(controller); }
};

namespace {

float axis(SDL_GameController* controller, SDL_GameControllerAxis which) {
  return std::clamp(static_cast<float>(SDL_GameControllerGetAxis(controller, which)) / 32767.0f,
                    -1.0f, 1.0f);
}

bool button(SDL_GameController* controller, SDL_GameControllerButton which) {
  return SDL_GameControllerGetButton(controller, which) != 0;
}

bool stickPastDeadZone(const SDL_ControllerAxisEvent& event, float dead_zone) {
  if (event.axis != SDL_CONTROLLER_AXIS_LEFTX && event.axis != SDL_CONTROLLER_AXIS_LEFTY) {
    return false;
  }
  return std::abs(static_cast<float>(event.value)) / 32767.0f > dead_zone;
}

}  // namespace

Result<std::unique_ptr<GamepadSource>> GamepadSource::open(GamepadOptions options) {
  if (!(options.dead_zone >= 0.0f && options.dead_zone < 1.0f)) {
    return Error{"the gamepad dead zone must be at least 0 and below 1, not " +
                 std::to_string(options.dead_zone)};
  }
  SDL_SetHint(SDL_HINT_NO_SIGNAL_HANDLERS, "1");
  SDL_SetHint(SDL_HINT_JOYSTICK_ALLOW_BACKGROUND_EVENTS, "1");
  if (SDL_InitSubSystem(SDL_INIT_GAMECONTROLLER) != 0) {
    return Error{std::string("gamepads unavailable: SDL could not start its game-controller "
                             "subsystem: ") +
                 SDL_GetError()};
  }
  std::unique_ptr<GamepadSource> source(new GamepadSource(options));
  for (int i = 0; i < SDL_NumJoysticks(); ++i) source->addPad(i);
  return source;
}

GamepadSource::GamepadSource(GamepadOptions options) : options_(options) {}

GamepadSource::~GamepadSource() {
  pads_.clear();
  SDL_QuitSubSystem(SDL_INIT_GAMECONTROLLER);
}

void GamepadSource::addPad(int device_index) {
  if (!SDL_IsGameController(device_index)) return;
  const int id = SDL_JoystickGetDeviceInstanceID(device_index);
  for (const auto& pad : pads_) {
    if (pad->instance_id == id) return;  // the added event of a pad opened at start
  }
  SDL_GameController* controller = SDL_GameControllerOpen(device_index);
  if (controller == nullptr) return;
  auto pad = std::make_unique<Pad>();
  pad->controller = controller;
  pad->instance_id = id;
  const char* name = SDL_GameControllerName(controller);
  pad->name = name != nullptr ? name : "Gamepad";
  pads_.push_back(std::move(pad));
  active_ = id;  // the last one plugged in, until another is touched
}

void GamepadSource::removePad(int instance_id) {
  std::erase_if(pads_, [&](const auto& pad) { return pad->instance_id == instance_id; });
  if (active_ == instance_id) active_ = -1;
}

void GamepadSource::poll(double) {
  SDL_Event event;
  while (SDL_PollEvent(&event) != 0) {
    switch (event.type) {
      case SDL_CONTROLLERDEVICEADDED:
        addPad(event.cdevice.which);
        break;
      case SDL_CONTROLLERDEVICEREMOVED:
        removePad(event.cdevice.which);
        break;
      case SDL_CONTROLLERBUTTONDOWN:
        active_ = event.cbutton.which;
        break;
      case SDL_CONTROLLERAXISMOTION:
        if (stickPastDeadZone(event.caxis, options_.dead_zone)) active_ = event.caxis.which;
        break;
      default:
        break;
    }
  }
}

GamepadSource::Pad* GamepadSource::activePad() const {
  for (const auto& pad : pads_) {
    if (pad->instance_id == active_) return pad.get();
  }
  return nullptr;
}

InputState GamepadSource::state() const {
  const Pad* pad = activePad();
  if (pad == nullptr) return {};
  SDL_GameController* c = pad->controller;
  // SDL's y axis points down; ours points forward.
  InputState state = stickToState(axis(c, SDL_CONTROLLER_AXIS_LEFTX),
                                  -axis(c, SDL_CONTROLLER_AXIS_LEFTY), options_.dead_zone);
  state.jump = button(c, SDL_CONTROLLER_BUTTON_A);
  state.stop = button(c, SDL_CONTROLLER_BUTTON_B);
  state.run = button(c, SDL_CONTROLLER_BUTTON_X) || button(c, SDL_CONTROLLER_BUTTON_RIGHTSHOULDER);
  state.record = button(c, SDL_CONTROLLER_BUTTON_START);
  return state;
}

bool GamepadSource::connected() const { return activePad() != nullptr; }

std::string GamepadSource::description() const {
  const Pad* pad = activePad();
  return pad != nullptr ? pad->name : "No gamepad";
}

}  // namespace styleirl::studio
