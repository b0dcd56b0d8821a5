#pragma once
// Internal to core/scenario: reading the hand-written scenario files (environments, examples)
// whole, with a size bound, and parsing them as JSON, so every reader refuses the same things
// with the same messages.

#include <string>

#include <nlohmann/json.hpp>

#include "core/util/result.h"

namespace styleirl::scenario_detail {

// The file's bytes. Fails, naming path, when it is a directory, cannot be opened, is empty, or
// is larger than max_bytes (what_limit names the limit in the message, e.g. "the 16 MiB an
// environment file may be"); it stops reading once past the bound.
Result<std::string> read_text_file(const std::string& path, size_t max_bytes,
                                   const std::string& what_limit);

// text as JSON; fails with prefix + "not valid JSON: ..." (prefix is "SOURCE: ").
Result<nlohmann::json> parse_json_text(const std::string& text, const std::string& prefix);

}  // namespace styleirl::scenario_detail
