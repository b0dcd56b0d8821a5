#pragma once
// What `learn`, `compare` and the app's batch mode read from the command line: the learning
// problem (--mdp FILE --demos FILE pairs, in order; --horizon) and the learners' options
// (--max-iter, --patience, --time-budget, --target, --initial). Errors name the option.

#include <memory>
#include <string>

#include "app/cli/options.h"
#include "core/learn/learner.h"
#include "core/learn/problem_files.h"
#include "core/scenario/scenario_mdp.h"

namespace styleirl::cli {

// The options these read, for Options::parse.
inline const std::set<std::string> kLearnValued = {
    "mdp",     "demos",    "horizon",       "max-iter",   "patience",    "time-budget", "target",
    "initial", "priority", "tie-tolerance", "max-facets", "environment", "examples",    "motions"};

struct LearnInputs {
  std::unique_ptr<ProblemFiles> files;  // owns the MDPs the problem points into
  std::vector<std::shared_ptr<const ScenarioMdp>> scenarios;  // or these do
  std::unique_ptr<LearningProblem> problem;
  LearnerOptions options;
};

// --mdp FILE --demos FILE pairs, or scenario examples: --environment FILE (repeatable)
// --examples FILE (repeatable) [--motions DIR...], each example encoded in the environment it
// names (scenario_learn_inputs.cpp).
Result<LearnInputs> read_learn_inputs(const Options& o);

// --horizon and the learner's options alone.
struct LearnerSetup {
  HorizonMode horizon = HorizonMode::kInfinite;
  LearnerOptions options;
};
Result<LearnerSetup> read_learner_setup(const Options& o);
Result<LearnInputs> read_scenario_learn_inputs(const Options& o);
// The tie rule (--priority, --tie-tolerance) for every solve, and the options checked against
// the problem's features, moved into in.options.
Status finish_learn_inputs(const Options& o, LearnerOptions options, LearnInputs& in);

// The learner's JSON: algo, feature_names, weights, mu_expert, mu, distance, iterations,
// best_iteration, stop, seconds (and solve/geometry), the mixture (AL methods), the hull
// (Convex AL) and history (per iteration: weights, mu, distance, best_distance, ...).
// `note` (when not empty) goes in as "note": the algorithm choice of --algo auto, or advice.
void write_learner_json(std::ostream& out, const Learner& learner, const std::string& note = {});

}  // namespace styleirl::cli
