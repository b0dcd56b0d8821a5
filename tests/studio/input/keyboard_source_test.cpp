// The keyboard source: Drive-mode keys as docs/input.md lists them, fed Qt key events.
#include <QKeyEvent>
#include <catch2/catch.hpp>

#include "app/studio/input/keyboard_source.h"

using styleirl::studio::InputState;
using styleirl::studio::KeyboardSource;

namespace {

bool press(KeyboardSource& keys, int key, bool autorepeat = false) {
  const QKeyEvent event(QEvent::KeyPress, key, Qt::NoModifier, QString(), autorepeat);
  return keys.handleKeyEvent(event);
}

bool release(KeyboardSource& keys, int key) {
  const QKeyEvent event(QEvent::KeyRelease, key, Qt::NoModifier);
  return keys.handleKeyEvent(event);
}

}  // namespace

TEST_CASE("keyboard: W/A/S/D and the arrows steer at full speed", "[input][keyboard]") {
  const struct {
    int key;
    float x, y;
  } cases[] = {{Qt::Key_W, 0, 1},     {Qt::Key_Up, 0, 1},   {Qt::Key_S, 0, -1},
               {Qt::Key_Down, 0, -1}, {Qt::Key_A, -1, 0},   {Qt::Key_Left, -1, 0},
               {Qt::Key_D, 1, 0},     {Qt::Key_Right, 1, 0}};
  for (const auto& c : cases) {
    KeyboardSource keys;
    CHECK(press(keys, c.key));
    const InputState s = keys.state();
    CHECK(s.x == Approx(c.x));
    CHECK(s.y == Approx(c.y));
    CHECK(s.speed == 1.0f);
    CHECK(release(keys, c.key));
    CHECK(keys.state() == InputState{});
  }
}

TEST_CASE("keyboard: two keys give a unit diagonal, opposite keys cancel", "[input][keyboard]") {
  KeyboardSource keys;
  press(keys, Qt::Key_W);
  press(keys, Qt::Key_D);
  CHECK(keys.state().x == Approx(std::sqrt(0.5f)));
  CHECK(keys.state().y == Approx(std::sqrt(0.5f)));
  press(keys, Qt::Key_A);  // left and right cancel: straight forward
  CHECK(keys.state().x == Approx(0.0f).margin(1e-6));
  CHECK(keys.state().y == Approx(1.0f));
  press(keys, Qt::Key_S);  // everything cancels: no steering
  CHECK(keys.state().speed == 0.0f);
  CHECK(keys.state().x == 0.0f);
}

TEST_CASE("keyboard: Shift runs, Space jumps, R records, other keys are not consumed",
          "[input][keyboard]") {
  KeyboardSource keys;
  CHECK(press(keys, Qt::Key_Shift));
  CHECK(press(keys, Qt::Key_Space));
  CHECK(press(keys, Qt::Key_R));
  InputState s = keys.state();
  CHECK(s.run);
  CHECK(s.jump);
  CHECK(s.record);
  CHECK_FALSE(s.stop);
  CHECK(s.speed == 0.0f);
  release(keys, Qt::Key_Space);
  s = keys.state();
  CHECK_FALSE(s.jump);
  CHECK(s.run);
  CHECK_FALSE(press(keys, Qt::Key_Q));
  CHECK_FALSE(press(keys, Qt::Key_Escape));
  keys.release();  // focus lost: nothing stays held
  CHECK(keys.state() == InputState{});
}

TEST_CASE("keyboard: an auto-repeated press is consumed and changes nothing", "[input][keyboard]") {
  KeyboardSource keys;
  CHECK(press(keys, Qt::Key_W, /*autorepeat=*/true));
  CHECK(keys.state() == InputState{});
  press(keys, Qt::Key_W);
  release(keys, Qt::Key_W);
  CHECK(press(keys, Qt::Key_W, true));  // a stray repeat after the release does not re-press
  CHECK(keys.state() == InputState{});
}
