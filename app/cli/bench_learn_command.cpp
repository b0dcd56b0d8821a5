// `styleirl bench learn`: the learners on a random MDP (core/mdp/random_mdp.h) whose expert is
// optimal for no reward: a recorded random walk (uniformly random actions) from the start
// state, long enough that gamma^T < 1e-6; or, with --expert styled, a walk that follows the
// optimal policy of a hidden reward and slips to a random action one step in five. One JSON line
// per learner: iterations, final distance, seconds solving and in geometry, hull size, peak memory.
// With --refine, one more line: Convex AL re-learning after one added example (Section 4.4) against
// learning the combined problem from scratch: the time for the refined learner (four walks learned,
// a fifth added, its known policies extended to it, then resumed) to get within 1 % of the distance
// the from-scratch run on all five reaches in --max-iter iterations.

#include <chrono>
#include <cmath>
#include <optional>

#include "app/cli/cli.h"
#include "app/cli/json_output.h"
#include "app/cli/options.h"
#include "app/cli/random_mdp_options.h"
#include "core/learn/convex_learner.h"
#include "core/learn/make_learner.h"
#include "core/mdp/random_mdp.h"
#include "core/solve/optimal_policy.h"
#include "core/util/memory_usage.h"
#include "core/util/parallel.h"

namespace styleirl::cli {

namespace {

// A walk of the expert: uniformly random actions, or, with a style (the optimal policy of a
// hidden reward), the style's action except for a random slip one step in five, as a
// designer's recorded demonstration of a style has.
constexpr double kSlip = 0.2;

Trajectory random_walk(const Mdp& mdp, StateId start, int64_t steps, uint64_t seed,
                       const Policy* style = nullptr) {
  SplitMix64 rng(seed);
  Trajectory t;
  t.steps.reserve(static_cast<size_t>(steps));
  StateId s = start;
  for (int64_t i = 0; i < steps; ++i) {
    int a = static_cast<int>(rng.below(static_cast<uint64_t>(mdp.num_actions(s))));
    if (style != nullptr && rng.uniform() >= kSlip) a = (*style)[s];
    t.steps.push_back({s, a});
    s = mdp.next(mdp.first_edge(s) + static_cast<EdgeId>(a));
  }
  return t;
}

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

std::string mb(size_t bytes) { return json_number(static_cast<double>(bytes) / 1e6); }

}  // namespace

Status run_bench_learn(const std::vector<std::string>& args, std::ostream& out) {
  Result<Options> o =
      Options::parse(args,
                     {"states", "actions", "features", "seed", "gamma", "max-iter", "patience",
                      "length", "learners", "expert", "quantize", "max-facets", "time-budget"},
                     {"refine"});
  if (!o) return Error{o.error()};
  RandomMdpSpec defaults;
  defaults.states = 100000;
  defaults.actions = 8;
  defaults.features = 8;
  Result<RandomMdpSpec> parsed = random_mdp_spec(*o, defaults, 64);
  if (!parsed) return Error{parsed.error()};
  const RandomMdpSpec spec = *parsed;
  Result<int64_t> max_iter = o->integer("max-iter", 200, 1, 1000000);
  if (!max_iter) return Error{max_iter.error()};
  Result<int64_t> patience = o->integer("patience", 0, 0, 1000000);
  if (!patience) return Error{patience.error()};
  const int64_t default_length =
      static_cast<int64_t>(std::ceil(std::log(1e-6) / std::log(spec.gamma)));
  Result<int64_t> length = o->integer("length", default_length, 1, 100000000);
  if (!length) return Error{length.error()};
  std::vector<Algorithm> algos(std::begin(kAllAlgorithms), std::end(kAllAlgorithms));
  if (Result<std::optional<std::string>> l = o->single("learners"); !l) {
    return Error{l.error()};
  } else if (l->has_value()) {
    algos.clear();
    std::string rest = **l;
    while (!rest.empty()) {
      const size_t comma = rest.find(',');
      Result<Algorithm> a = parse_algorithm(rest.substr(0, comma));
      if (!a) return usage_error("--learners: " + a.error());
      algos.push_back(*a);
      rest = comma == std::string::npos ? "" : rest.substr(comma + 1);
    }
  }

  Result<std::optional<std::string>> expert_kind = o->single("expert");
  if (!expert_kind) return Error{expert_kind.error()};
  const std::string kind = expert_kind->value_or("walk");
  if (kind != "walk" && kind != "styled") {
    return usage_error("--expert must be walk or styled, not '" + kind + "'");
  }

  auto t = std::chrono::steady_clock::now();
  Result<Mdp> mdp = make_random_mdp(spec);
  if (!mdp) return Error{mdp.error()};
  const double build_seconds = seconds_since(t);
  // The hidden style: the optimal policy of a unit w* with uniform [-1, 1] components (only
  // the policy is kept).
  std::optional<Policy> style;
  if (kind == "styled") {
    SplitMix64 rng(spec.seed * 31 + 5);
    std::vector<double> w_star(static_cast<size_t>(spec.features));
    double norm = 0.0;
    for (double& x : w_star) {
      x = 2.0 * rng.uniform() - 1.0;
      norm += x * x;
    }
    for (double& x : w_star) x /= std::sqrt(norm);
    Result<Solution> solved = solve(*mdp, w_star);
    if (!solved) return Error{solved.error()};
    style = std::move(solved->policy);
  }
  const Policy* style_policy = style ? &*style : nullptr;
  const StateId start = mdp->start_states().front();
  const Example expert{&*mdp, random_walk(*mdp, start, *length, spec.seed * 7919 + 1, style_policy),
                       style ? "styled walk" : "random walk"};
  Result<LearningProblem> problem = LearningProblem::create({expert});
  if (!problem) return Error{problem.error()};
  LearnerOptions options;
  options.stop.max_iterations = static_cast<int>(*max_iter);
  options.stop.patience = static_cast<int>(*patience);
  Result<int64_t> max_facets =
      o->integer("max-facets", options.max_hull_facets, 0, int64_t{1} << 40);
  if (!max_facets) return Error{max_facets.error()};
  options.max_hull_facets = *max_facets;
  Result<double> budget = o->real("time-budget", 0.0);
  if (!budget) return Error{budget.error()};
  options.stop.time_budget_seconds = *budget;
  if (Status s = options.stop.validate(); !s) return Error{"options: " + s.error()};

  auto common = [&](std::ostream& s) {
    s << "\"states\": " << mdp->num_states() << ", \"actions\": " << spec.actions
      << ", \"features\": " << spec.features << ", \"gamma\": " << json_number(spec.gamma)
      << ", \"seed\": " << spec.seed << ", \"expert\": " << json_string(kind)
      << ", \"expert_steps\": " << *length << ", \"threads\": " << worker_count()
      << ", \"mdp_build_seconds\": " << json_number(build_seconds)
      << ", \"mdp_mb\": " << mb(mdp->array_bytes());
  };

  for (Algorithm algo : algos) {
    Result<std::unique_ptr<Learner>> l = make_learner(algo, *problem, options);
    if (!l) return Error{l.error()};
    Learner& learner = **l;
    while (learner.step()) {
    }
    if (learner.stop_reason() == StopReason::kFailed) {
      return Error{std::string(learner.name()) + " failed: " + learner.error()};
    }
    const LearnerResult r = learner.result();
    out << "{\"learner\": " << json_string(std::string(learner.name())) << ", ";
    common(out);
    out << ", \"iterations\": " << r.iterations << ", \"distance\": " << json_number(r.distance)
        << ", \"best_iteration\": " << r.best_iteration
        << ", \"stop\": " << json_string(std::string(to_string(r.stop)))
        << ", \"seconds\": " << json_number(r.seconds)
        << ", \"solve_seconds\": " << json_number(r.solve_seconds)
        << ", \"geometry_seconds\": " << json_number(r.geometry_seconds)
        << ", \"geometry_fraction\": "
        << json_number(r.solve_seconds > 0 ? r.geometry_seconds / r.solve_seconds : 0.0)
        << ", \"solves\": " << learner.oracle().solves()
        << ", \"certified\": " << (r.certified ? "true" : "false")
        << ", \"tie_solves\": " << learner.oracle().tie_solves()
        << ", \"tie_evaluations\": " << learner.oracle().tie_evaluations()
        << ", \"tie_seconds\": " << json_number(learner.oracle().tie_seconds());
    if (!r.mixture.empty()) out << ", \"mixture_distance\": " << json_number(r.mixture_distance);
    if (const auto* convex = dynamic_cast<const ConvexLearner*>(&learner)) {
      out << ", \"span_dimension\": " << convex->span_dimension();
      if (const FeatureHull* h = convex->hull()) {
        out << ", \"hull_facets\": " << h->num_facets()
            << ", \"hull_vertices\": " << h->num_vertices();
      }
      out << ", \"facets_by_iteration\": {";
      bool first = true;
      for (const LearnerReport& rep : learner.history()) {
        if (rep.iteration % 25 != 0) continue;
        out << (first ? "" : ", ") << "\"" << rep.iteration << "\": " << rep.facets;
        first = false;
      }
      out << "}";
    }
    out << ", \"peak_rss_mb\": " << mb(peak_rss_bytes()) << "}\n" << std::flush;
  }

  if (o->flag("refine")) {
    // Section 4.4: a style learned from four walks (the one above and three from random
    // states) gets one more example (a fifth walk). The refined learner keeps its policies,
    // extends them to the new example and resumes until its answer is within 1 % of what
    // learning all five from scratch reaches in --max-iter iterations.
    SplitMix64 rng(spec.seed ^ 0xabcdefULL);
    auto walk_from_random_state = [&](uint64_t salt) {
      const StateId s = static_cast<StateId>(rng.below(static_cast<uint64_t>(mdp->num_states())));
      return Example{&*mdp, random_walk(*mdp, s, *length, spec.seed * 104729 + salt, style_policy),
                     "walk"};
    };
    std::vector<Example> known = {expert};
    for (uint64_t i = 0; i < 3; ++i) known.push_back(walk_from_random_state(3 + i));
    const Example added = walk_from_random_state(17);
    std::vector<Example> all = known;
    all.push_back(added);

    Result<LearningProblem> all_problem = LearningProblem::create(all);
    if (!all_problem) return Error{all_problem.error()};
    Result<std::unique_ptr<Learner>> scratch =
        make_learner(Algorithm::kConvex, std::move(*all_problem), options);
    if (!scratch) return Error{scratch.error()};
    t = std::chrono::steady_clock::now();
    while ((*scratch)->step()) {
    }
    const double scratch_seconds = seconds_since(t);
    const LearnerResult fresh = (*scratch)->result();
    scratch->reset();  // its kept policies

    Result<LearningProblem> known_problem = LearningProblem::create(known);
    if (!known_problem) return Error{known_problem.error()};
    Result<std::unique_ptr<Learner>> refined =
        make_learner(Algorithm::kConvex, std::move(*known_problem), options);
    if (!refined) return Error{refined.error()};
    t = std::chrono::steady_clock::now();
    while ((*refined)->step()) {
    }
    const double first_seconds = seconds_since(t);
    const LearnerResult first = (*refined)->result();
    const int solves_before = (*refined)->oracle().solves();
    t = std::chrono::steady_clock::now();
    if (Status s = (*refined)->add_examples({added}); !s) return s;
    const double extend_seconds = seconds_since(t);
    const double extended_distance = (*refined)->result().distance;
    StopCriteria until = options.stop;
    until.patience = 0;
    until.target_distance = fresh.distance * 1.01;
    if (Status s = (*refined)->set_stop_criteria(until); !s) return s;
    while ((*refined)->step()) {
    }
    const double refine_seconds = seconds_since(t);
    const LearnerResult after = (*refined)->result();
    out << "{\"learner\": \"convex-refine\", ";
    common(out);
    out << ", \"known_examples\": " << known.size()
        << ", \"first_iterations\": " << first.iterations
        << ", \"first_seconds\": " << json_number(first_seconds)
        << ", \"refine_extend_seconds\": " << json_number(extend_seconds)
        << ", \"distance_after_extend\": " << json_number(extended_distance)
        << ", \"refine_seconds\": " << json_number(refine_seconds)
        << ", \"refine_iterations\": " << after.iterations - first.iterations
        << ", \"refine_solves\": " << (*refined)->oracle().solves() - solves_before
        << ", \"refine_distance\": " << json_number(after.distance)
        << ", \"refine_stop\": " << json_string(std::string(to_string(after.stop)))
        << ", \"scratch_seconds\": " << json_number(scratch_seconds)
        << ", \"scratch_iterations\": " << fresh.iterations
        << ", \"scratch_distance\": " << json_number(fresh.distance) << ", \"refine_fraction\": "
        << json_number(scratch_seconds > 0 ? refine_seconds / scratch_seconds : 0.0)
        << ", \"peak_rss_mb\": " << mb(peak_rss_bytes()) << "}\n";
  }
  return {};
}

}  // namespace styleirl::cli
