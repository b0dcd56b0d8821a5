// The input script (--input-script FILE): the documented format drives the documented values at
// their times, and every bad file gives one message naming its line.
#include <QTemporaryDir>
#include <catch2/catch.hpp>
#include <fstream>

#include "app/studio/input/script_source.h"

using styleirl::studio::InputState;
using styleirl::studio::ScriptSource;

namespace {

// Writes `text` to a file `name` in `dir` (a fresh temporary folder, so parallel runs never share
// it).
std::string writeScript(const QTemporaryDir& dir, const std::string& name,
                        const std::string& text) {
  const std::string path = dir.filePath(QString::fromStdString(name)).toStdString();
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string errorOf(const std::string& text) {
  auto script = ScriptSource::parse(text, "s.txt");
  REQUIRE_FALSE(script.ok());
  return script.error();
}

}  // namespace

TEST_CASE("script: a file drives its values from each line's time on", "[input][script]") {
  const QTemporaryDir dir;
  REQUIRE(dir.isValid());
  const std::string path = writeScript(dir, "drive.txt",
                                       "# forward, then right and running\n"
                                       "\n"
                                       "0.5   dir=0,1 speed=0.5\n"
                                       "2.0   dir=3,0 run   # speed defaults to 1\n"
                                       "2.5   dir=1,0 run jump\r\n"
                                       "3     stop record\n"
                                       "4\n");
  auto loaded = ScriptSource::load(path);
  REQUIRE(loaded.ok());
  ScriptSource& script = *loaded;
  CHECK(script.description() == "Script " + path);
  CHECK(script.endTime() == 4.0);
  REQUIRE(script.entries().size() == 5);
  CHECK(script.entries()[1].line == 4);

  script.poll(0.25);
  CHECK(script.state() == InputState{});  // before the first line
  script.poll(0.5);
  CHECK(script.state() == InputState{0.0f, 1.0f, 0.5f});
  script.poll(1.99);
  CHECK(script.state() == InputState{0.0f, 1.0f, 0.5f});
  script.poll(2.0);
  CHECK(script.state() == InputState{1.0f, 0.0f, 1.0f, false, false, true, false});
  script.poll(2.7);
  CHECK(script.state() == InputState{1.0f, 0.0f, 1.0f, true, false, true, false});
  script.poll(3.5);
  CHECK(script.state() == InputState{0.0f, 0.0f, 0.0f, false, true, false, true});
  script.poll(100.0);
  CHECK(script.state() == InputState{});
  script.poll(2.1);  // polling back in time reads that time again
  CHECK(script.state().run);
}

TEST_CASE("script: each bad line gives one message naming the line", "[input][script]") {
  CHECK(errorOf("0 dir=0,1\nsoon jump\n") ==
        "s.txt:2: \"soon\" is not a time (seconds, a number >= 0, first on the line)");
  CHECK(errorOf("-1 jump\n") ==
        "s.txt:1: \"-1\" is not a time (seconds, a number >= 0, first on the line)");
  CHECK(errorOf("nan jump\n").rfind("s.txt:1: \"nan\" is not a time", 0) == 0);
  CHECK(errorOf("1 jump\n1 run\n") == "s.txt:2: time 1 is not after the previous line's");
  CHECK(errorOf("1 jump\n0.5 run\n") == "s.txt:2: time 0.5 is not after the previous line's");
  CHECK(errorOf("# c\n\n0 fly\n") ==
        "s.txt:3: unknown word \"fly\" (expected dir=X,Y, speed=S, jump, stop, run, record)");
  CHECK(errorOf("0 dir=1\n") == "s.txt:1: \"dir=1\": dir wants two numbers, dir=X,Y");
  CHECK(errorOf("0 dir=1,y\n") == "s.txt:1: \"dir=1,y\": dir wants two numbers, dir=X,Y");
  CHECK(errorOf("0 dir=0,0\n") == "s.txt:1: \"dir=0,0\": the direction has no length");
  CHECK(errorOf("0 dir=0,1 speed=1.5\n") ==
        "s.txt:1: \"speed=1.5\": speed wants a number from 0 to 1");
  CHECK(errorOf("0 speed=0.5\n") == "s.txt:1: speed without dir=X,Y");
  CHECK(errorOf("0 jump jump\n") == "s.txt:1: \"jump\" given twice");
  CHECK(errorOf("0 jump=1\n") == "s.txt:1: \"jump\" takes no value");
  CHECK(errorOf("0 dir=0,1 dir=1,0\n") == "s.txt:1: \"dir\" given twice");
  CHECK(errorOf("0 jump\n" + std::string(2000, ' ') + "\n") ==
        "s.txt:2: line longer than 1000 characters");
}

TEST_CASE("script: an empty, missing or unreadable file is named", "[input][script]") {
  CHECK(errorOf("# only comments\n\n") == "s.txt: no timed inputs in the script");
  CHECK(errorOf("") == "s.txt: no timed inputs in the script");
  auto missing = ScriptSource::load("/nonexistent/script.txt");
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.error() == "/nonexistent/script.txt: cannot open the input script");
  const QTemporaryDir temporary;
  const std::string folder = temporary.path().toStdString();
  auto dir = ScriptSource::load(folder);
  REQUIRE_FALSE(dir.ok());
  CHECK(dir.error() == folder + ": is a folder, not an input script");
  auto binary = ScriptSource::parse(std::string("\x7f"
                                                "ELF\0\x01\x02",
                                                7),
                                    "b.bin");
  REQUIRE_FALSE(binary.ok());
  CHECK(binary.error().rfind("b.bin:1: ", 0) == 0);
}
