#pragma once
// The `styleirl-environment/1` file format (docs/formats.md): one JSON object per environment,
// written by hand by designers. Unlike the interchange formats, an unknown key is not silently
// ignored: it gives a warning naming the key and where it is ("obstacles[2]: unknown key
// \"heigth_m\" (ignored)"), so a typo does not pass unseen.

#include <string>
#include <vector>

#include "core/scenario/environment.h"
#include "core/util/result.h"

namespace styleirl {

inline constexpr const char* kEnvironmentFormat = "styleirl-environment/1";
// Environment files are small; a larger one is refused before it is read.
inline constexpr size_t kMaxEnvironmentBytes = size_t{16} << 20;

// Parses and validates an environment. Errors and warnings begin with `source` ("FILE: ").
// A missing "name" becomes the source's file stem.
Result<Environment> parse_environment(const std::string& text, const std::string& source,
                                      std::vector<std::string>* warnings = nullptr);
Result<Environment> load_environment(const std::string& path,
                                     std::vector<std::string>* warnings = nullptr);

// The environment as `styleirl-environment/1` text; parse_environment reads it back equal.
std::string environment_to_json(const Environment& env);
Status save_environment(const Environment& env, const std::string& path);

}  // namespace styleirl
