// The poller: an input script played from start() through a QTimer, its changes reported as
// signals with the buttons pressed, and the device reported once. The script's lines are 0.4 s
// apart so that a poll delayed by a busy host still sees each of them.
#include <QCoreApplication>
#include <QElapsedTimer>
#include <catch2/catch.hpp>
#include <vector>

#include "app/studio/input/input_poller.h"
#include "app/studio/input/script_source.h"

using namespace styleirl::studio;

TEST_CASE("poller: a script's changes arrive as signals, in order", "[input][poller]") {
  int argc = 1;
  char name[] = "styleirl_studio_input_tests";
  char* argv[] = {name, nullptr};
  QCoreApplication app(argc, argv);
  auto script = ScriptSource::parse("0 dir=0,1\n0.4 dir=0,1 jump\n0.8 dir=0,1\n1.2\n", "s");
  REQUIRE(script.ok());
  InputPoller poller(&*script, 5);
  std::vector<std::pair<InputState, InputState>> changes;
  std::vector<QString> devices;
  QObject::connect(
      &poller, &InputPoller::inputChanged,
      [&](const InputState& now, const InputState& edges) { changes.emplace_back(now, edges); });
  QObject::connect(&poller, &InputPoller::deviceChanged,
                   [&](bool connected, const QString& description) {
                     CHECK(connected);
                     devices.push_back(description);
                   });
  poller.start();
  QElapsedTimer waited;
  waited.start();
  while ((changes.empty() || changes.back().first != InputState{}) && waited.elapsed() < 10000) {
    QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents, 50);
  }
  poller.stop();
  CHECK(devices == std::vector<QString>{QStringLiteral("Script s")});
  const InputState forward{0, 1, 1};
  InputState forward_jump = forward;
  forward_jump.jump = true;
  const InputState jump_pressed{0, 0, 0, true, false, false, false};
  REQUIRE(changes.size() == 4);
  CHECK(changes[0] == std::pair{forward, InputState{}});
  CHECK(changes[1] == std::pair{forward_jump, jump_pressed});
  CHECK(changes[2] == std::pair{forward, InputState{}});
  CHECK(changes[3] == std::pair{InputState{}, InputState{}});
}
