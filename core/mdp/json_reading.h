#pragma once
// What the streaming readers of the interchange formats (mdp_json, demonstrations_json) share:
// the size limit, a chunked file input that nlohmann::json's SAX parser reads through an
// iterator pair, and the pieces of their error messages. Internal to core: nothing here is part
// of the formats' public API.

#include <cstdint>
#include <cstdio>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

#include "core/util/result.h"

namespace styleirl {

// The largest interchange file (or text) the readers accept: 8 GiB. Regular files are measured
// before any byte is read; pipes and other streams are cut off when they pass the limit.
inline constexpr uint64_t kMaxInterchangeBytes = uint64_t{8} << 30;

// Past these, a file's JSON is cut short as it is read (JsonFileInput): a string's bytes after
// its first kMaxJsonStringBytes are skipped unread by the parser (the string it sees holds only
// those first bytes), and nesting deeper than kMaxJsonNesting ends the input with an error.
// Memory for ignored values is then constant, whatever the file holds.
inline constexpr uint64_t kMaxJsonStringBytes = uint64_t{1} << 20;
inline constexpr uint64_t kMaxJsonNesting = 1'000'000;

// A file read in 1 MiB chunks, for nlohmann::json::sax_parse(begin(), end(), handler).
// Only one chunk is held at a time, so a multi-gigabyte file costs 1 MiB of buffer. Strings
// and nesting are bounded as above: a reader must refuse any string it keeps that reaches
// kMaxJsonStringBytes, since that string may have been cut.
class JsonFileInput {
 public:
  class Iterator;

  JsonFileInput() = default;
  JsonFileInput(const JsonFileInput&) = delete;
  JsonFileInput& operator=(const JsonFileInput&) = delete;
  ~JsonFileInput();

  // Opens path. Fails, with a message starting "PATH: ", when the file cannot be opened
  // ("cannot open for reading: No such file or directory"), is a directory, is empty
  // ("the file is empty") or is larger than kMaxInterchangeBytes.
  Status open(const std::string& path);

  Iterator begin();
  Iterator end();

  // After parsing: the read error or size overflow that ended the input early, if any. The
  // parser then saw a truncated input, so this message replaces whatever the parser said.
  bool failed() const { return !error_.empty(); }
  const std::string& error() const { return error_; }
  uint64_t bytes_read() const { return total_; }
  // Bytes of long strings the parser did not see: add to its positions to get the file's.
  uint64_t skipped_bytes() const { return skipped_; }

 private:
  bool at_end();  // refills the buffer when it is used up; true at the end of the input
  bool refill();
  // Moves past the byte just read, tracking strings and nesting (see kMaxJsonStringBytes).
  void advance() {
    const char c = buffer_[pos_++];
    if (in_string_ || c == '"' || c == '[' || c == '{' || c == ']' || c == '}') track(c);
  }
  void track(char c);
  void skip_rest_of_string();

  std::FILE* file_ = nullptr;
  std::string path_;
  std::vector<char> buffer_;
  size_t pos_ = 0;
  size_t len_ = 0;
  uint64_t total_ = 0;
  bool eof_ = false;
  std::string error_;
  // The lexical state of what the parser has read.
  bool in_string_ = false;
  int escape_ = 0;            // bytes of a backslash escape still to come (4 hex digits of \u)
  uint32_t escape_code_ = 0;  // the \u escape's value so far
  uint64_t string_bytes_ = 0;
  uint64_t depth_ = 0;
  uint64_t skipped_ = 0;
};

// An input iterator over a JsonFileInput; a default-constructed one is the end.
class JsonFileInput::Iterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  Iterator() = default;
  explicit Iterator(JsonFileInput* in) : in_(in) {}

  reference operator*() const { return in_->buffer_[in_->pos_]; }
  Iterator& operator++() {
    in_->advance();
    return *this;
  }
  Iterator operator++(int) {
    Iterator old = *this;
    ++*this;
    return old;
  }
  // Two iterators are equal when both are at the end (the only comparison a parser needs).
  bool operator==(const Iterator& other) const { return done() == other.done(); }

 private:
  bool done() const { return in_ == nullptr || in_->at_end(); }
  JsonFileInput* in_ = nullptr;
};

// The kinds of JSON value, for "expected X, found Y" messages.
enum class JsonKind { kNull, kBoolean, kNumber, kString, kArray, kObject };
// "null", "true or false", "a number", "a string", "an array", "an object".
const char* json_kind_name(JsonKind kind);

// A JSON number as the SAX parser reports it: a signed or unsigned integer, or a number with a
// fraction or exponent (kept with its text, so messages quote what the file says).
struct JsonNumber {
  enum class Type { kSigned, kUnsigned, kFloat };
  Type type = Type::kUnsigned;
  int64_t i = 0;
  uint64_t u = 0;
  double d = 0.0;
  std::string_view text;  // kFloat only

  double as_double() const;
  // The value when it is a non-negative integer written without fraction or exponent.
  bool as_index(uint64_t* out) const;
  // The number as the file wrote it (for integers, in decimal).
  std::string to_string() const;
};

// True when s is well-formed UTF-8, which JSON strings must be.
bool is_valid_utf8(std::string_view s);

// s quoted for a message: in double quotes, control characters and bytes >= 0x80 that do not
// form valid UTF-8 escaped, cut at max_chars with "..." (so one message stays one short line).
std::string quote_for_message(std::string_view s, size_t max_chars = 60);

// "SOURCE: not valid JSON at byte N (line L, column C): WHAT", from the parser's position
// (1-based, the byte at which it gave up) and its exception text; when the parser gave up at
// the end of the input (position past input_bytes), "SOURCE: not valid JSON: it ends early,
// after byte N (line L, column C): WHAT".
std::string json_syntax_error(const std::string& source, size_t position, std::string_view what,
                              uint64_t input_bytes);

// The standard "SOURCE: the text is larger than 8 GiB" style checks for in-memory text.
Status check_text_size(std::string_view text, const std::string& source);

}  // namespace styleirl
