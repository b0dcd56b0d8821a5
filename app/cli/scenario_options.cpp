#include "app/cli/scenario_options.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/cli/grid_world_example.h"
#include "app/cli/json_output.h"

namespace styleirl::cli {

std::vector<std::string> shipped_environment_files(const std::string& assets_dir) {
  std::vector<std::string> files;
  std::error_code ec;
  for (std::filesystem::directory_iterator it(assets_dir + "/environments", ec), end;
       !ec && it != end; it.increment(ec)) {
    if (it->path().extension() == ".json") files.push_back(it->path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

Result<std::shared_ptr<const ClipLibrary>> library_from_options(const Options& o) {
  std::vector<std::string> dirs = o.all("motions");
  if (dirs.empty()) dirs.push_back(default_assets_dir() + "/motions");
  // A process (the tests, scenario evaluate) builds many MDPs on one library.
  static std::map<std::vector<std::string>, std::shared_ptr<const ClipLibrary>> cache;
  if (auto it = cache.find(dirs); it != cache.end()) return it->second;
  Result<ClipLibrary> lib = ClipLibrary::load(dirs);
  if (!lib) return Error{"--motions: " + lib.error()};
  auto shared = std::make_shared<const ClipLibrary>(std::move(*lib));
  cache[dirs] = shared;
  return shared;
}

Result<BuiltScenario> build_from_options(const Options& o) {
  Result<std::string> path = o.required("environment");
  if (!path) return Error{path.error()};
  BuiltScenario out;
  Result<Environment> env = load_environment(*path, &out.warnings);
  if (!env) return Error{env.error()};
  const auto t0 = std::chrono::steady_clock::now();
  Result<std::shared_ptr<const ClipLibrary>> lib = library_from_options(o);
  if (!lib) return Error{lib.error()};
  out.library_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  Result<std::shared_ptr<const ScenarioMdp>> mdp = build_scenario(*env, *lib);
  if (!mdp) return Error{*path + ": " + mdp.error()};
  out.mdp = *mdp;
  return out;
}

Result<std::vector<double>> read_style_file(const std::string& path,
                                            const std::vector<std::string>& names) {
  std::ifstream in(path);
  if (!in) return Error{path + ": cannot open for reading"};
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::parse_error& e) {
    return Error{path + ": not valid JSON: " + e.what()};
  }
  if (!j.is_object() || !j.contains("weights") || !j["weights"].is_array()) {
    return Error{path + ": expected an object with \"weights\": [numbers]"};
  }
  std::vector<double> w;
  for (const auto& v : j["weights"]) {
    if (!v.is_number()) return Error{path + ": \"weights\" must hold numbers only"};
    w.push_back(v.get<double>());
  }
  if (j.contains("features")) {
    if (j["features"] != nlohmann::json(names)) {
      return Error{path + ": its \"features\" are " + j["features"].dump() +
                   ", the scenario's are " + nlohmann::json(names).dump()};
    }
  }
  return w;
}

std::string json_strings(const std::vector<std::string>& list) {
  std::string s = "[";
  for (size_t i = 0; i < list.size(); ++i) s += (i ? ", " : "") + json_string(list[i]);
  return s + "]";
}

}  // namespace styleirl::cli
