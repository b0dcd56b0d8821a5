#include "app/cli/output_checks.h"

#include <cmath>
#include <filesystem>

namespace styleirl::cli {

namespace fs = std::filesystem;

Status refuse_output_onto_inputs(const std::string& out_path,
                                 const std::vector<std::string>& inputs) {
  std::error_code ec;
  if (!fs::exists(out_path, ec)) return {};
  for (const std::string& input : inputs) {
    if (fs::equivalent(out_path, input, ec)) {
      return Error{"--out " + out_path + " is the input " + input +
                   "; writing it would replace it (choose another file)"};
    }
  }
  return {};
}

Status check_values_finite(std::span<const double> values) {
  for (size_t s = 0; s < values.size(); ++s) {
    if (!std::isfinite(values[s])) {
      return Error{"the value of state " + std::to_string(s) +
                   " overflows a double: the weights are too large for this MDP (scale them "
                   "down; the policy depends only on their ratios)"};
    }
  }
  return {};
}

}  // namespace styleirl::cli
