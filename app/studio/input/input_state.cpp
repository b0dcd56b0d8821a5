#include "app/studio/input/input_state.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace styleirl::studio {

InputState stickToState(float stick_x, float stick_y, float dead_zone) {
  assert(dead_zone >= 0.0f && dead_zone < 1.0f);
  InputState state;
  const float magnitude = std::hypot(stick_x, stick_y);
  if (!(magnitude > dead_zone)) return state;  // also catches NaN
  state.x = stick_x / magnitude;
  state.y = stick_y / magnitude;
  state.speed = std::min(1.0f, (magnitude - dead_zone) / (1.0f - dead_zone));
  return state;
}

}  // namespace styleirl::studio
