// `styleirl bench blend --environment FILE [--styles FILE,FILE,...] [--motions DIR...]
// [--sweep N] [--cold]`: the studio's blend sliders (Lee & Popovic 2010, Figure 1f) on a scenario's
// MDP, timed. The styles (styleirl-style/1 files; default the bundled styles of the environment's
// scenario) are solved cold once; then each slider in turn sweeps from 0 to 1 in N steps while
// the others share the rest, and every slider value is a warm re-solve from the previous
// policy (blend_weights, then solve_into warm), as the studio's preview does. Prints one JSON
// line: resolve_seconds_p50 and _max over the sweep (wall time), resolve_cpu_seconds_p50, the
// sweeps and tie-rule solves they took, the first cold solve, the MDP's size, and how many
// re-solves changed the policy. --cold solves every slider value cold instead, for comparison.

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/cli/cli.h"
#include "app/cli/grid_world_example.h"
#include "app/cli/json_output.h"
#include "app/cli/scenario_options.h"
#include "core/learn/blend.h"

namespace styleirl::cli {

namespace {

// A style file's weights; its "features", when given, must be the MDP's.
Result<std::vector<double>> style_weights_file(const std::string& path,
                                               const std::vector<std::string>& names) {
  std::ifstream in(path);
  if (!in) return Error{path + ": cannot open for reading"};
  std::stringstream text;
  text << in.rdbuf();
  try {
    const nlohmann::json j = nlohmann::json::parse(text.str());
    if (j.contains("features") && j["features"] != nlohmann::json(names)) {
      return Error{path + ": its features are not the scenario's " + json_strings(names)};
    }
    std::vector<double> w = j.at("weights").get<std::vector<double>>();
    if (w.size() != names.size()) {
      return Error{path + ": " + std::to_string(w.size()) + " weights for " +
                   std::to_string(names.size()) + " features"};
    }
    return w;
  } catch (const nlohmann::json::exception& e) {
    return Error{path + ": not a style file: " + e.what()};
  }
}

Result<std::vector<std::string>> style_files(const Options& o, ScenarioKind kind) {
  Result<std::optional<std::string>> given = o.single("styles");
  if (!given) return Error{given.error()};
  std::vector<std::string> files;
  if (given->has_value()) {
    std::stringstream list(**given);
    for (std::string f; std::getline(list, f, ',');) files.push_back(f);
  } else {
    const std::string prefix = std::string(scenario_kind_name(kind)) + "_";
    std::error_code ec;
    for (std::filesystem::directory_iterator it(default_assets_dir() + "/styles", ec), end;
         !ec && it != end; it.increment(ec)) {
      const std::string name = it->path().filename().string();
      if (name.rfind(prefix, 0) == 0 && name.ends_with(".style.json")) {
        files.push_back(it->path().string());
      }
    }
    std::sort(files.begin(), files.end());
  }
  if (files.size() < 2) return usage_error("--styles: name at least two style files");
  return files;
}

// The process's CPU time (every thread), seconds: on a loaded host it shows the work a
// re-solve does apart from the time it waited for a core.
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The sweep's slider values: slider i at t = k / n, the others sharing 1 - t equally.
std::vector<std::vector<double>> sweep(size_t styles, int n) {
  std::vector<std::vector<double>> out;
  for (size_t i = 0; i < styles; ++i) {
    for (int k = 0; k <= n; ++k) {
      const double t = static_cast<double>(k) / n;
      std::vector<double> c(styles, (1 - t) / static_cast<double>(styles - 1));
      c[i] = t;
      out.push_back(c);
    }
  }
  return out;
}

}  // namespace

Status run_bench_blend(const std::vector<std::string>& args, std::ostream& out) {
  Result<Options> o = Options::parse(args, {"environment", "styles", "motions", "sweep"}, {"cold"});
  if (!o) return Error{o.error()};
  Result<int64_t> n = o->integer("sweep", 10, 1, 1000);
  if (!n) return Error{n.error()};
  Result<BuiltScenario> built = build_from_options(*o);
  if (!built) return Error{built.error()};
  const Mdp& mdp = built->mdp->mdp();
  Result<std::vector<std::string>> files = style_files(*o, built->mdp->kind());
  if (!files) return Error{files.error()};
  std::vector<std::vector<double>> styles;
  for (const std::string& f : *files) {
    Result<std::vector<double>> w = style_weights_file(f, mdp.feature_names());
    if (!w) return Error{w.error()};
    styles.push_back(std::move(*w));
  }
  const std::vector<std::vector<double>> values = sweep(styles.size(), static_cast<int>(*n));
  SolveWorkspace workspace;
  workspace.prepare(mdp);
  Solution solution;
  Result<std::vector<double>> w0 = blend_weights(styles, values.front());
  if (!w0) return Error{w0.error()};
  auto t0 = std::chrono::steady_clock::now();
  if (Status s = solve_into(mdp, *w0, {}, workspace, solution, false); !s) return s;
  const double cold = seconds_since(t0);
  const int cold_iterations = solution.iterations, cold_ties = solution.tie_solves;
  std::vector<double> times, cpu;
  int changed = 0, iterations = 0, tie_solves = 0;
  for (size_t k = 1; k < values.size(); ++k) {
    const Policy before = solution.policy;
    t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_seconds();
    Result<std::vector<double>> w = blend_weights(styles, values[k]);
    if (!w) return Error{w.error()};
    if (Status s = solve_into(mdp, *w, {}, workspace, solution, !o->flag("cold")); !s) return s;
    times.push_back(seconds_since(t0));
    cpu.push_back(cpu_seconds() - c0);
    changed += solution.policy != before;
    iterations += solution.iterations;
    tie_solves += solution.tie_solves;
  }
  std::vector<double> sorted = times;
  std::sort(sorted.begin(), sorted.end());
  std::sort(cpu.begin(), cpu.end());
  out << "{\"environment\": " << json_string(built->mdp->environment().name)
      << ", \"states\": " << mdp.num_states() << ", \"actions\": " << mdp.num_edges()
      << ", \"styles\": " << json_strings(*files) << ", \"resolves\": " << times.size()
      << ", \"policy_changes\": " << changed
      << ", \"resolve_seconds_p50\": " << json_number(sorted[sorted.size() / 2])
      << ", \"resolve_seconds_max\": " << json_number(sorted.back())
      << ", \"resolve_cpu_seconds_p50\": " << json_number(cpu[cpu.size() / 2])
      << ", \"resolve_iterations\": " << iterations << ", \"resolve_tie_solves\": " << tie_solves
      << ", \"cold_solve_seconds\": " << json_number(cold)
      << ", \"cold_solve_iterations\": " << cold_iterations
      << ", \"cold_solve_tie_solves\": " << cold_ties
      << ", \"build_seconds\": " << json_number(built->mdp->report().seconds) << "}\n";
  return {};
}

}  // namespace styleirl::cli
