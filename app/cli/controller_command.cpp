// `styleirl controller run --controller FILE [--start I] [--steps N]`: follows an exported
// controller (styleirl-controller/1) from one of its starts using the file alone, as a game
// would: no motion library, no MDP, no solver. Prints one JSON line with the clips played and
// the path (x, z, heading in degrees per step), in the same form as `scenario play`, so the
// two can be compared.

#include <cmath>

#include "app/cli/cli.h"
#include "app/cli/json_output.h"
#include "app/cli/options.h"
#include "app/cli/scenario_options.h"
#include "core/export/controller_file.h"

namespace styleirl::cli {

Status run_controller_run(const std::vector<std::string>& args, std::ostream& out) {
  Result<Options> o = Options::parse(args, {"controller", "start", "steps"});
  if (!o) return Error{o.error()};
  Result<std::string> path = o->required("controller");
  if (!path) return Error{path.error()};
  Result<int64_t> steps = o->integer("steps", 40, 1, 100000);
  if (!steps) return Error{steps.error()};
  Result<Controller> c = load_controller(*path);
  if (!c) return Error{c.error()};
  const int64_t starts = static_cast<int64_t>(c->starts.size());
  Result<int64_t> start = o->integer("start", 0, 0, starts - 1);
  if (!start) return Error{start.error()};
  const ControllerRun run =
      run_controller(*c, static_cast<size_t>(*start), static_cast<int>(*steps));
  out << "{\"style\": " << json_string(c->style)
      << ", \"environment\": " << json_string(c->environment.name) << ", \"start\": " << *start
      << ", \"steps\": " << run.clips.size()
      << ", \"goal_reached\": " << (run.goal_reached ? "true" : "false")
      << ", \"clips\": " << json_strings(run.clips) << ", \"states\": ";
  write_json_array<uint32_t>(out, run.states);
  out << ", \"path\": [";
  for (size_t k = 0; k < run.poses.size(); ++k) {
    const WorldPose& p = run.poses[k];
    out << (k ? ", " : "") << "[" << json_number(p.x) << ", " << json_number(p.z) << ", "
        << json_number(p.heading * 180 / M_PI) << "]";
  }
  out << "]}\n";
  return {};
}

}  // namespace styleirl::cli
