#include "core/mdp/mdp_json.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cfloat>
#include <cmath>
#include <limits>
#include <new>
#include <optional>
#include <set>
#include <unordered_map>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/mdp/json_reading.h"
#include "core/mdp/json_sax_values.h"
#include "core/mdp/json_writing.h"
#include "core/mdp/mdp_json_fast.h"

namespace styleirl {

namespace {

constexpr size_t kMaxFeatures = 4096;                                 // as MdpBuilder
constexpr uint64_t kMaxStates = std::numeric_limits<StateId>::max();  // StateId indexes them
constexpr uint64_t kMaxStateIndex = kMaxStates - 1;
constexpr int64_t kMaxActionsPerState = std::numeric_limits<int32_t>::max();  // action indices

// MdpJsonReader: the SAX handler that turns the event stream of an MDP file into an Mdp.
//
// It keeps a stack of the containers it is inside (at most six deep: top object, "states",
// a state, "actions", an action, "phi"); any value under a key it does not know is skipped by
// counting nesting depth, whatever its size. Keys may come in any order. One action's "next"
// and "phi" are held until the action's object closes, then go to the MdpBuilder; the number
// of features K comes from "feature_names" or, if "states" comes first, from the first "phi"
// (the builder then starts with placeholder names, replaced at the end).
//
// Every handler returns false after recording the first problem in error_, which stops the
// parser. Cross-references that need the whole file ("next" and start states against the state
// count, required keys) are checked in finish().
class MdpJsonReader final : public JsonSaxValues<MdpJsonReader> {
 public:
  explicit MdpJsonReader(const std::string& source) : source_(source) {}

  // The MDP, or the first problem found. parsed is what sax_parse returned; input_bytes is
  // how long the input was.
  Result<Mdp> finish(bool parsed, uint64_t input_bytes, uint64_t skipped_bytes = 0);

  bool string(string_t& s) override;
  bool start_object(std::size_t) override;
  bool key(string_t& k) override;
  bool end_object() override;
  bool start_array(std::size_t) override;
  bool end_array() override;
  bool parse_error(std::size_t position, const std::string& last_token,
                   const nlohmann::detail::exception& ex) override;

 private:
  enum class Frame { kTop, kFeatureNames, kStartStates, kStates, kState, kActions, kAction, kPhi };
  // What the next value is. In objects it comes from the key just read; in arrays, from the
  // array. Also used as the bit that marks a key as seen.
  enum class Slot {
    kDocument,
    kFormat,
    kGamma,
    kFeatureNames,
    kFeatureName,
    kStartStates,
    kStartState,
    kStates,
    kState,
    kActions,
    kAction,
    kNext,
    kPhi,
    kPhiValue,
    kIgnored,
  };
  // The keys of one object seen so far: known ones as bits, others by name.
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
  friend class JsonSaxValues<MdpJsonReader>;  // calls scalar() and number()
  bool scalar(JsonKind kind);
  bool number(const JsonNumber& n);
  bool fail(std::string message);  // records "SOURCE: message", returns false
  bool wrong_kind(Slot slot, JsonKind found);
  std::string location(Slot slot) const;  // "state 3, action 1: \"next\"" etc.
  std::string here_state() const { return "state " + std::to_string(states_read_ - 1); }
  std::string here_action() const {
    return here_state() + ", action " + std::to_string(actions_in_state_ - 1);
  }

  bool begin_state();
  bool begin_action();
  bool end_phi();
  bool end_action();
  bool end_state();
  bool end_feature_names();

  const std::string& source_;
  std::string error_;
  size_t syntax_error_position_ = 0;  // > 0 after a JSON syntax error
  std::string syntax_error_what_;
  std::vector<Frame> frames_;
  Slot key_slot_ = Slot::kIgnored;  // the slot named by the last key
  uint64_t skip_depth_ = 0;         // > 0 while inside an ignored value

  SeenKeys top_keys_, state_keys_, action_keys_;

  // Top-level values.
  double gamma_ = 0.0;
  std::vector<std::string> names_;
  std::unordered_map<std::string, size_t> name_index_;  // for the duplicate check
  std::vector<StateId> starts_;                         // each <= kMaxStateIndex

  // The number of features, once known, and where it came from.
  size_t k_ = 0;
  bool k_from_names_ = false;
  std::optional<MdpBuilder> builder_;
  bool builder_has_placeholder_names_ = false;

  // Progress through "states".
  uint64_t states_read_ = 0;      // states begun so far; the current one is states_read_ - 1
  int64_t actions_in_state_ = 0;  // actions begun in the current state
  bool state_added_ = false;      // the current state is in the builder (on its first action)
  int64_t next_ = 0;              // the current action's "next"
  std::vector<float> phi_;        // the current action's "phi" (the first k_ numbers)
  uint64_t phi_count_ = 0;        // numbers in the current "phi"

  // The largest "next", and the first action that has it (checked against the state count).
  int64_t max_next_ = -1;
  uint64_t max_next_state_ = 0;
  int64_t max_next_action_ = 0;
};

bool MdpJsonReader::fail(std::string message) {
  if (error_.empty()) error_ = source_ + ": " + message;
  return false;
}

MdpJsonReader::Slot MdpJsonReader::next_slot() const {
  if (frames_.empty()) return Slot::kDocument;
  switch (frames_.back()) {
    case Frame::kTop:
    case Frame::kState:
    case Frame::kAction:
      return key_slot_;
    case Frame::kFeatureNames:
      return Slot::kFeatureName;
    case Frame::kStartStates:
      return Slot::kStartState;
    case Frame::kStates:
      return Slot::kState;
    case Frame::kActions:
      return Slot::kAction;
    case Frame::kPhi:
      return Slot::kPhiValue;
  }
  return Slot::kIgnored;
}

std::string MdpJsonReader::location(Slot slot) const {
  switch (slot) {
    case Slot::kDocument:
      return "the top level";
    case Slot::kFormat:
      return "\"format\"";
    case Slot::kGamma:
      return "\"gamma\"";
    case Slot::kFeatureNames:
      return "\"feature_names\"";
    case Slot::kFeatureName:
      return "\"feature_names\"[" + std::to_string(names_.size()) + "]";
    case Slot::kStartStates:
      return "\"start_states\"";
    case Slot::kStartState:
      return "\"start_states\"[" + std::to_string(starts_.size()) + "]";
    case Slot::kStates:
      return "\"states\"";
    case Slot::kState:
      return "state " + std::to_string(states_read_);
    case Slot::kActions:
      return here_state() + ": \"actions\"";
    case Slot::kAction:
      return here_state() + ", action " + std::to_string(actions_in_state_);
    case Slot::kNext:
      return here_action() + ": \"next\"";
    case Slot::kPhi:
      return here_action() + ": \"phi\"";
    case Slot::kPhiValue:
      return here_action() + ": \"phi\"[" + std::to_string(phi_count_) + "]";
    case Slot::kIgnored:
      break;
  }
  return "a value";
}

bool MdpJsonReader::wrong_kind(Slot slot, JsonKind found) {
  const char* expected = "";
  switch (slot) {
    case Slot::kDocument:
    case Slot::kState:
    case Slot::kAction:
      expected = "an object";
      break;
    case Slot::kFormat:
      expected = "the string \"styleirl-mdp/1\"";
      break;
    case Slot::kGamma:
      expected = "a number in (0, 1)";
      break;
    case Slot::kFeatureNames:
      expected = "an array of strings";
      break;
    case Slot::kFeatureName:
      expected = "a string";
      break;
    case Slot::kStartStates:
      expected = "an array of state indices";
      break;
    case Slot::kStartState:
    case Slot::kNext:
      expected = "a state index (a non-negative integer)";
      break;
    case Slot::kStates:
    case Slot::kActions:
      expected = "an array of objects";
      break;
    case Slot::kPhi:
      expected = "an array of numbers";
      break;
    case Slot::kPhiValue:
      expected = "a number";
      break;
    case Slot::kIgnored:
      return true;
  }
  return fail(location(slot) + " must be " + expected + ", found " + json_kind_name(found));
}

bool MdpJsonReader::scalar(JsonKind kind) {
  if (skip_depth_ > 0) return true;
  return wrong_kind(next_slot(), kind);
}

bool MdpJsonReader::string(string_t& s) {
  if (skip_depth_ > 0) return true;
  const Slot slot = next_slot();
  if (slot == Slot::kFormat) {
    if (s != kMdpFormat) {
      return fail("\"format\" is " + quote_for_message(s) + ", expected \"" +
                  std::string(kMdpFormat) + "\"");
    }
    return true;
  }
  if (slot == Slot::kFeatureName) {
    if (names_.size() == kMaxFeatures) {
      return fail("\"feature_names\" has more than " + std::to_string(kMaxFeatures) +
                  " names, the most supported");
    }
    if (s.empty()) return fail(location(slot) + " is an empty string; names must not be empty");
    if (s.size() >= kMaxJsonStringBytes) {
      return fail(location(slot) + " is 1 MiB or longer; names must be shorter");
    }
    if (auto [it, added] = name_index_.emplace(s, names_.size()); !added) {
      return fail(location(slot) + " is " + quote_for_message(s) +
                  ", the same as \"feature_names\"[" + std::to_string(it->second) +
                  "]; names must be distinct");
    }
    names_.push_back(s);
    return true;
  }
  return wrong_kind(slot, JsonKind::kString);
}

bool MdpJsonReader::number(const JsonNumber& n) {
  if (skip_depth_ > 0) return true;
  const Slot slot = next_slot();
  switch (slot) {
    case Slot::kGamma: {
      const double g = n.as_double();
      if (!(g > 0.0 && g < 1.0)) {
        return fail("\"gamma\" is " + n.to_string() + ", expected a number in (0, 1)");
      }
      gamma_ = g;
      return true;
    }
    case Slot::kStartState:
    case Slot::kNext: {
      uint64_t index = 0;
      if (!n.as_index(&index)) {
        return fail(location(slot) + " is " + n.to_string() +
                    ", expected a state index (a non-negative integer)");
      }
      if (index > kMaxStateIndex) {
        return fail(location(slot) + " is " + n.to_string() +
                    ", larger than any state index can be (at most " +
                    std::to_string(kMaxStateIndex) + ")");
      }
      if (slot == Slot::kStartState) {
        starts_.push_back(static_cast<StateId>(index));
      } else {
        next_ = static_cast<int64_t>(index);
      }
      return true;
    }
    case Slot::kPhiValue: {
      // Finite as a float: below the midpoint between FLT_MAX and 2^128, where rounding to
      // float would give infinity. (3.4028235e38, the usual text of FLT_MAX, is just above
      // FLT_MAX and must be accepted.)
      constexpr double kFloatOverflow = (2.0 - 0x1p-24) * 0x1p127;
      const double v = n.as_double();
      if (!(std::fabs(v) < kFloatOverflow)) {
        return fail(location(slot) + " is " + n.to_string() +
                    ", outside the range of 32-bit floats (magnitude at most 3.4028235e38)");
      }
      const size_t capacity = k_ > 0 ? k_ : kMaxFeatures;
      if (phi_count_ < capacity) {
        phi_.push_back(static_cast<float>(v));
      } else if (k_ == 0) {
        return fail(location(Slot::kPhi) + " has more than " + std::to_string(kMaxFeatures) +
                    " numbers; at most " + std::to_string(kMaxFeatures) +
                    " features are supported");
      }
      ++phi_count_;  // past k_ only counted, for the message in end_phi()
      return true;
    }
    default:
      return wrong_kind(slot, JsonKind::kNumber);
  }
}

bool MdpJsonReader::key(string_t& k) {
  if (skip_depth_ > 0) return true;
  SeenKeys* seen = nullptr;
  Slot slot = Slot::kIgnored;
  const Frame frame = frames_.back();
  switch (frame) {
    case Frame::kTop:
      seen = &top_keys_;
      if (k == "format") {
        slot = Slot::kFormat;
      } else if (k == "gamma") {
        slot = Slot::kGamma;
      } else if (k == "feature_names") {
        slot = Slot::kFeatureNames;
      } else if (k == "start_states") {
        slot = Slot::kStartStates;
      } else if (k == "states") {
        slot = Slot::kStates;
      }
      break;
    case Frame::kState:
      seen = &state_keys_;
      if (k == "actions") slot = Slot::kActions;
      break;
    case Frame::kAction:
      seen = &action_keys_;
      if (k == "next") {
        slot = Slot::kNext;
      } else if (k == "phi") {
        slot = Slot::kPhi;
      }
      break;
    default:
      assert(false && "keys only come inside objects");
      return fail("internal error: a key outside an object");
  }
  const bool repeated = slot == Slot::kIgnored ? !seen->unknown.insert(k).second : seen->has(slot);
  if (repeated) {
    const std::string where = frame == Frame::kState    ? here_state() + ": "
                              : frame == Frame::kAction ? here_action() + ": "
                                                        : "";
    return fail(where + "the key " + quote_for_message(k) + " appears twice");
  }
  seen->known |= SeenKeys::bit(slot);
  key_slot_ = slot;
  return true;
}

bool MdpJsonReader::start_object(std::size_t) {
  if (skip_depth_ > 0) {
    ++skip_depth_;
    return true;
  }
  switch (const Slot slot = next_slot()) {
    case Slot::kDocument:
      frames_.push_back(Frame::kTop);
      return true;
    case Slot::kState:
      return begin_state();
    case Slot::kAction:
      return begin_action();
    case Slot::kIgnored:
      skip_depth_ = 1;
      return true;
    default:
      return wrong_kind(slot, JsonKind::kObject);
  }
}

bool MdpJsonReader::start_array(std::size_t) {
  if (skip_depth_ > 0) {
    ++skip_depth_;
    return true;
  }
  switch (const Slot slot = next_slot()) {
    case Slot::kFeatureNames:
      frames_.push_back(Frame::kFeatureNames);
      return true;
    case Slot::kStartStates:
      frames_.push_back(Frame::kStartStates);
      return true;
    case Slot::kStates:
      frames_.push_back(Frame::kStates);
      return true;
    case Slot::kActions:
      frames_.push_back(Frame::kActions);
      return true;
    case Slot::kPhi:
      phi_.clear();
      phi_count_ = 0;
      frames_.push_back(Frame::kPhi);
      return true;
    case Slot::kIgnored:
      skip_depth_ = 1;
      return true;
    default:
      return wrong_kind(slot, JsonKind::kArray);
  }
}

bool MdpJsonReader::end_object() {
  if (skip_depth_ > 0) {
    --skip_depth_;
    return true;
  }
  const Frame frame = frames_.back();
  frames_.pop_back();
  if (frame == Frame::kAction) return end_action();
  if (frame == Frame::kState) return end_state();
  return true;  // the top object: finish() checks it
}

bool MdpJsonReader::end_array() {
  if (skip_depth_ > 0) {
    --skip_depth_;
    return true;
  }
  const Frame frame = frames_.back();
  frames_.pop_back();
  switch (frame) {
    case Frame::kFeatureNames:
      return end_feature_names();
    case Frame::kStartStates:
      if (starts_.empty()) return fail("\"start_states\" is empty; at least one is needed");
      return true;
    case Frame::kStates:
      if (states_read_ == 0) return fail("\"states\" is empty; at least one state is needed");
      return true;
    case Frame::kPhi:
      return end_phi();
    default:
      return true;
  }
}

bool MdpJsonReader::begin_state() {
  if (states_read_ == kMaxStates) {
    return fail("the file has more than " + std::to_string(kMaxStates) +
                " states, the most supported");
  }
  ++states_read_;
  actions_in_state_ = 0;
  state_added_ = false;
  state_keys_.clear();
  frames_.push_back(Frame::kState);
  return true;
}

bool MdpJsonReader::begin_action() {
  if (actions_in_state_ == kMaxActionsPerState) {
    return fail(here_state() + " has more than " + std::to_string(kMaxActionsPerState) +
                " actions, the most supported");
  }
  ++actions_in_state_;
  action_keys_.clear();
  phi_.clear();
  phi_count_ = 0;
  frames_.push_back(Frame::kAction);
  return true;
}

bool MdpJsonReader::end_phi() {
  if (k_ != 0 && phi_count_ == k_) return true;
  const std::string where = here_action() + ": \"phi\"";
  if (k_ == 0) {
    if (phi_count_ == 0) return fail(where + " is empty; it needs one number per feature");
    k_ = phi_count_;  // the first "phi", before any "feature_names"
    return true;
  }
  const std::string has = " has " + std::to_string(phi_count_) + " numbers, ";
  if (k_from_names_) {
    return fail(where + has + "expected " + std::to_string(k_) + " (one per feature name)");
  }
  return fail(where + has + "but the first action's \"phi\" has " + std::to_string(k_) +
              " (every \"phi\" needs one number per feature)");
}

bool MdpJsonReader::end_action() {
  if (!action_keys_.has(Slot::kNext)) return fail(here_action() + ": missing \"next\"");
  if (!action_keys_.has(Slot::kPhi)) return fail(here_action() + ": missing \"phi\"");
  if (!builder_) {  // "states" came before "feature_names"
    builder_.emplace(static_cast<int>(k_));
    builder_has_placeholder_names_ = true;
  }
  if (!state_added_) {
    builder_->add_state();
    state_added_ = true;
  }
  builder_->add_action(next_, std::span<const float>(phi_.data(), k_));
  if (next_ > max_next_) {
    max_next_ = next_;
    max_next_state_ = states_read_ - 1;
    max_next_action_ = actions_in_state_ - 1;
  }
  return true;
}

bool MdpJsonReader::end_state() {
  if (!state_keys_.has(Slot::kActions)) return fail(here_state() + ": missing \"actions\"");
  if (actions_in_state_ == 0) return fail(here_state() + " has no actions");
  return true;
}

bool MdpJsonReader::end_feature_names() {
  if (names_.empty()) return fail("\"feature_names\" is empty; at least one feature is needed");
  name_index_.clear();
  if (k_ != 0 && names_.size() != k_) {  // "states" came first and set k_
    return fail("\"feature_names\" has " + std::to_string(names_.size()) +
                " names, but the actions' \"phi\" arrays have " + std::to_string(k_) + " numbers");
  }
  k_ = names_.size();
  k_from_names_ = true;
  if (!builder_) builder_.emplace(std::move(names_));
  return true;
}

bool MdpJsonReader::parse_error(std::size_t position, const std::string& last_token,
                                const nlohmann::detail::exception& ex) {
  if (!error_.empty()) return false;
  if (ex.id == 406) {
    // A number too large for a double (1e999). Report it where it stands, like any other
    // out-of-range number.
    JsonNumber n;
    n.type = JsonNumber::Type::kFloat;
    n.d = last_token.starts_with('-') ? -HUGE_VAL : HUGE_VAL;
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

// The MDP with its placeholder feature names replaced (a file with "states" before
// "feature_names"). Copies the arrays once.
Result<Mdp> rename_features(const Mdp& mdp, std::vector<std::string> names) {
  MdpBuilder builder(std::move(names));
  builder.set_gamma(mdp.gamma());
  builder.reserve(mdp.num_states(), mdp.num_edges());
  for (int64_t s = 0; s < mdp.num_states(); ++s) {
    builder.add_state();
    const EdgeId first = mdp.first_edge(static_cast<StateId>(s));
    for (int a = 0; a < mdp.num_actions(static_cast<StateId>(s)); ++a) {
      builder.add_action(mdp.next(first + a), mdp.phi(first + a));
    }
  }
  for (StateId s : mdp.start_states()) builder.add_start_state(s);
  return builder.build();
}

Result<Mdp> MdpJsonReader::finish(bool parsed, uint64_t input_bytes, uint64_t skipped_bytes) {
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
                 std::string(kMdpFormat) + "\")"};
  }
  if (!top_keys_.has(Slot::kGamma)) {
    return Error{source_ + ": missing \"gamma\" (the discount factor, a number in (0, 1))"};
  }
  if (!top_keys_.has(Slot::kFeatureNames)) {
    return Error{source_ + ": missing \"feature_names\" (one name per feature)"};
  }
  if (!top_keys_.has(Slot::kStartStates)) {
    return Error{source_ + ": missing \"start_states\" (an array of state indices)"};
  }
  if (!top_keys_.has(Slot::kStates)) return Error{source_ + ": missing \"states\""};
  const auto n = static_cast<int64_t>(states_read_);
  if (max_next_ >= n) {
    return Error{source_ + ": state " + std::to_string(max_next_state_) + ", action " +
                 std::to_string(max_next_action_) + ": \"next\" is " + std::to_string(max_next_) +
                 ", but the file has " + std::to_string(n) + " states"};
  }
  for (size_t i = 0; i < starts_.size(); ++i) {
    if (starts_[i] >= n) {
      return Error{source_ + ": \"start_states\"[" + std::to_string(i) + "] is " +
                   std::to_string(starts_[i]) + ", but the file has " + std::to_string(n) +
                   " states"};
    }
  }
  builder_->set_gamma(gamma_);
  for (StateId s : starts_) builder_->add_start_state(s);
  starts_ = {};
  Result<Mdp> mdp = builder_->build();
  builder_.reset();
  if (mdp.ok() && builder_has_placeholder_names_) {
    mdp = rename_features(*mdp, std::move(names_));
  }
  if (!mdp.ok()) return Error{source_ + ": " + mdp.error()};  // (the checks above cover all)
  return mdp;
}

template <typename Parse>
Result<Mdp> read_guarded(const std::string& source, Parse parse) {
  try {
    return parse();
  } catch (const std::bad_alloc&) {
    return Error{source + ": not enough memory to hold the MDP"};
  }
}

void write_mdp(const Mdp& mdp, JsonTextWriter& out) {
  out.put("{\"format\": \"");
  out.put(kMdpFormat);
  out.put("\",\n \"gamma\": ");
  out.put_double(mdp.gamma());
  out.put(",\n \"feature_names\": [");
  for (size_t k = 0; k < mdp.feature_names().size(); ++k) {
    if (k > 0) out.put(", ");
    out.put_string(mdp.feature_names()[k]);
  }
  out.put("],\n \"start_states\": [");
  for (size_t i = 0; i < mdp.start_states().size(); ++i) {
    if (i > 0) out.put(", ");
    out.put_unsigned(mdp.start_states()[i]);
  }
  out.put("],\n \"states\": [\n");
  for (int64_t s = 0; s < mdp.num_states(); ++s) {
    out.put("  {\"actions\": [");
    const EdgeId first = mdp.first_edge(static_cast<StateId>(s));
    for (int a = 0; a < mdp.num_actions(static_cast<StateId>(s)); ++a) {
      out.put(a > 0 ? ", {\"next\": " : "{\"next\": ");
      out.put_unsigned(mdp.next(first + a));
      out.put(", \"phi\": [");
      std::span<const float> phi = mdp.phi(first + a);
      for (size_t k = 0; k < phi.size(); ++k) {
        if (k > 0) out.put(", ");
        out.put_float(phi[k]);
      }
      out.put("]}");
    }
    out.put(s + 1 < mdp.num_states() ? "]},\n" : "]}\n");
  }
  out.put(" ]}\n");
}

// A regular file of 1 byte to kMaxInterchangeBytes mapped read-only, for the fast path; empty
// otherwise (the streaming reader then says what is wrong with the file).
class MappedText {
 public:
  explicit MappedText(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return;
    struct stat info {};
    if (fstat(fd, &info) == 0 && S_ISREG(info.st_mode) && info.st_size > 0 &&
        static_cast<uint64_t>(info.st_size) <= kMaxInterchangeBytes) {
      void* p = mmap(nullptr, static_cast<size_t>(info.st_size), PROT_READ, MAP_PRIVATE, fd, 0);
      if (p != MAP_FAILED) {
        madvise(p, static_cast<size_t>(info.st_size), MADV_SEQUENTIAL);
        data_ = static_cast<const char*>(p);
        size_ = static_cast<size_t>(info.st_size);
      }
    }
    ::close(fd);
  }
  ~MappedText() {
    if (data_) munmap(const_cast<char*>(data_), size_);
  }
  MappedText(const MappedText&) = delete;
  MappedText& operator=(const MappedText&) = delete;
  std::string_view text() const { return {data_, size_}; }

 private:
  const char* data_ = nullptr;
  size_t size_ = 0;
};

// The fast path; nullopt when it gives up, and when memory runs out (the streaming reader then
// says so, or finds the problem first).
std::optional<Mdp> read_fast(std::string_view text) {
  if (text.empty() || text.size() > kMaxInterchangeBytes) return std::nullopt;
  try {
    return parse_mdp_json_fast(text);
  } catch (const std::bad_alloc&) {
    return std::nullopt;
  }
}

}  // namespace

Result<Mdp> load_mdp_json(const std::string& path) {
  {
    const MappedText mapped(path);
    if (std::optional<Mdp> fast = read_fast(mapped.text())) return std::move(*fast);
  }
  return load_mdp_json_streaming(path);
}

Result<Mdp> load_mdp_json_streaming(const std::string& path) {
  return read_guarded(path, [&]() -> Result<Mdp> {
    JsonFileInput input;
    if (Status opened = input.open(path); !opened) return Error{opened.error()};
    MdpJsonReader reader(path);
    const bool parsed = nlohmann::json::sax_parse(input.begin(), input.end(), &reader);
    if (input.failed()) return Error{input.error()};  // the parser saw a cut-off file
    return reader.finish(parsed, input.bytes_read(), input.skipped_bytes());
  });
}

Result<Mdp> parse_mdp_json(std::string_view text, const std::string& source_name) {
  if (std::optional<Mdp> fast = read_fast(text)) return std::move(*fast);
  return parse_mdp_json_streaming(text, source_name);
}

Result<Mdp> parse_mdp_json_streaming(std::string_view text, const std::string& source_name) {
  return read_guarded(source_name, [&]() -> Result<Mdp> {
    if (Status size = check_text_size(text, source_name); !size) return Error{size.error()};
    MdpJsonReader reader(source_name);
    const bool parsed = nlohmann::json::sax_parse(text.begin(), text.end(), &reader);
    return reader.finish(parsed, text.size());
  });
}

std::string mdp_to_json(const Mdp& mdp) {
  JsonTextWriter out;
  write_mdp(mdp, out);
  return out.take_text();
}

Status save_mdp_json(const Mdp& mdp, const std::string& path) {
  // MdpBuilder guarantees names are non-empty and distinct; only their encoding is left.
  const std::vector<std::string>& names = mdp.feature_names();
  for (size_t k = 0; k < names.size(); ++k) {
    if (!is_valid_utf8(names[k])) {
      return Error{path + ": feature name " + std::to_string(k) + " is not valid UTF-8"};
    }
  }
  JsonTextWriter out;
  if (Status opened = out.open(path); !opened) return opened;
  write_mdp(mdp, out);
  return out.close();
}

}  // namespace styleirl
