// `styleirl scenario list [--assets DIR]`: one JSON line per shipped environment.
// `styleirl scenario build --environment FILE [--motions DIR...] [--out mdp.json]`: builds the
// scenario's MDP and prints its size, features and the build's counts as one JSON line; --out
// writes the MDP as styleirl-mdp/1.

#include "app/cli/cli.h"
#include "app/cli/grid_world_example.h"
#include "app/cli/json_output.h"
#include "app/cli/scenario_options.h"
#include "core/mdp/mdp_json.h"
#include "core/util/memory_usage.h"

namespace styleirl::cli {

Status run_scenario_list(const std::vector<std::string>& args, std::ostream& out) {
  Result<Options> o = Options::parse(args, {"assets"});
  if (!o) return Error{o.error()};
  Result<std::optional<std::string>> assets = o->single("assets");
  if (!assets) return Error{assets.error()};
  const std::string dir = assets->value_or(default_assets_dir());
  const std::vector<std::string> files = shipped_environment_files(dir);
  if (files.empty()) return Error{dir + "/environments: no environment files (*.json)"};
  for (const std::string& f : files) {
    Result<Environment> env = load_environment(f);
    if (!env) return Error{env.error()};
    out << "{\"scenario\": " << json_string(scenario_kind_name(env->kind))
        << ", \"environment\": " << json_string(env->name) << ", \"file\": " << json_string(f)
        << "}\n";
  }
  return {};
}

Status run_scenario_build(const std::vector<std::string>& args, std::ostream& out) {
  Result<Options> o = Options::parse(args, {"environment", "motions", "out"});
  if (!o) return Error{o.error()};
  Result<std::optional<std::string>> out_path = o->single("out");
  if (!out_path) return Error{out_path.error()};
  Result<BuiltScenario> built = build_from_options(*o);
  if (!built) return Error{built.error()};
  const ScenarioMdp& m = *built->mdp;
  const BuildReport& r = m.report();
  if (out_path->has_value()) {
    if (Status s = save_mdp_json(m.mdp(), **out_path); !s) return s;
  }
  out << "{\"scenario\": " << json_string(scenario_kind_name(m.kind()))
      << ", \"environment\": " << json_string(m.environment().name) << ", \"states\": " << r.states
      << ", \"states_bound\": " << r.states_bound << ", \"actions\": " << r.actions
      << ", \"features\": " << json_strings(m.mdp().feature_names())
      << ", \"seconds\": " << json_number(r.seconds)
      << ", \"peak_rss_mb\": " << json_number(static_cast<double>(peak_rss_bytes()) / (1 << 20))
      << ", \"clips_selected\": " << r.clips_selected << ", \"clips\": " << r.clips_used
      << ", \"states_reached\": " << r.states_reached << ", \"states_pruned\": " << r.states_pruned
      << ", \"landings_dropped\": " << r.landings_dropped
      << ", \"actions_dropped\": {\"warp\": " << r.actions_dropped_warp
      << ", \"blocked\": " << r.actions_dropped_blocked
      << ", \"off_map\": " << r.actions_dropped_off_map << "}"
      << ", \"library_seconds\": " << json_number(built->library_seconds)
      << ", \"out\": " << (out_path->has_value() ? json_string(**out_path) : "null")
      << ", \"warnings\": " << json_strings(built->warnings) << "}\n";
  return {};
}

}  // namespace styleirl::cli
