#pragma once
// Shared by the `scenario` commands: the shipped environments, and an environment file plus a
// motion library (--motions, default assets/motions/) built into a ScenarioMdp.

#include <memory>
#include <string>
#include <vector>

#include "app/cli/options.h"
#include "core/scenario/build_scenario.h"
#include "core/scenario/environment_json.h"

namespace styleirl::cli {

// assets/environments/*.json, sorted.
std::vector<std::string> shipped_environment_files(const std::string& assets_dir);

struct BuiltScenario {
  std::shared_ptr<const ScenarioMdp> mdp;
  std::vector<std::string> warnings;  // the environment file's
  double library_seconds = 0;         // loading the motion library
};

// --environment FILE and --motions DIR... (repeatable) read and built.
Result<BuiltScenario> build_from_options(const Options& o);

// The motion library of --motions (default assets/motions/), loaded once per process.
Result<std::shared_ptr<const ClipLibrary>> library_from_options(const Options& o);

// A style file: a JSON object with "weights" (and, optionally, "features", which must then
// be the MDP's feature names in order).
Result<std::vector<double>> read_style_file(const std::string& path,
                                            const std::vector<std::string>& names);

// A JSON array of strings.
std::string json_strings(const std::vector<std::string>& list);

}  // namespace styleirl::cli
