// `styleirl bench load`: how long an MDP takes to load from each format, against how long it
// takes to solve. Writes a random MDP as JSON and as binary into a scratch folder, reads each
// back (from the page cache, as a file just written or read before is), checks both copies equal
// the original, solves it cold once, and deletes the files. The JSON is read twice, by the
// reader (its fast path) and by the streaming reader alone, which the fast path replaces for
// files laid out as the writer writes them; each with its wall and CPU time.

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <system_error>

#include <unistd.h>

#include "app/cli/cli.h"
#include "app/cli/json_output.h"
#include "app/cli/options.h"
#include "app/cli/random_mdp_options.h"
#include "core/mdp/mdp_binary.h"
#include "core/mdp/mdp_json.h"
#include "core/mdp/random_mdp.h"
#include "core/solve/optimal_policy.h"

namespace styleirl::cli {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

bool same_arrays(const Mdp& a, const Mdp& b) {
  auto eq = [](auto x, auto y) { return std::equal(x.begin(), x.end(), y.begin(), y.end()); };
  return a.gamma() == b.gamma() && a.feature_names() == b.feature_names() &&
         eq(a.row_offsets(), b.row_offsets()) && eq(a.next_states(), b.next_states()) &&
         eq(a.features(), b.features()) && eq(a.start_states(), b.start_states());
}

// The calling thread's CPU time (the readers run on it): on a shared host, wall time also
// counts the other tenants.
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Timed {
  double seconds = 0;
  double cpu_seconds = 0;
  bool identical = false;
};

// Loads path with `load`, best of `repeats`; checks the result equals `original`.
template <typename Load>
Result<Timed> time_load(const std::string& path, const Mdp& original, int repeats, Load load) {
  Timed t{1e300, 1e300, false};
  for (int r = 0; r < repeats; ++r) {
    const Clock::time_point start = Clock::now();
    const double cpu_start = thread_cpu_seconds();
    Result<Mdp> mdp = load(path);
    t.cpu_seconds = std::min(t.cpu_seconds, thread_cpu_seconds() - cpu_start);
    t.seconds = std::min(t.seconds, seconds_since(start));
    if (!mdp) return Error{mdp.error()};
    t.identical = same_arrays(*mdp, original);
  }
  return t;
}

}  // namespace

Status run_bench_load(const std::vector<std::string>& args, std::ostream& out) {
  Result<Options> o =
      Options::parse(args, {"states", "actions", "features", "seed", "gamma", "dir"});
  if (!o) return Error{o.error()};
  RandomMdpSpec defaults;
  defaults.states = 1000000;
  defaults.actions = 20;
  defaults.features = 8;
  Result<RandomMdpSpec> spec = random_mdp_spec(*o, defaults, 4096);
  if (!spec) return Error{spec.error()};
  Result<std::optional<std::string>> dir_option = o->single("dir");
  if (!dir_option) return Error{dir_option.error()};
  std::error_code ec;
  const fs::path dir =
      dir_option->has_value()
          ? fs::path(**dir_option)
          : fs::temp_directory_path(ec) / ("styleirl-bench-load-" + std::to_string(::getpid()));
  fs::create_directories(dir, ec);
  if (ec) return Error{dir.string() + ": cannot create the scratch folder: " + ec.message()};
  const std::string json_path = (dir / "bench.mdp.json").string();
  const std::string bin_path = (dir / "bench.mdpb").string();
  auto cleanup = [&] {
    fs::remove(json_path, ec);
    fs::remove(bin_path, ec);
    if (!dir_option->has_value()) fs::remove(dir, ec);
  };

  Result<Mdp> mdp = make_random_mdp(*spec);
  if (!mdp) return Error{mdp.error()};
  Status saved = save_mdp_json(*mdp, json_path);
  if (saved) saved = save_mdp_binary(*mdp, bin_path);
  if (!saved) {
    cleanup();
    return saved;
  }
  const auto json_bytes = fs::file_size(json_path, ec);
  const auto bin_bytes = fs::file_size(bin_path, ec);
  Result<Timed> json = time_load(json_path, *mdp, 1, load_mdp_json);
  Result<Timed> streaming =
      json ? time_load(json_path, *mdp, 1, load_mdp_json_streaming) : Result<Timed>(Timed{});
  Result<Timed> bin = json ? time_load(bin_path, *mdp, 3, load_mdp_binary) : Result<Timed>(Timed{});
  cleanup();
  if (!json) return Error{json.error()};
  if (!streaming) return Error{streaming.error()};
  if (!bin) return Error{bin.error()};
  const double mb = static_cast<double>(json_bytes) / 1e6;

  const Clock::time_point solve_start = Clock::now();
  Result<Solution> sol = solve(*mdp, std::vector<double>(static_cast<size_t>(spec->features), 1.0));
  const double solve_seconds = seconds_since(solve_start);
  if (!sol) return Error{sol.error()};

  out << "{\"states\": " << spec->states << ", \"actions\": " << mdp->num_edges()
      << ", \"features\": " << spec->features << ", \"json_bytes\": " << json_bytes
      << ", \"json_load_seconds\": " << json->seconds
      << ", \"json_mb_per_second\": " << mb / json->seconds
      << ", \"json_load_cpu_seconds\": " << json->cpu_seconds
      << ", \"json_mb_per_cpu_second\": " << mb / json->cpu_seconds
      << ", \"streaming_load_seconds\": " << streaming->seconds
      << ", \"streaming_mb_per_cpu_second\": " << mb / streaming->cpu_seconds
      << ", \"binary_bytes\": " << bin_bytes << ", \"binary_load_seconds\": " << bin->seconds
      << ", \"solve_seconds\": " << solve_seconds
      << ", \"binary_load_over_solve\": " << bin->seconds / solve_seconds << ", \"identical\": "
      << (json->identical && streaming->identical && bin->identical ? "true" : "false") << "}\n";
  return {};
}

}  // namespace styleirl::cli
