// `styleirl bench solve`: the solver's speed and memory on a random MDP, against the memory
// bound. The bound is the time to stream, once, the bytes any exact solve must read (next
// states and features), at the bandwidth this run measures on the same arrays.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <span>
#include <thread>

#include "app/cli/cli.h"
#include "app/cli/json_output.h"
#include "app/cli/options.h"
#include "app/cli/random_mdp_options.h"
#include "core/mdp/random_mdp.h"
#include "core/solve/optimal_policy.h"
#include "core/util/memory_usage.h"
#include "core/util/parallel.h"

namespace styleirl::cli {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// Read bandwidth in bytes/s: worker threads sum the MDP's feature and next-state arrays in
// 64-bit words, best of three passes. Uses the arrays themselves, so it costs no memory.
double measure_read_bandwidth(const Mdp& mdp) {
  const auto* phi = reinterpret_cast<const uint64_t*>(mdp.features().data());
  const auto* next = reinterpret_cast<const uint64_t*>(mdp.next_states().data());
  const int64_t phi_words = static_cast<int64_t>(mdp.features().size_bytes() / 8);
  const int64_t next_words = static_cast<int64_t>(mdp.next_states().size_bytes() / 8);
  double best = 0.0;
  std::atomic<uint64_t> sink{0};  // keeps the sums alive, so the loads are not optimized away
  for (int pass = 0; pass < 3; ++pass) {
    const auto t = std::chrono::steady_clock::now();
    auto sum_range = [&](const uint64_t* data, int64_t words) {
      parallel_for(0, words, [&, data](int64_t b, int64_t e) {
        uint64_t a0 = 0, a1 = 0, a2 = 0, a3 = 0;
        int64_t i = b;
        for (; i + 4 <= e; i += 4) {
          a0 += data[i];
          a1 += data[i + 1];
          a2 += data[i + 2];
          a3 += data[i + 3];
        }
        for (; i < e; ++i) a0 += data[i];
        sink.fetch_xor(a0 ^ a1 ^ a2 ^ a3, std::memory_order_relaxed);
      });
    };
    sum_range(phi, phi_words);
    sum_range(next, next_words);
    const double dt = seconds_since(t);
    best = std::max(best, static_cast<double>((phi_words + next_words) * 8) / dt);
  }
  return best;
}

// What policy iteration's passes cost at their leanest on this machine, to set the solve
// against: a bare improvement sweep (each state's best action by r + gamma * v[next], over the
// MDP's next states, the rewards and a float copy of the values: what the solver's sweeps read,
// without the margins, bounds and bookkeeping) and one full evaluation (counting, peeling,
// back-filling). Best of three each. Run after peak memory is read: it allocates 40 MB of its
// own.
struct PassFloor {
  double sweep_seconds = 0.0;
  double evaluation_seconds = 0.0;
};

PassFloor measure_pass_floor(const Mdp& mdp, const SolveWorkspace& ws, const Solution& solution) {
  const int64_t n = mdp.num_states();
  const double gamma = mdp.gamma();
  std::vector<float> v(static_cast<size_t>(n));
  for (int64_t s = 0; s < n; ++s) v[s] = static_cast<float>(solution.values[s]);
  std::vector<int32_t> best_action(static_cast<size_t>(n));
  const double* r = ws.edge_rewards.data();
  const StateId* next = mdp.next_states().data();
  PassFloor floor{INFINITY, INFINITY};
  for (int pass = 0; pass < 3; ++pass) {
    const auto t = std::chrono::steady_clock::now();
    parallel_for(0, n, [&](int64_t b, int64_t e) {
      for (int64_t s = b; s < e; ++s) {
        const EdgeId first = mdp.first_edge(static_cast<StateId>(s));
        const EdgeId last = first + static_cast<EdgeId>(mdp.num_actions(static_cast<StateId>(s)));
        double best = -INFINITY;
        EdgeId chosen = first;
        for (EdgeId edge = first; edge < last; ++edge) {
          const double q = r[edge] + gamma * static_cast<double>(v[next[edge]]);
          chosen = q > best ? edge : chosen;
          best = q > best ? q : best;
        }
        best_action[s] = static_cast<int32_t>(chosen - first);
      }
    });
    floor.sweep_seconds = std::min(floor.sweep_seconds, seconds_since(t));
  }
  EvaluationWorkspace evaluation;
  evaluation.prepare(n);
  std::vector<double> values(static_cast<size_t>(n));
  // The evaluation proper, as the solver runs it once a sweep has filled the nodes, of the
  // first policy a cold solve evaluates (the myopic one: each state's largest reward) and of
  // the last; the cheaper counts (policy graphs differ in depth and cycles).
  Policy myopic(static_cast<size_t>(n));
  parallel_for(0, n, [&](int64_t b, int64_t e) {
    for (int64_t s = b; s < e; ++s) {
      const EdgeId first = mdp.first_edge(static_cast<StateId>(s));
      const EdgeId last = first + static_cast<EdgeId>(mdp.num_actions(static_cast<StateId>(s)));
      EdgeId chosen = first;
      for (EdgeId edge = first + 1; edge < last; ++edge)
        chosen = r[edge] > r[chosen] ? edge : chosen;
      myopic[s] = static_cast<int32_t>(chosen - first);
    }
  });
  const Policy* const policies[] = {&myopic, &solution.policy};
  for (const Policy* policy : policies) {
    evaluate_policy(mdp, ws.edge_rewards, *policy, values, evaluation);  // fills the nodes
    for (int pass = 0; pass < 3; ++pass) {
      const auto t = std::chrono::steady_clock::now();
      evaluate_gathered(gamma, values, evaluation);
      floor.evaluation_seconds = std::min(floor.evaluation_seconds, seconds_since(t));
    }
  }
  return floor;
}

// --cancel-after S: a cold solve of w on another thread, cancelled from this one after S
// seconds; latency is from setting the flag to the solve's return. Then a warm solve of w2 in
// the same workspace must give `expected` (the workspace stays usable).
struct CancelTrial {
  bool cancelled = false;  // false: the solve finished within S
  double latency = 0.0;
  bool workspace_ok = false;
};
Result<CancelTrial> cancel_trial(const Mdp& mdp, std::span<const double> w,
                                 std::span<const double> w2, const Policy& expected,
                                 SolveWorkspace& ws, double after) {
  std::atomic<bool> cancel{false};
  SolveParams params;
  params.cancel = &cancel;
  Solution solution;
  Status status;
  std::chrono::steady_clock::time_point returned;
  std::thread solver([&] {
    status = solve_into(mdp, w, params, ws, solution, /*warm=*/false);
    returned = std::chrono::steady_clock::now();
  });
  std::this_thread::sleep_for(std::chrono::duration<double>(after));
  const auto set = std::chrono::steady_clock::now();
  cancel.store(true);
  solver.join();
  CancelTrial trial;
  trial.cancelled = is_cancelled(status);
  if (!status && !trial.cancelled) return Error{status.error()};
  trial.latency = trial.cancelled ? std::chrono::duration<double>(returned - set).count() : 0.0;
  cancel.store(false);
  if (Status s = solve_into(mdp, w2, params, ws, solution, /*warm=*/true); !s)
    return Error{s.error()};
  trial.workspace_ok = solution.policy == expected;
  return trial;
}

}  // namespace

Status run_bench_solve(const std::vector<std::string>& args, std::ostream& out) {
  Result<Options> o =
      Options::parse(args, {"states", "actions", "features", "seed", "gamma", "cancel-after"});
  if (!o) return Error{o.error()};
  RandomMdpSpec defaults;
  defaults.states = 1000000;
  defaults.actions = 20;
  defaults.features = 8;
  Result<RandomMdpSpec> parsed = random_mdp_spec(*o, defaults, 4096);
  if (!parsed) return Error{parsed.error()};
  const RandomMdpSpec spec = *parsed;
  Result<double> cancel_after = o->real("cancel-after", -1.0);
  if (!cancel_after) return Error{cancel_after.error()};
  if (o->has("cancel-after") && !(*cancel_after >= 0.0 && *cancel_after <= 3600.0)) {
    return Error{"--cancel-after must be between 0 and 3600 seconds"};
  }

  auto t = std::chrono::steady_clock::now();
  Result<Mdp> mdp = make_random_mdp(spec);
  if (!mdp) return Error{mdp.error()};
  const double build_seconds = seconds_since(t);

  // Reward weights: uniform in [-1, 1], normalized (the learners use unit-norm w).
  SplitMix64 rng(spec.seed ^ 0x5eedULL);
  std::vector<double> w(spec.features);
  for (double& x : w) x = 2.0 * rng.uniform() - 1.0;
  auto normalize = [](std::vector<double>& v) {
    double n = 0.0;
    for (double x : v) n += x * x;
    n = std::sqrt(n);
    for (double& x : v) x /= n > 0 ? n : 1.0;
  };
  normalize(w);

  // The workspace belongs to the MDP (made once when a scenario loads, reused by every solve);
  // its page faults are timed apart from the solve.
  t = std::chrono::steady_clock::now();
  SolveWorkspace workspace;
  workspace.prepare(*mdp);
  const double prepare_seconds = seconds_since(t);
  Solution solution;
  if (Status s = solve_into(*mdp, w, {}, workspace, solution, /*warm=*/false); !s) return s;
  struct {
    double seconds, reward, evaluation, improvement;
    int iterations, incremental, without_margins;
    int64_t processed, rechecked;
  } const cold{solution.seconds,
               solution.reward_seconds,
               solution.evaluation_seconds,
               solution.improvement_seconds,
               solution.iterations,
               solution.incremental_evaluations,
               solution.sweeps_without_margins,
               solution.states_processed,
               solution.states_rechecked};
  // States whose Q-values the sweeps read, in full sweeps (the rest were settled by bounds).
  auto full_sweeps = [&](int64_t processed) {
    return static_cast<double>(processed) / static_cast<double>(mdp->num_states());
  };

  // A 1 % change of w: w + 0.01 * |w| * (random unit direction).
  std::vector<double> dir(spec.features);
  for (double& x : dir) x = 2.0 * rng.uniform() - 1.0;
  normalize(dir);
  std::vector<double> w2 = w;
  for (int k = 0; k < spec.features; ++k) w2[k] += 0.01 * dir[k];
  if (Status s = solve_into(*mdp, w2, {}, workspace, solution, /*warm=*/true); !s) return s;

  const double bandwidth = measure_read_bandwidth(*mdp);
  const double bound_bytes =
      static_cast<double>(mdp->next_states().size_bytes() + mdp->features().size_bytes());
  const double bound_seconds = bound_bytes / bandwidth;
  const double mdp_mb = static_cast<double>(mdp->array_bytes()) / 1e6;
  const double peak_mb = static_cast<double>(peak_rss_bytes()) / 1e6;
  // Policy iteration's floor: the reward pass at the bound, then the cold solve's sweeps (in
  // states read, as full sweeps) and its full evaluations, each at the speed of the lean pass.
  const PassFloor pass = measure_pass_floor(*mdp, workspace, solution);
  const int full_evaluations = cold.iterations - cold.incremental;
  const double floor_seconds = bound_seconds + full_sweeps(cold.processed) * pass.sweep_seconds +
                               full_evaluations * pass.evaluation_seconds;

  out << "{\"states\": " << mdp->num_states() << ", \"edges\": " << mdp->num_edges()
      << ", \"features\": " << mdp->num_features() << ", \"gamma\": " << json_number(spec.gamma)
      << ", \"seed\": " << spec.seed << ", \"threads\": " << worker_count()
      << ", \"build_seconds\": " << json_number(build_seconds)
      << ", \"prepare_seconds\": " << json_number(prepare_seconds)
      << ", \"solve_seconds\": " << json_number(cold.seconds)
      << ", \"solve_iterations\": " << cold.iterations
      << ", \"solve_full_sweeps\": " << json_number(full_sweeps(cold.processed))
      << ", \"solve_incremental_evaluations\": " << cold.incremental
      << ", \"solve_sweeps_without_margins\": " << cold.without_margins
      << ", \"solve_rechecked_states\": " << cold.rechecked
      << ", \"solve_reward_seconds\": " << json_number(cold.reward)
      << ", \"solve_evaluation_seconds\": " << json_number(cold.evaluation)
      << ", \"solve_improvement_seconds\": " << json_number(cold.improvement)
      << ", \"resolve_seconds\": " << json_number(solution.seconds)
      << ", \"resolve_iterations\": " << solution.iterations
      << ", \"resolve_full_sweeps\": " << json_number(full_sweeps(solution.states_processed))
      << ", \"resolve_incremental_evaluations\": " << solution.incremental_evaluations
      << ", \"resolve_rechecked_states\": " << solution.states_rechecked
      << ", \"bandwidth_gb_per_s\": " << json_number(bandwidth / 1e9)
      << ", \"bound_seconds\": " << json_number(bound_seconds)
      << ", \"ratio\": " << json_number(cold.seconds / bound_seconds)
      << ", \"bare_sweep_seconds\": " << json_number(pass.sweep_seconds)
      << ", \"full_evaluation_seconds\": " << json_number(pass.evaluation_seconds)
      << ", \"solve_full_evaluations\": " << full_evaluations
      << ", \"floor_seconds\": " << json_number(floor_seconds)
      << ", \"floor_ratio\": " << json_number(floor_seconds / bound_seconds)
      << ", \"mdp_mb\": " << json_number(mdp_mb) << ", \"peak_rss_mb\": " << json_number(peak_mb)
      << ", \"memory_ratio\": " << json_number(peak_mb / mdp_mb);
  if (*cancel_after >= 0.0) {
    Result<CancelTrial> trial =
        cancel_trial(*mdp, w, w2, solution.policy, workspace, *cancel_after);
    if (!trial) return Error{trial.error()};
    out << ", \"cancel_after_seconds\": " << json_number(*cancel_after)
        << ", \"cancelled\": " << (trial->cancelled ? "true" : "false")
        << ", \"cancel_latency_seconds\": " << json_number(trial->latency)
        << ", \"workspace_after_cancel_ok\": " << (trial->workspace_ok ? "true" : "false");
  }
  out << "}\n";
  return {};
}

}  // namespace styleirl::cli
