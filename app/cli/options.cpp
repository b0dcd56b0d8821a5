#include "app/cli/options.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace styleirl::cli {

namespace {
constexpr char kUsageMark = '\x1e';
}  // namespace

Error usage_error(const std::string& message) {
  return Error{is_usage_error(message) ? message : kUsageMark + message};
}

bool is_usage_error(const std::string& message) {
  return !message.empty() && message[0] == kUsageMark;
}

std::string without_usage_mark(const std::string& message) {
  return is_usage_error(message) ? message.substr(1) : message;
}

Result<Options> Options::parse(const std::vector<std::string>& args,
                               const std::set<std::string>& valued,
                               const std::set<std::string>& flags) {
  Options options;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.rfind("--", 0) != 0) return usage_error("unexpected argument '" + a + "'");
    const std::string name = a.substr(2);
    if (flags.count(name)) {
      options.flags_.insert(name);
    } else if (valued.count(name)) {
      if (i + 1 >= args.size()) return usage_error("option " + a + " needs a value");
      options.values_.emplace(name, args[++i]);
    } else {
      return usage_error("unknown option " + a + " (see --help)");
    }
  }
  return options;
}

std::vector<std::string> Options::all(const std::string& name) const {
  std::vector<std::string> out;
  auto [b, e] = values_.equal_range(name);
  for (auto it = b; it != e; ++it) out.push_back(it->second);
  return out;
}

Result<std::optional<std::string>> Options::single(const std::string& name) const {
  const std::vector<std::string> v = all(name);
  if (v.size() > 1) return usage_error("option --" + name + " is given more than once");
  if (v.empty()) return std::optional<std::string>{};
  return std::optional<std::string>{v.front()};
}

Result<std::string> Options::required(const std::string& name) const {
  Result<std::optional<std::string>> v = single(name);
  if (!v) return usage_error(v.error());
  if (!v->has_value()) return usage_error("option --" + name + " is required");
  return **v;
}

Result<int64_t> Options::integer(const std::string& name, int64_t fallback, int64_t min,
                                 int64_t max) const {
  Result<std::optional<std::string>> v = single(name);
  if (!v) return usage_error(v.error());
  if (!v->has_value()) return fallback;
  const std::string& text = **v;
  errno = 0;
  char* end = nullptr;
  const long long x = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE) {
    return usage_error("option --" + name + " needs an integer, got '" + text + "'");
  }
  if (x < min || x > max) {
    return usage_error("option --" + name + " must be between " + std::to_string(min) + " and " +
                       std::to_string(max) + ", got " + text);
  }
  return static_cast<int64_t>(x);
}

Result<double> Options::real(const std::string& name, double fallback) const {
  Result<std::optional<std::string>> v = single(name);
  if (!v) return usage_error(v.error());
  if (!v->has_value()) return fallback;
  Result<std::vector<double>> x = parse_number_list(**v, "option --" + name);
  if (!x) return usage_error(x.error());
  if (x->size() != 1)
    return usage_error("option --" + name + " needs one number, got '" + **v + "'");
  return x->front();
}

Result<std::vector<double>> parse_number_list(const std::string& text, const std::string& what) {
  std::vector<double> out;
  size_t pos = 0;
  while (true) {
    const size_t comma = text.find(',', pos);
    const std::string item =
        text.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    errno = 0;
    char* end = nullptr;
    const double x = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(x)) {
      return usage_error(what + ": entry " + std::to_string(out.size() + 1) + " ('" + item +
                         "') is not a finite number");
    }
    out.push_back(x);
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  return out;
}

}  // namespace styleirl::cli
