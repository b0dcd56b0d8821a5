#include "core/mdp/mdp_json_fast.h"

#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <unordered_set>
#include <vector>

#include "core/mdp/json_reading.h"
#include "core/mdp/mdp_json.h"

namespace styleirl {

namespace {

// The streaming reader's limits (mdp_json.cpp), which the fast path must not exceed.
constexpr size_t kMaxFeatures = 4096;
constexpr uint64_t kMaxStates = std::numeric_limits<StateId>::max();
constexpr uint64_t kMaxStateIndex = kMaxStates - 1;
constexpr uint64_t kMaxActionsPerState = std::numeric_limits<int32_t>::max();
// Below the midpoint between FLT_MAX and 2^128, a double rounds to a finite float.
constexpr double kFloatOverflow = (2.0 - 0x1p-24) * 0x1p127;
// Integers of at most this many digits convert exactly as nlohmann::json converts them.
constexpr int kMaxIntegerDigits = 18;
// After this many states the arrays are reserved for the whole file, by the bytes so far.
constexpr uint64_t kStatesBeforeReserve = 256;

inline bool is_digit(char c) { return c >= '0' && c <= '9'; }

class FastReader {
 public:
  explicit FastReader(std::string_view text)
      : begin_(text.data()), p_(text.data()), end_(text.data() + text.size()) {}

  std::optional<Mdp> read();

 private:
  void ws() {
    const char* p = p_;
    while (p < end_ && (*p == ' ' || *p == '\n' || *p == '\r' || *p == '\t')) ++p;
    p_ = p;
  }
  bool lit(char c) {
    ws();
    if (p_ == end_ || *p_ != c) return false;
    ++p_;
    return true;
  }
  // `"name"` and a colon.
  bool key(std::string_view name) {
    ws();
    const size_t n = name.size();
    if (static_cast<size_t>(end_ - p_) < n + 2 || p_[0] != '"' ||
        std::memcmp(p_ + 1, name.data(), n) != 0 || p_[n + 1] != '"') {
      return false;
    }
    p_ += n + 2;
    return lit(':');
  }
  bool plain_string(std::string& out);
  bool index(uint64_t& out);
  bool number(double& out);

  bool header(double& gamma, std::vector<std::string>& names, std::vector<int64_t>& starts);
  bool names(std::vector<std::string>& out);
  bool starts(std::vector<int64_t>& out);
  bool states(size_t k);
  bool action(size_t k);
  void reserve_by_progress(size_t k);

  const char* begin_;
  const char* p_;
  const char* end_;
  LargeVector<uint64_t> offsets_{0};
  LargeVector<StateId> next_;
  LargeVector<float> phi_;
};

// A string of printable ASCII without escapes (anything else: the streaming reader decides).
bool FastReader::plain_string(std::string& out) {
  ws();
  if (p_ == end_ || *p_ != '"') return false;
  const char* s = ++p_;
  while (p_ < end_) {
    const auto c = static_cast<unsigned char>(*p_);
    if (c == '"') break;
    if (c < 0x20 || c >= 0x80 || c == '\\') return false;
    ++p_;
  }
  if (p_ == end_ || static_cast<uint64_t>(p_ - s) >= kMaxJsonStringBytes) return false;
  out.assign(s, p_);
  ++p_;
  return true;
}

// A non-negative integer without sign, fraction or exponent, at most kMaxStateIndex.
bool FastReader::index(uint64_t& out) {
  ws();
  const char* p = p_;
  const char* const s = p;
  uint64_t v = 0;
  while (p < end_ && is_digit(*p)) v = v * 10 + static_cast<uint64_t>(*p++ - '0');
  p_ = p;
  const ptrdiff_t digits = p - s;
  if (digits == 0 || digits > kMaxIntegerDigits || (*s == '0' && digits > 1)) return false;
  if (p < end_ && (*p == '.' || *p == 'e' || *p == 'E')) return false;
  if (v > kMaxStateIndex) return false;
  out = v;
  return true;
}

// Exact powers of ten as doubles (10^22 is the largest).
constexpr double kPowersOfTen[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                   1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                   1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

// A JSON number, valued as the streaming reader values it (JsonNumber::as_double): integer
// tokens as nlohmann::json converts its int64 or uint64 ("-0" is the integer 0), others as the
// correctly rounded double (strtod's, from_chars'). When the digits make an integer m <= 2^53
// and the power of ten p has |p| <= 22, m * 10^p or m / 10^-p is one correctly rounded IEEE
// operation on exact operands, the same double (Clinger's fast path); else from_chars.
bool FastReader::number(double& out) {
  ws();
  // Locals, not members: the compiler cannot tell that reading a char does not change p_.
  const char* p = p_;
  const char* const end = end_;
  const char* const s = p;
  const bool negative = p < end && *p == '-';
  if (negative) ++p;
  const char* const digits = p;
  uint64_t m = 0;
  int significant = 0;  // digits in m, after leading zeros
  auto digit = [&](char c) {
    if (m == 0 && c == '0') return;
    if (++significant <= 19) m = m * 10 + static_cast<uint64_t>(c - '0');
  };
  while (p < end && is_digit(*p)) digit(*p++);
  const ptrdiff_t n = p - digits;
  if (n == 0 || (*digits == '0' && n > 1)) return false;
  bool is_float = false;
  int power = 0;
  if (p < end && *p == '.') {
    is_float = true;
    const char* const f = ++p;
    while (p < end && is_digit(*p)) digit(*p++);
    if (p == f) return false;
    power = -static_cast<int>(p - f);
  }
  if (p < end && (*p == 'e' || *p == 'E')) {
    is_float = true;
    ++p;
    const bool minus = p < end && *p == '-';
    if (p < end && (*p == '+' || *p == '-')) ++p;
    const char* const e = p;
    int exponent = 0;
    while (p < end && is_digit(*p)) {
      if (exponent < 100000) exponent = exponent * 10 + (*p - '0');
      ++p;
    }
    if (p == e) return false;
    power += minus ? -exponent : exponent;
  }
  p_ = p;
  if (!is_float) {
    if (n > kMaxIntegerDigits) return false;
    out = negative ? static_cast<double>(-static_cast<int64_t>(m)) : static_cast<double>(m);
    return true;
  }
  if (significant <= 19 && m <= (uint64_t{1} << 53) && power >= -22 && power <= 22) {
    const double x = static_cast<double>(m);
    const double v = power < 0 ? x / kPowersOfTen[-power] : x * kPowersOfTen[power];
    out = negative ? -v : v;
    return true;
  }
  const std::from_chars_result r = std::from_chars(s, p, out);
  return r.ec == std::errc{} && r.ptr == p;
}

bool FastReader::names(std::vector<std::string>& out) {
  if (!key("feature_names") || !lit('[')) return false;
  std::unordered_set<std::string> seen;
  do {
    std::string name;
    if (!plain_string(name) || name.empty() || out.size() == kMaxFeatures) return false;
    if (!seen.insert(name).second) return false;
    out.push_back(std::move(name));
  } while (lit(','));
  return lit(']');
}

bool FastReader::starts(std::vector<int64_t>& out) {
  if (!key("start_states") || !lit('[')) return false;
  do {
    uint64_t s = 0;
    if (!index(s)) return false;
    out.push_back(static_cast<int64_t>(s));
  } while (lit(','));
  return lit(']');
}

bool FastReader::header(double& gamma, std::vector<std::string>& names_out,
                        std::vector<int64_t>& starts_out) {
  std::string format;
  if (!lit('{') || !key("format") || !plain_string(format) || format != kMdpFormat) return false;
  if (!lit(',') || !key("gamma") || !number(gamma) || !(gamma > 0.0 && gamma < 1.0)) return false;
  if (!lit(',') || !names(names_out)) return false;
  if (!lit(',') || !starts(starts_out)) return false;
  return lit(',') && key("states");
}

// {"next": I, "phi": [K numbers]}, appended to the arrays.
bool FastReader::action(size_t k) {
  uint64_t next = 0;
  if (!lit('{') || !key("next") || !index(next) || !lit(',') || !key("phi") || !lit('[')) {
    return false;
  }
  next_.push_back(static_cast<StateId>(next));
  for (size_t i = 0; i < k; ++i) {
    double v = 0;
    if ((i > 0 && !lit(',')) || !number(v) || !(std::fabs(v) < kFloatOverflow)) return false;
    phi_.push_back(static_cast<float>(v));
  }
  return lit(']') && lit('}');
}

void FastReader::reserve_by_progress(size_t k) {
  const double scale = static_cast<double>(end_ - begin_) / static_cast<double>(p_ - begin_);
  const auto edges = static_cast<size_t>(1.02 * scale * static_cast<double>(next_.size())) + 64;
  const auto states = static_cast<size_t>(1.02 * scale * static_cast<double>(offsets_.size())) + 64;
  next_.reserve(edges);
  phi_.reserve(edges * k);
  offsets_.reserve(states);
}

bool FastReader::states(size_t k) {
  if (!lit('[')) return false;
  do {
    if (offsets_.size() > kMaxStates) return false;
    if (!lit('{') || !key("actions") || !lit('[')) return false;
    uint64_t actions = 0;
    do {
      if (++actions > kMaxActionsPerState || !action(k)) return false;
    } while (lit(','));
    if (!lit(']') || !lit('}')) return false;
    offsets_.push_back(next_.size());
    if (offsets_.size() == kStatesBeforeReserve + 1) reserve_by_progress(k);
  } while (lit(','));
  return lit(']');
}

std::optional<Mdp> FastReader::read() {
  double gamma = 0;
  std::vector<std::string> names;
  std::vector<int64_t> starts;
  if (!header(gamma, names, starts)) return std::nullopt;
  const size_t k = names.size();
  if (!states(k) || !lit('}')) return std::nullopt;
  ws();
  if (p_ != end_) return std::nullopt;
  MdpBuilder builder(std::move(names));
  builder.set_gamma(gamma);
  builder.adopt_arrays(std::move(offsets_), std::move(next_), std::move(phi_));
  for (const int64_t s : starts) builder.add_start_state(s);
  Result<Mdp> mdp = builder.build();  // checks "next" and the starts against the state count
  if (!mdp) return std::nullopt;
  return std::move(*mdp);
}

}  // namespace

std::optional<Mdp> parse_mdp_json_fast(std::string_view text) { return FastReader(text).read(); }

}  // namespace styleirl
