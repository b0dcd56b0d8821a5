#pragma once
// Command-line options of the form `--name value` (repeatable) and `--flag`, after a command
// word or two. Parsing never exits: problems come back as an Error naming the option.

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/util/result.h"

namespace styleirl::cli {

class Options {
 public:
  // Parses args (without the command words). `valued` lists the options that take a value,
  // `flags` those that do not; anything else is an error.
  static Result<Options> parse(const std::vector<std::string>& args,
                               const std::set<std::string>& valued,
                               const std::set<std::string>& flags = {});

  bool has(const std::string& name) const { return values_.count(name) > 0; }
  bool flag(const std::string& name) const { return flags_.count(name) > 0; }
  // The values given for a repeatable option, in order.
  std::vector<std::string> all(const std::string& name) const;
  // The single value of an option that must appear at most once.
  Result<std::optional<std::string>> single(const std::string& name) const;
  Result<std::string> required(const std::string& name) const;
  // Integer / real values, with range checks; `fallback` when the option is absent.
  Result<int64_t> integer(const std::string& name, int64_t fallback, int64_t min,
                          int64_t max) const;
  Result<double> real(const std::string& name, double fallback) const;

 private:
  std::multimap<std::string, std::string> values_;
  std::set<std::string> flags_;
};

// Bad usage, found from the arguments alone (an unknown or repeated option, a missing value, a
// number out of range): run() exits 2 for it, and 1 for every other Error. Every error of
// Options and parse_number_list is one. The mark is a leading byte no message starts with.
Error usage_error(const std::string& message);
bool is_usage_error(const std::string& message);
// The message without the mark.
std::string without_usage_mark(const std::string& message);

// "1,-0.5,2e-3" -> {1, -0.5, 0.002}; errors name the bad entry.
Result<std::vector<double>> parse_number_list(const std::string& text, const std::string& what);

}  // namespace styleirl::cli
