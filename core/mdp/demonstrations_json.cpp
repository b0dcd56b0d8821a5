#include "core/mdp/demonstrations_json.h"

#include <limits>
#include <new>
#include <set>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/mdp/json_reading.h"
#include "core/mdp/json_sax_values.h"
#include "core/mdp/json_writing.h"

namespace styleirl {

namespace {

constexpr uint64_t kMaxStateIndex = std::numeric_limits<StateId>::max() - 1;
constexpr uint64_t kMaxActionIndex = std::numeric_limits<int32_t>::max() - 1;

// DemonstrationsJsonReader: the SAX handler that turns the event stream of a demonstrations
// file into Demonstrations, appending each step as it is read. It tracks the containers it is
// inside (top object, "trajectories", a trajectory, "steps", a step) and skips the values of
// unknown keys whatever their size. Every handler returns false after recording the first
// problem, which stops the parser; required keys are checked in finish().
class DemonstrationsJsonReader final : public JsonSaxValues<DemonstrationsJsonReader> {
 public:
  explicit DemonstrationsJsonReader(const std::string& source) : source_(source) {}

  // The demonstrations, or the first problem found. parsed is what sax_parse returned;
  // input_bytes is how long the input was.
  Result<Demonstrations> finish(bool parsed, uint64_t input_bytes, uint64_t skipped_bytes = 0);

  bool string(string_t& s) override;
  bool start_object(std::size_t) override;
  bool key(string_t& k) override;
  bool end_object() override;
  bool start_array(std::size_t) override;
  bool end_array() override;
  bool parse_error(std::size_t position, const std::string& last_token,
                   const nlohmann::detail::exception& ex) override;

 private:
  enum class Frame { kTop, kTrajectories, kTrajectory, kSteps, kStep };
  // What the next value is (from the key just read, or from the enclosing array); also the
  // bit that marks a key as seen.
  enum class Slot {
    kDocument,
    kFormat,
    kTrajectories,
    kTrajectory,
    kSteps,
    kStep,
    kStepState,
    kStepAction,
    kStepExtra,  // a third or later entry of a step: counted for the message, then rejected
    kIgnored,
  };
  struct SeenKeys {
    uint32_t known = 0;
    std::set<std::string> unknown;
    bool has(Slot s) const { return (known & bit(s)) != 0; }
    static uint32_t bit(Slot s) { return uint32_t{1} << static_cast<int>(s); }
    void clear() {
      known = 0;
      unknown.clear();
    }
  };

  Slot next_slot() const;
  friend class JsonSaxValues<DemonstrationsJsonReader>;  // calls scalar() and number()
  bool scalar(JsonKind kind);
  bool number(const JsonNumber& n);
  bool fail(std::string message);
  bool wrong_kind(Slot slot, JsonKind found);
  std::string here_trajectory() const {
    return "trajectory " + std::to_string(demos_.trajectories.size() - 1);
  }
  std::string here_step() const {  // the step being read (its index is the count so far)
    return here_trajectory() + ", step " + std::to_string(demos_.trajectories.back().steps.size());
  }

  const std::string& source_;
  std::string error_;
  size_t syntax_error_position_ = 0;  // > 0 after a JSON syntax error
  std::string syntax_error_what_;
  std::vector<Frame> frames_;
  Slot key_slot_ = Slot::kIgnored;
  uint64_t skip_depth_ = 0;
  SeenKeys top_keys_, trajectory_keys_;

  Demonstrations demos_;
  Step step_;                  // the step being read
  uint64_t step_entries_ = 0;  // entries of it read so far
};

bool DemonstrationsJsonReader::fail(std::string message) {
  if (error_.empty()) error_ = source_ + ": " + message;
  return false;
}

DemonstrationsJsonReader::Slot DemonstrationsJsonReader::next_slot() const {
  if (frames_.empty()) return Slot::kDocument;
  switch (frames_.back()) {
    case Frame::kTop:
    case Frame::kTrajectory:
      return key_slot_;
    case Frame::kTrajectories:
      return Slot::kTrajectory;
    case Frame::kSteps:
      return Slot::kStep;
    case Frame::kStep:
      return step_entries_ == 0   ? Slot::kStepState
             : step_entries_ == 1 ? Slot::kStepAction
                                  : Slot::kStepExtra;
  }
  return Slot::kIgnored;
}

bool DemonstrationsJsonReader::wrong_kind(Slot slot, JsonKind found) {
  const std::string kind = json_kind_name(found);
  switch (slot) {
    case Slot::kDocument:
      return fail("the top level must be an object, found " + kind);
    case Slot::kFormat:
      return fail("\"format\" must be the string \"" + std::string(kDemonstrationsFormat) +
                  "\", found " + kind);
    case Slot::kTrajectories:
      return fail("\"trajectories\" must be an array of objects, found " + kind);
    case Slot::kTrajectory:
      return fail("trajectory " + std::to_string(demos_.trajectories.size()) +
                  " must be an object, found " + kind);
    case Slot::kSteps:
      return fail(here_trajectory() +
                  ": \"steps\" must be an array of [state, action] pairs, found " + kind);
    case Slot::kStep:
      return fail(here_step() + " must be [state, action], found " + kind);
    case Slot::kStepState:
      return fail(here_step() + ": the state must be a non-negative integer, found " + kind);
    case Slot::kStepAction:
      return fail(here_step() + ": the action must be a non-negative integer, found " + kind);
    case Slot::kStepExtra:
    case Slot::kIgnored:
      return true;
  }
  return true;
}

bool DemonstrationsJsonReader::scalar(JsonKind kind) {
  if (skip_depth_ > 0) return true;
  const Slot slot = next_slot();
  if (slot == Slot::kStepExtra) {
    ++step_entries_;
    return true;
  }
  return wrong_kind(slot, kind);
}

bool DemonstrationsJsonReader::string(string_t& s) {
  if (skip_depth_ > 0) return true;
  const Slot slot = next_slot();
  if (slot == Slot::kFormat) {
    if (s != kDemonstrationsFormat) {
      return fail("\"format\" is " + quote_for_message(s) + ", expected \"" +
                  std::string(kDemonstrationsFormat) + "\"");
    }
    return true;
  }
  return scalar(JsonKind::kString);
}

bool DemonstrationsJsonReader::number(const JsonNumber& n) {
  if (skip_depth_ > 0) return true;
  const Slot slot = next_slot();
  if (slot != Slot::kStepState && slot != Slot::kStepAction) return scalar(JsonKind::kNumber);
  const bool is_state = slot == Slot::kStepState;
  const std::string what = is_state ? ": the state is " : ": the action is ";
  uint64_t index = 0;
  if (!n.as_index(&index)) {
    return fail(here_step() + what + n.to_string() + ", expected a non-negative integer");
  }
  const uint64_t most = is_state ? kMaxStateIndex : kMaxActionIndex;
  if (index > most) {
    return fail(here_step() + what + n.to_string() + ", larger than any " +
                (is_state ? "state" : "action") + " index can be (at most " + std::to_string(most) +
                ")");
  }
  if (is_state) {
    step_.state = static_cast<StateId>(index);
  } else {
    step_.action = static_cast<int32_t>(index);
  }
  ++step_entries_;
  return true;
}

bool DemonstrationsJsonReader::key(string_t& k) {
  if (skip_depth_ > 0) return true;
  SeenKeys* seen = nullptr;
  std::string where;
  Slot slot = Slot::kIgnored;
  if (frames_.back() == Frame::kTop) {
    seen = &top_keys_;
    if (k == "format") {
      slot = Slot::kFormat;
    } else if (k == "trajectories") {
      slot = Slot::kTrajectories;
    }
  } else {
    assert(frames_.back() == Frame::kTrajectory && "keys only come inside objects");
    seen = &trajectory_keys_;
    where = here_trajectory() + ": ";
    if (k == "steps") slot = Slot::kSteps;
  }
  const bool repeated = slot == Slot::kIgnored ? !seen->unknown.insert(k).second : seen->has(slot);
  if (repeated) return fail(where + "the key " + quote_for_message(k) + " appears twice");
  seen->known |= SeenKeys::bit(slot);
  key_slot_ = slot;
  return true;
}

bool DemonstrationsJsonReader::start_object(std::size_t) {
  if (skip_depth_ > 0) {
    ++skip_depth_;
    return true;
  }
  switch (const Slot slot = next_slot()) {
    case Slot::kDocument:
      frames_.push_back(Frame::kTop);
      return true;
    case Slot::kTrajectory:
      demos_.trajectories.emplace_back();
      trajectory_keys_.clear();
      frames_.push_back(Frame::kTrajectory);
      return true;
    case Slot::kStepExtra:
      ++step_entries_;
      [[fallthrough]];
    case Slot::kIgnored:
      skip_depth_ = 1;
      return true;
    default:
      return wrong_kind(slot, JsonKind::kObject);
  }
}

bool DemonstrationsJsonReader::start_array(std::size_t) {
  if (skip_depth_ > 0) {
    ++skip_depth_;
    return true;
  }
  switch (const Slot slot = next_slot()) {
    case Slot::kTrajectories:
      frames_.push_back(Frame::kTrajectories);
      return true;
    case Slot::kSteps:
      frames_.push_back(Frame::kSteps);
      return true;
    case Slot::kStep:
      step_ = Step{};
      step_entries_ = 0;
      frames_.push_back(Frame::kStep);
      return true;
    case Slot::kStepExtra:
      ++step_entries_;
      [[fallthrough]];
    case Slot::kIgnored:
      skip_depth_ = 1;
      return true;
    default:
      return wrong_kind(slot, JsonKind::kArray);
  }
}

bool DemonstrationsJsonReader::end_object() {
  if (skip_depth_ > 0) {
    --skip_depth_;
    return true;
  }
  const Frame frame = frames_.back();
  frames_.pop_back();
  if (frame == Frame::kTrajectory) {
    if (!trajectory_keys_.has(Slot::kSteps)) return fail(here_trajectory() + ": missing \"steps\"");
    if (demos_.trajectories.back().steps.empty()) return fail(here_trajectory() + " has no steps");
  }
  return true;
}

bool DemonstrationsJsonReader::end_array() {
  if (skip_depth_ > 0) {
    --skip_depth_;
    return true;
  }
  const Frame frame = frames_.back();
  frames_.pop_back();
  if (frame == Frame::kStep) {
    if (step_entries_ != 2) {
      return fail(here_step() + ": a step is [state, action], but this one has " +
                  std::to_string(step_entries_) + (step_entries_ == 1 ? " entry" : " entries"));
    }
    demos_.trajectories.back().steps.push_back(step_);
  } else if (frame == Frame::kTrajectories && demos_.trajectories.empty()) {
    return fail("\"trajectories\" is empty; at least one trajectory is needed");
  }
  return true;
}

bool DemonstrationsJsonReader::parse_error(std::size_t position, const std::string& last_token,
                                           const nlohmann::detail::exception& ex) {
  if (!error_.empty()) return false;
  if (ex.id == 406) {  // a number too large for a double (1e999)
    JsonNumber n;
    n.type = JsonNumber::Type::kFloat;
    n.text = last_token;
    if (!number(n)) return false;
    return fail("the number " + last_token.substr(0, 40) + " at byte " + std::to_string(position) +
                " is too large to read");
  }
  // Formatted in finish(), which knows where the input ends.
  syntax_error_position_ = position;
  syntax_error_what_ = ex.what();
  error_ = source_ + ": not valid JSON";
  return false;
}

Result<Demonstrations> DemonstrationsJsonReader::finish(bool parsed, uint64_t input_bytes,
                                                        uint64_t skipped_bytes) {
  if (syntax_error_position_ > 0) {
    return Error{json_syntax_error(source_, syntax_error_position_ + skipped_bytes,
                                   syntax_error_what_, input_bytes)};
  }
  if (!parsed || !error_.empty()) {
    if (error_.empty()) error_ = source_ + ": the JSON parser stopped without saying why";
    return Error{error_};
  }
  if (!top_keys_.has(Slot::kFormat)) {
    return Error{source_ + ": missing \"format\" (expected \"format\": \"" +
                 std::string(kDemonstrationsFormat) + "\")"};
  }
  if (!top_keys_.has(Slot::kTrajectories)) {
    return Error{source_ + ": missing \"trajectories\" (an array of {\"steps\": [...]})"};
  }
  return std::move(demos_);
}

template <typename Parse>
Result<Demonstrations> read_guarded(const std::string& source, Parse parse) {
  try {
    return parse();
  } catch (const std::bad_alloc&) {
    return Error{source + ": not enough memory to hold the demonstrations"};
  }
}

void write_demonstrations(const Demonstrations& demos, JsonTextWriter& out) {
  out.put("{\"format\": \"");
  out.put(kDemonstrationsFormat);
  out.put("\",\n \"trajectories\": [\n");
  for (size_t t = 0; t < demos.trajectories.size(); ++t) {
    out.put("  {\"steps\": [");
    const std::vector<Step>& steps = demos.trajectories[t].steps;
    for (size_t i = 0; i < steps.size(); ++i) {
      out.put(i > 0 ? ", [" : "[");
      out.put_unsigned(steps[i].state);
      out.put(", ");
      out.put_signed(steps[i].action);
      out.put(']');
    }
    out.put(t + 1 < demos.trajectories.size() ? "]},\n" : "]}\n");
  }
  out.put(" ]}\n");
}

}  // namespace

Result<Demonstrations> load_demonstrations_json(const std::string& path) {
  return read_guarded(path, [&]() -> Result<Demonstrations> {
    JsonFileInput input;
    if (Status opened = input.open(path); !opened) return Error{opened.error()};
    DemonstrationsJsonReader reader(path);
    const bool parsed = nlohmann::json::sax_parse(input.begin(), input.end(), &reader);
    if (input.failed()) return Error{input.error()};  // the parser saw a cut-off file
    return reader.finish(parsed, input.bytes_read(), input.skipped_bytes());
  });
}

Result<Demonstrations> parse_demonstrations_json(std::string_view text,
                                                 const std::string& source_name) {
  return read_guarded(source_name, [&]() -> Result<Demonstrations> {
    if (Status size = check_text_size(text, source_name); !size) return Error{size.error()};
    DemonstrationsJsonReader reader(source_name);
    const bool parsed = nlohmann::json::sax_parse(text.begin(), text.end(), &reader);
    return reader.finish(parsed, text.size());
  });
}

std::string demonstrations_to_json(const Demonstrations& demos) {
  JsonTextWriter out;
  write_demonstrations(demos, out);
  return out.take_text();
}

Status save_demonstrations_json(const Demonstrations& demos, const std::string& path) {
  if (demos.trajectories.empty()) {
    return Error{path + ": there are no trajectories; the format needs at least one"};
  }
  for (size_t t = 0; t < demos.trajectories.size(); ++t) {
    const std::vector<Step>& steps = demos.trajectories[t].steps;
    if (steps.empty()) return Error{path + ": trajectory " + std::to_string(t) + " has no steps"};
    for (size_t i = 0; i < steps.size(); ++i) {
      if (steps[i].action < 0) {
        return Error{path + ": trajectory " + std::to_string(t) + ", step " + std::to_string(i) +
                     ": the action is " + std::to_string(steps[i].action) + ", which is negative"};
      }
    }
  }
  JsonTextWriter out;
  if (Status opened = out.open(path); !opened) return opened;
  write_demonstrations(demos, out);
  return out.close();
}

Status validate_demonstrations(const Demonstrations& demos, const Mdp& mdp,
                               const std::string& source_name) {
  if (demos.trajectories.empty()) return Error{source_name + ": there are no trajectories"};
  const int64_t n = mdp.num_states();
  for (size_t t = 0; t < demos.trajectories.size(); ++t) {
    const std::vector<Step>& steps = demos.trajectories[t].steps;
    const std::string trajectory = source_name + ": trajectory " + std::to_string(t);
    if (steps.empty()) return Error{trajectory + " has no steps"};
    for (size_t i = 0; i < steps.size(); ++i) {
      const Step& step = steps[i];
      const std::string at = trajectory + ", step " + std::to_string(i) + ": ";
      if (step.state >= n) {
        return Error{at + "state " + std::to_string(step.state) + " does not exist (the MDP has " +
                     std::to_string(n) + " states)"};
      }
      const int actions = mdp.num_actions(step.state);
      if (step.action < 0 || step.action >= actions) {
        return Error{at + "action " + std::to_string(step.action) + " does not exist in state " +
                     std::to_string(step.state) + " (it has " + std::to_string(actions) +
                     (actions == 1 ? " action)" : " actions)")};
      }
      if (i > 0) {
        const Step& prev = steps[i - 1];
        const StateId expected = mdp.next(mdp.first_edge(prev.state) + prev.action);
        if (step.state != expected) {
          return Error{at + "state " + std::to_string(step.state) + " does not follow from step " +
                       std::to_string(i - 1) + " (state " + std::to_string(prev.state) +
                       ", action " + std::to_string(prev.action) + " leads to state " +
                       std::to_string(expected) + ")"};
        }
      }
    }
  }
  return {};
}

}  // namespace styleirl
