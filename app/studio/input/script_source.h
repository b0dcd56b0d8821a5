#pragma once
// ScriptSource: timed inputs from a text file (`--input-script FILE`), for tests and demos.
// docs/input.md gives the format; in short, one line per change of input:
//
//   # comment               blank lines and comments are skipped
//   0.0   dir=0,1 speed=0.5 from 0 s: forward at half speed
//   2.0   dir=1,0 run       from 2 s: right, full speed (speed defaults to 1), running
//   2.5   dir=1,0 run jump  from 2.5 s: the same, and jump held
//   3.0                     from 3 s: nothing held
//
// A line's state holds from its time until the next line's; before the first line the state
// is neutral. Times are seconds, strictly increasing.

#include <string>
#include <vector>

#include "app/studio/input/input_state.h"
#include "core/util/result.h"

namespace styleirl::studio {

struct ScriptEntry {
  double time = 0.0;
  InputState state;
  int line = 0;  // 1-based line in the file
};

class ScriptSource final : public InputSource {
 public:
  // Reads and validates a whole script. A bad file gives one message "FILE:LINE: what is wrong"
  // (or "FILE: ..." for a file that cannot be read or holds no timed inputs).
  static Result<ScriptSource> load(const std::string& path);
  // The same from text already read; `name` stands for the file in messages.
  static Result<ScriptSource> parse(const std::string& text, const std::string& name);

  void poll(double seconds) override;
  InputState state() const override { return current_; }
  bool connected() const override { return true; }
  std::string description() const override { return "Script " + name_; }

  const std::vector<ScriptEntry>& entries() const { return entries_; }
  // The time of the last line: from then on the state no longer changes.
  double endTime() const { return entries_.back().time; }

 private:
  std::string name_;
  std::vector<ScriptEntry> entries_;
  InputState current_;
};

}  // namespace styleirl::studio
