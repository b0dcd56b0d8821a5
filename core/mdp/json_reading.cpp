#include "core/mdp/json_reading.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>

namespace styleirl {

namespace {

constexpr size_t kChunkBytes = size_t{1} << 20;

std::string errno_text(int err) { return std::strerror(err); }

// Length of the valid UTF-8 sequence starting at s[i], or 0 if there is none.
size_t utf8_sequence_length(std::string_view s, size_t i) {
  const auto byte = [&](size_t j) { return static_cast<unsigned char>(s[j]); };
  const unsigned char b = byte(i);
  size_t n = 0;
  if (b >= 0xC2 && b <= 0xDF) {
    n = 2;
  } else if (b >= 0xE0 && b <= 0xEF) {
    n = 3;
  } else if (b >= 0xF0 && b <= 0xF4) {
    n = 4;
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  for (size_t j = 1; j < n; ++j) {
    if ((byte(i + j) & 0xC0) != 0x80) return 0;
  }
  const unsigned char b1 = byte(i + 1);
  if (b == 0xE0 && b1 < 0xA0) return 0;  // overlong
  if (b == 0xED && b1 > 0x9F) return 0;  // surrogates
  if (b == 0xF0 && b1 < 0x90) return 0;  // overlong
  if (b == 0xF4 && b1 > 0x8F) return 0;  // beyond U+10FFFF
  return n;
}

std::string size_limit_message(const std::string& source) {
  return source + ": the file is larger than " + std::to_string(kMaxInterchangeBytes >> 30) +
         " GiB, the most this version reads";
}

}  // namespace

// ---- JsonFileInput ----------------------------------------------------------------------------

JsonFileInput::~JsonFileInput() {
  if (file_ != nullptr) std::fclose(file_);
}

Status JsonFileInput::open(const std::string& path) {
  assert(file_ == nullptr && "open() a JsonFileInput once");
  path_ = path;
  file_ = std::fopen(path.c_str(), "rb");
  if (file_ == nullptr) {
    return Error{path + ": cannot open for reading: " + errno_text(errno)};
  }
  struct stat info {};
  if (fstat(fileno(file_), &info) != 0) {
    return Error{path + ": cannot read the file's size: " + errno_text(errno)};
  }
  if (S_ISDIR(info.st_mode)) return Error{path + ": is a directory, not a file"};
  if (S_ISREG(info.st_mode)) {
    if (info.st_size == 0) return Error{path + ": the file is empty"};
    if (static_cast<uint64_t>(info.st_size) > kMaxInterchangeBytes) {
      return Error{path + ": the file is " + std::to_string(info.st_size) +
                   " bytes, larger than the limit of " +
                   std::to_string(kMaxInterchangeBytes >> 30) + " GiB"};
    }
  }
  buffer_.resize(kChunkBytes);
  return {};
}

JsonFileInput::Iterator JsonFileInput::begin() { return Iterator(this); }
JsonFileInput::Iterator JsonFileInput::end() { return Iterator(); }

bool JsonFileInput::at_end() {
  if (pos_ < len_) return false;
  return !refill();
}

bool JsonFileInput::refill() {
  if (eof_ || file_ == nullptr) return false;
  pos_ = 0;
  len_ = std::fread(buffer_.data(), 1, buffer_.size(), file_);
  total_ += len_;
  if (len_ < buffer_.size()) {
    eof_ = true;
    if (std::ferror(file_)) {
      error_ = path_ + ": cannot read the file: " + errno_text(errno);
      len_ = 0;
    }
  }
  if (eof_ && total_ == 0 && error_.empty()) error_ = path_ + ": the file is empty";  // a stream
  if (total_ > kMaxInterchangeBytes) {  // a stream that was not measured up front
    error_ = size_limit_message(path_);
    eof_ = true;
    len_ = 0;
  }
  return len_ > 0;
}

void JsonFileInput::track(char c) {
  if (!in_string_) {
    if (c == '"') {
      in_string_ = true;
      string_bytes_ = 0;
    } else if (c == '[' || c == '{') {
      if (++depth_ > kMaxJsonNesting) {
        error_ = path_ + ": values nest deeper than " + std::to_string(kMaxJsonNesting) +
                 " levels (at byte " + std::to_string(total_ - len_ + pos_) + ")";
        eof_ = true;
        pos_ = len_ = 0;
      }
    } else if (depth_ > 0) {  // ']' or '}'
      --depth_;
    }
    return;
  }
  ++string_bytes_;
  if (escape_ > 0) {
    if (escape_ == 5) {  // the byte after the backslash
      escape_ = c == 'u' ? 4 : 0;
      escape_code_ = 0;
      return;
    }
    const int digit = std::isdigit(static_cast<unsigned char>(c)) ? c - '0' : (c | 0x20) - 'a' + 10;
    escape_code_ = escape_code_ << 4 | static_cast<uint32_t>(digit & 15);
    if (--escape_ > 0 || (escape_code_ >= 0xD800 && escape_code_ <= 0xDBFF)) return;
  } else if (c == '\\') {
    escape_ = 5;
    return;
  } else if (c == '"') {
    in_string_ = false;
    return;
  }
  // Cut only between characters: not inside an escape, a surrogate pair or a UTF-8 sequence.
  if (string_bytes_ >= kMaxJsonStringBytes && pos_ < len_ &&
      (static_cast<unsigned char>(buffer_[pos_]) & 0xC0) != 0x80) {
    skip_rest_of_string();
  }
}

// Skips to the string's closing quote, which the parser then reads; stops early at a control
// character (left for the parser to report) or the end of the input.
void JsonFileInput::skip_rest_of_string() {
  bool escaped = false;
  while (pos_ < len_ || refill()) {
    const char c = buffer_[pos_];
    if (!escaped && (c == '"' || static_cast<unsigned char>(c) < 0x20)) return;
    escaped = !escaped && c == '\\';
    ++pos_;
    ++skipped_;
  }
}

// ---- value kinds and numbers ------------------------------------------------------------------

const char* json_kind_name(JsonKind kind) {
  switch (kind) {
    case JsonKind::kNull:
      return "null";
    case JsonKind::kBoolean:
      return "true or false";
    case JsonKind::kNumber:
      return "a number";
    case JsonKind::kString:
      return "a string";
    case JsonKind::kArray:
      return "an array";
    case JsonKind::kObject:
      return "an object";
  }
  return "a value";
}

double JsonNumber::as_double() const {
  switch (type) {
    case Type::kSigned:
      return static_cast<double>(i);
    case Type::kUnsigned:
      return static_cast<double>(u);
    case Type::kFloat:
      return d;
  }
  return d;
}

bool JsonNumber::as_index(uint64_t* out) const {
  if (type == Type::kUnsigned) {
    *out = u;
    return true;
  }
  if (type == Type::kSigned && i >= 0) {
    *out = static_cast<uint64_t>(i);
    return true;
  }
  return false;
}

std::string JsonNumber::to_string() const {
  switch (type) {
    case Type::kSigned:
      return std::to_string(i);
    case Type::kUnsigned:
      return std::to_string(u);
    case Type::kFloat:
      return std::string(text.substr(0, 40));
  }
  return {};
}

// ---- messages ---------------------------------------------------------------------------------

namespace {

// s with control characters and bytes that are not valid UTF-8 escaped as \xNN (and, when
// escape_quotes, '"' and backslash escaped with a backslash), cut after about max_chars with "...".
std::string printable_text(std::string_view s, size_t max_chars, bool escape_quotes) {
  std::string out;
  size_t i = 0;
  while (i < s.size()) {
    if (out.size() >= max_chars) {
      out += "...";
      break;
    }
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (escape_quotes && (c == '"' || c == '\\')) {
      out += '\\';
      out += static_cast<char>(c);
      ++i;
    } else if (c >= 0x20 && c < 0x7F) {
      out += static_cast<char>(c);
      ++i;
    } else if (size_t n = c >= 0x80 ? utf8_sequence_length(s, i) : 0; n > 0) {
      out.append(s.substr(i, n));
      i += n;
    } else {
      static const char kHex[] = "0123456789abcdef";
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
      ++i;
    }
  }
  return out;
}

}  // namespace

bool is_valid_utf8(std::string_view s) {
  size_t i = 0;
  while (i < s.size()) {
    if (static_cast<unsigned char>(s[i]) < 0x80) {
      ++i;
    } else if (size_t n = utf8_sequence_length(s, i); n > 0) {
      i += n;
    } else {
      return false;
    }
  }
  return true;
}

std::string quote_for_message(std::string_view s, size_t max_chars) {
  std::string out(1, '"');  // (not "\"" + ...: GCC 12 warns falsely on that at -O3)
  out += printable_text(s, max_chars, true);
  out += '"';
  return out;
}

std::string json_syntax_error(const std::string& source, size_t position, std::string_view what,
                              uint64_t input_bytes) {
  // nlohmann's text is "[json.exception.parse_error.101] parse error at line L, column C: DETAIL".
  if (size_t bracket = what.find("] "); bracket != std::string_view::npos) {
    what.remove_prefix(bracket + 2);
  }
  std::string line_column;
  constexpr std::string_view kAt = "parse error at ";
  if (what.substr(0, kAt.size()) == kAt) {
    if (size_t colon = what.find(": "); colon != std::string_view::npos) {
      line_column = " (" + std::string(what.substr(kAt.size(), colon - kAt.size())) + ")";
      what.remove_prefix(colon + 2);
    }
  }
  // The detail quotes the last token read, which may be long or hold raw bytes: keep the
  // message one short printable line.
  const std::string where = position > input_bytes
                                ? ": it ends early, after byte " + std::to_string(input_bytes)
                                : " at byte " + std::to_string(position);
  return source + ": not valid JSON" + where + line_column + ": " +
         printable_text(what, 160, false);
}

Status check_text_size(std::string_view text, const std::string& source) {
  if (text.empty()) return Error{source + ": the file is empty"};
  if (text.size() > kMaxInterchangeBytes) return Error{size_limit_message(source)};
  return {};
}

}  // namespace styleirl
