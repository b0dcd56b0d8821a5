#pragma once
// Checks the commands make before they write: that --out names none of the inputs, and that
// solved values are finite numbers (JSON has no infinity; printing null would hide the problem).

#include <span>
#include <string>
#include <vector>

#include "core/util/result.h"

namespace styleirl::cli {

// Fails when out_path is the same file as one of inputs by any path (a symbolic or hard link,
// "./x"), as std::filesystem::equivalent sees it. An out_path that does not exist yet names no
// input. Callers list the files read, not the folders they came from.
Status refuse_output_onto_inputs(const std::string& out_path,
                                 const std::vector<std::string>& inputs);

// Fails, naming the first state, when a value is not finite: weights so large that the
// discounted sum overflows a double (1e308 and up).
Status check_values_finite(std::span<const double> values);

}  // namespace styleirl::cli
