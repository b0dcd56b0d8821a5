#include "app/cli/solve_options.h"

#include <algorithm>
#include <charconv>

namespace styleirl::cli {

namespace {

std::string feature_list(std::span<const std::string> features) {
  std::string s;
  for (size_t k = 0; k < features.size(); ++k) {
    s += (k ? ", " : "") + std::to_string(k) + " '" + features[k] + "'";
  }
  return s;
}

// One entry of --priority: a feature's name, else its index.
Result<int> feature_index(const std::string& entry, std::span<const std::string> features) {
  const auto named = std::find(features.begin(), features.end(), entry);
  if (named != features.end()) return static_cast<int>(named - features.begin());
  int index = -1;
  const char* end = entry.data() + entry.size();
  const auto [p, ec] = std::from_chars(entry.data(), end, index);
  if (entry.empty() || ec != std::errc{} || p != end) {
    return Error{"--priority: no feature is named '" + entry + "' (the features are " +
                 feature_list(features) + ")"};
  }
  if (index < 0 || index >= static_cast<int>(features.size())) {
    return Error{"--priority: feature index " + entry + " is out of range: the MDP has " +
                 std::to_string(features.size()) + " features (" + feature_list(features) + ")"};
  }
  return index;
}

}  // namespace

Result<SolveParams> read_solve_params(const Options& o, std::span<const std::string> features) {
  SolveParams params;
  if (Result<std::optional<std::string>> p = o.single("priority"); !p) {
    return Error{p.error()};
  } else if (p->has_value()) {
    const std::string& text = **p;
    size_t from = 0;
    while (true) {
      const size_t comma = text.find(',', from);
      const std::string entry =
          text.substr(from, comma == std::string::npos ? std::string::npos : comma - from);
      Result<int> f = feature_index(entry, features);
      if (!f) return Error{f.error()};
      if (std::find(params.feature_priority.begin(), params.feature_priority.end(), *f) !=
          params.feature_priority.end()) {
        // The same entry twice is bad usage (the arguments show it); a name and its index
        // only the MDP's feature names reveal.
        std::string message =
            "--priority lists feature " + std::to_string(*f) + " '" + features[*f] + "' twice";
        const bool literal = ("," + text + ",").find("," + entry + ",") < from;
        return literal ? usage_error(message) : Error{message};
      }
      params.feature_priority.push_back(*f);
      if (comma == std::string::npos) break;
      from = comma + 1;
    }
  }
  Result<double> tol = o.real("tie-tolerance", params.tie_tolerance);
  if (!tol) return Error{tol.error()};
  if (!(*tol >= 0.0 && *tol < 1.0)) {
    return usage_error("--tie-tolerance must be in [0, 1) (a relative tolerance; default 1e-9)");
  }
  params.tie_tolerance = *tol;
  return params;
}

}  // namespace styleirl::cli
