#include "app/cli/learn_inputs.h"

#include <cmath>

#include "app/cli/json_output.h"
#include "app/cli/solve_options.h"
#include "core/learn/convex_learner.h"

namespace styleirl::cli {

Result<LearnerSetup> read_learner_setup(const Options& o) {
  HorizonMode horizon = HorizonMode::kInfinite;
  if (Result<std::optional<std::string>> h = o.single("horizon"); !h) {
    return Error{h.error()};
  } else if (h->has_value()) {
    if (**h == "example") {
      horizon = HorizonMode::kExampleLength;
    } else if (**h != "infinite") {
      return usage_error(
          "--horizon is 'infinite' (the policy's whole discounted sum, the default) or "
          "'example' (truncated to each example's length), got '" +
          **h + "'");
    }
  }
  LearnerOptions options;
  Result<int64_t> max_iter = o.integer("max-iter", 200, 1, 1000000);
  if (!max_iter) return Error{max_iter.error()};
  options.stop.max_iterations = static_cast<int>(*max_iter);
  // A fallback for a raised --max-iter: longer than the gaps measured between the best answer
  // and the certificate on region grids (19-513 iterations, docs/learners.md).
  Result<int64_t> patience = o.integer("patience", 600, 0, 1000000);
  if (!patience) return Error{patience.error()};
  options.stop.patience = static_cast<int>(*patience);
  Result<int64_t> max_facets =
      o.integer("max-facets", options.max_hull_facets, 0, int64_t{1} << 40);
  if (!max_facets) return Error{max_facets.error()};
  options.max_hull_facets = *max_facets;
  Result<double> budget = o.real("time-budget", 0.0);
  if (!budget) return Error{budget.error()};
  options.stop.time_budget_seconds = *budget;
  Result<double> target = o.real("target", 0.0);
  if (!target) return Error{target.error()};
  options.stop.target_distance = *target;
  if (Result<std::optional<std::string>> w = o.single("initial"); !w) {
    return Error{w.error()};
  } else if (w->has_value()) {
    Result<std::vector<double>> list = parse_number_list(**w, "--initial");
    if (!list) return Error{list.error()};
    options.initial_weights = *list;
  }
  if (Status s = options.stop.validate(); !s) return usage_error("options: " + s.error());
  return LearnerSetup{horizon, std::move(options)};
}

Status finish_learn_inputs(const Options& o, LearnerOptions options, LearnInputs& in) {
  // Every solve of the learners (each MDP of the problem) breaks ties by the same rule.
  Result<SolveParams> solve = read_solve_params(o, in.problem->feature_names());
  if (!solve) return Error{solve.error()};
  options.oracle.solve = std::move(*solve);
  if (Status s = options.validate(in.problem->num_features()); !s) return Error{s.error()};
  in.options = std::move(options);
  return {};
}

Result<LearnInputs> read_learn_inputs(const Options& o) {
  if (o.has("examples") || o.has("environment")) return read_scenario_learn_inputs(o);
  const std::vector<std::string> mdps = o.all("mdp");
  const std::vector<std::string> demos = o.all("demos");
  if (mdps.empty() || demos.empty()) {
    return usage_error("give at least one --mdp FILE --demos FILE pair");
  }
  if (mdps.size() != demos.size()) {
    return usage_error(
        "--mdp and --demos come in pairs (the i-th demonstrations are in the i-th MDP), "
        "but there are " +
        std::to_string(mdps.size()) + " --mdp and " + std::to_string(demos.size()) + " --demos");
  }
  Result<LearnerSetup> setup = read_learner_setup(o);
  if (!setup) return Error{setup.error()};
  std::vector<std::pair<std::string, std::string>> pairs;
  for (size_t i = 0; i < mdps.size(); ++i) pairs.emplace_back(mdps[i], demos[i]);
  Result<ProblemFiles> files = load_problem_files(pairs);
  if (!files) return Error{files.error()};
  LearnInputs in;
  in.files = std::make_unique<ProblemFiles>(std::move(*files));
  Result<LearningProblem> problem = LearningProblem::create(in.files->examples, setup->horizon);
  if (!problem) return Error{problem.error()};
  in.problem = std::make_unique<LearningProblem>(std::move(*problem));
  if (Status s = finish_learn_inputs(o, std::move(setup->options), in); !s) return Error{s.error()};
  return in;
}

namespace {

std::string array(const std::vector<double>& v) { return json_array<double>(v); }

}  // namespace

void write_learner_json(std::ostream& out, const Learner& learner, const std::string& note) {
  const LearnerResult r = learner.result();
  const LearningProblem& p = learner.problem();
  out << "{\"algo\": " << json_string(std::string(learner.name()));
  if (!note.empty()) out << ", \"note\": " << json_string(note);
  out << ", \"feature_names\": [";
  for (size_t k = 0; k < p.feature_names().size(); ++k) {
    out << (k ? ", " : "") << json_string(p.feature_names()[k]);
  }
  out << "], \"examples\": " << p.num_examples() << ", \"horizon\": "
      << (p.horizon() == HorizonMode::kInfinite ? "\"infinite\"" : "\"example\"")
      << ",\n \"weights\": " << array(r.w) << ",\n \"mu_expert\": " << array(p.mu_expert())
      << ",\n \"mu\": " << array(r.mu) << ",\n \"distance\": " << json_number(r.distance)
      << ", \"iterations\": " << r.iterations << ", \"best_iteration\": " << r.best_iteration
      << ", \"stop\": " << json_string(std::string(to_string(r.stop)))
      << ", \"certified\": " << (r.certified ? "true" : "false")
      << ", \"seconds\": " << json_number(r.seconds)
      << ", \"solve_seconds\": " << json_number(r.solve_seconds)
      << ", \"geometry_seconds\": " << json_number(r.geometry_seconds);
  if (!r.error.empty()) out << ", \"error\": " << json_string(r.error);
  if (!r.mixture.empty()) {
    out << ",\n \"mixture\": {\"weights\": " << array(r.mixture)
        << ", \"mu\": " << array(r.mixture_mu)
        << ", \"distance\": " << json_number(r.mixture_distance) << ", \"policies\": [";
    for (size_t j = 0; j < learner.policies().size(); ++j) {
      out << (j ? ", " : "") << array(learner.policies()[j].w);
    }
    out << "]}";
  }
  if (const auto* convex = dynamic_cast<const ConvexLearner*>(&learner)) {
    out << ",\n \"hull\": {\"dimension\": " << convex->span_dimension();
    if (const FeatureHull* h = convex->hull()) {
      out << ", \"facets\": " << h->num_facets() << ", \"vertices\": " << h->num_vertices()
          << ", \"qhull_options\": " << json_string(h->options());
    }
    out << "}";
  }
  out << ",\n \"history\": [";
  for (size_t i = 0; i < learner.history().size(); ++i) {
    const LearnerReport& h = learner.history()[i];
    out << (i ? ",\n  " : "\n  ") << "{\"iteration\": " << h.iteration
        << ", \"phase\": " << json_string(h.phase) << ", \"weights\": " << array(h.w)
        << ", \"mu\": " << array(h.mu) << ", \"distance\": " << json_number(h.distance)
        << ", \"best_distance\": " << json_number(h.best_distance) << ", \"facets\": " << h.facets
        << ", \"open_facets\": " << h.open_facets
        << ", \"solve_seconds\": " << json_number(h.solve_seconds)
        << ", \"geometry_seconds\": " << json_number(h.geometry_seconds);
    if (!std::isnan(h.mixture_distance)) {
      out << ", \"mixture_distance\": " << json_number(h.mixture_distance);
    }
    out << "}";
  }
  out << "]}\n";
}

}  // namespace styleirl::cli
