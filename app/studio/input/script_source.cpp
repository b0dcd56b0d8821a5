#include "app/studio/input/script_source.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace styleirl::studio {
namespace {

constexpr std::size_t kMaxLineLength = 1000;

bool parseNumber(const std::string& text, double& out) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, out);
  return ec == std::errc() && ptr == end && std::isfinite(out);
}

// One "key" or "key=value" word into `state`; returns what is wrong, or "" when it is fine.
std::string applyWord(const std::string& word, InputState& state, bool& has_dir, bool& has_speed) {
  const auto eq = word.find('=');
  const std::string key = word.substr(0, eq);
  const std::string value = eq == std::string::npos ? "" : word.substr(eq + 1);
  bool* flag = key == "jump"     ? &state.jump
               : key == "stop"   ? &state.stop
               : key == "run"    ? &state.run
               : key == "record" ? &state.record
                                 : nullptr;
  if (flag != nullptr) {
    if (eq != std::string::npos) return "\"" + key + "\" takes no value";
    if (*flag) return "\"" + key + "\" given twice";
    *flag = true;
    return "";
  }
  if (key == "dir") {
    const auto comma = value.find(',');
    double x = 0, y = 0;
    if (has_dir) return "\"dir\" given twice";
    if (comma == std::string::npos || !parseNumber(value.substr(0, comma), x) ||
        !parseNumber(value.substr(comma + 1), y)) {
      return "\"" + word + "\": dir wants two numbers, dir=X,Y";
    }
    const double length = std::hypot(x, y);
    if (!(length > 1e-6)) return "\"" + word + "\": the direction has no length";
    state.x = static_cast<float>(x / length);
    state.y = static_cast<float>(y / length);
    has_dir = true;
    return "";
  }
  if (key == "speed") {
    double speed = 0;
    if (has_speed) return "\"speed\" given twice";
    if (!parseNumber(value, speed) || speed < 0 || speed > 1) {
      return "\"" + word + "\": speed wants a number from 0 to 1";
    }
    state.speed = static_cast<float>(speed);
    has_speed = true;
    return "";
  }
  return "unknown word \"" + word + "\" (expected dir=X,Y, speed=S, jump, stop, run, record)";
}

// One non-blank line into `entry`; returns what is wrong, or "".
std::string parseLine(const std::string& line, double previous_time, bool first,
                      ScriptEntry& entry) {
  std::istringstream words(line);
  std::string time_word;
  words >> time_word;
  if (!parseNumber(time_word, entry.time) || entry.time < 0) {
    return "\"" + time_word + "\" is not a time (seconds, a number >= 0, first on the line)";
  }
  if (!first && !(entry.time > previous_time)) {
    return "time " + time_word + " is not after the previous line's";
  }
  bool has_dir = false, has_speed = false;
  for (std::string word; words >> word;) {
    if (word[0] == '#') break;
    if (std::string problem = applyWord(word, entry.state, has_dir, has_speed); !problem.empty()) {
      return problem;
    }
  }
  if (has_speed && !has_dir && entry.state.speed > 0) return "speed without dir=X,Y";
  if (has_dir && !has_speed) entry.state.speed = 1.0f;
  if (entry.state.speed == 0.0f) entry.state.x = entry.state.y = 0.0f;
  return "";
}

}  // namespace

Result<ScriptSource> ScriptSource::parse(const std::string& text, const std::string& name) {
  ScriptSource source;
  source.name_ = name;
  std::istringstream lines(text);
  int number = 0;
  for (std::string line; std::getline(lines, line);) {
    ++number;
    const std::string where = name + ":" + std::to_string(number) + ": ";
    if (line.size() > kMaxLineLength) return Error{where + "line longer than 1000 characters"};
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    ScriptEntry entry;
    entry.line = number;
    const double previous = source.entries_.empty() ? 0.0 : source.entries_.back().time;
    if (std::string problem = parseLine(line, previous, source.entries_.empty(), entry);
        !problem.empty()) {
      return Error{where + problem};
    }
    source.entries_.push_back(entry);
  }
  if (source.entries_.empty()) return Error{name + ": no timed inputs in the script"};
  return source;
}

Result<ScriptSource> ScriptSource::load(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    return Error{path + ": is a folder, not an input script"};
  std::ifstream file(path, std::ios::binary);
  if (!file) return Error{path + ": cannot open the input script"};
  std::ostringstream text;
  text << file.rdbuf();
  if (file.bad()) return Error{path + ": reading the input script failed"};
  return parse(text.str(), path);
}

void ScriptSource::poll(double seconds) {
  // The last entry at or before `seconds`, if any.
  const auto after = std::upper_bound(entries_.begin(), entries_.end(), seconds,
                                      [](double t, const ScriptEntry& e) { return t < e.time; });
  current_ = after == entries_.begin() ? InputState{} : std::prev(after)->state;
}

}  // namespace styleirl::studio
