// The mixer: the keyboard and another source read as one, the last touched winning; and the
// button presses the studio toggles recording on.
#include <QKeyEvent>
#include <catch2/catch.hpp>

#include "app/studio/input/input_mixer.h"
#include "app/studio/input/keyboard_source.h"
#include "app/studio/input/script_source.h"

using namespace styleirl::studio;

TEST_CASE("mixer: the source touched last gives the reading", "[input][mixer]") {
  KeyboardSource keys;
  auto script = ScriptSource::parse("1 dir=1,0 speed=0.5\n3 dir=1,0 speed=0.5 jump\n", "s");
  REQUIRE(script.ok());
  InputMixer mixer;
  CHECK(mixer.description() == "No input");
  CHECK(mixer.state() == InputState{});
  mixer.add(&keys);
  mixer.add(&*script);
  mixer.poll(0.0);
  CHECK(mixer.current() == &keys);  // nothing touched yet: the first added
  mixer.poll(1.0);                  // the script starts steering
  CHECK(mixer.current() == &*script);
  CHECK(mixer.description() == "Script s");
  CHECK(mixer.state() == InputState{1, 0, 0.5f});
  keys.handleKey(Qt::Key_W, true);  // a key takes over while the script holds still
  mixer.poll(2.0);
  CHECK(mixer.current() == &keys);
  CHECK(mixer.state() == InputState{0, 1, 1});
  keys.handleKey(Qt::Key_W, false);  // letting go is not a touch: the keyboard stays current
  mixer.poll(2.5);
  CHECK(mixer.current() == &keys);
  CHECK(mixer.state() == InputState{});
  mixer.poll(3.0);  // the script changes: it is current again
  CHECK(mixer.current() == &*script);
  CHECK(mixer.state().jump);
  CHECK(mixer.connected());
}

TEST_CASE("mixer: pressed() gives only the buttons that went down", "[input][mixer]") {
  const InputState before{0, 1, 1, true, false, false, false};
  const InputState now{1, 0, 1, true, true, false, true};
  CHECK(pressed(before, now) == InputState{0, 0, 0, false, true, false, true});
  CHECK(pressed(now, now) == InputState{});
  CHECK(pressed(now, before) == InputState{});
}
