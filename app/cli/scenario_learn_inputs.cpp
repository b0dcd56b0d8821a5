// `styleirl learn --environment FILE... --examples FILE... [--motions DIR...]`: the learning
// problem made from stored scenario examples (core/scenario/examples.h), from several
// environments at once. Every example is encoded in the environment it names; one that names
// no given environment or no longer replays stops the run with its message (never dropped).

#include <map>

#include "app/cli/learn_inputs.h"
#include "app/cli/scenario_options.h"
#include "core/scenario/examples.h"

namespace styleirl::cli {

Result<LearnInputs> read_scenario_learn_inputs(const Options& o) {
  if (o.has("mdp") || o.has("demos")) {
    return Error{"give --mdp/--demos pairs or --environment/--examples, not both"};
  }
  const std::vector<std::string> env_files = o.all("environment");
  const std::vector<std::string> example_files = o.all("examples");
  if (env_files.empty() || example_files.empty()) {
    return Error{"scenario examples need at least one --environment FILE and one --examples FILE"};
  }
  Result<LearnerSetup> setup = read_learner_setup(o);
  if (!setup) return Error{setup.error()};
  Result<std::shared_ptr<const ClipLibrary>> lib = library_from_options(o);
  if (!lib) return Error{lib.error()};
  LearnInputs in;
  std::map<std::string, size_t> by_name;
  for (const std::string& f : env_files) {
    Result<Environment> env = load_environment(f);
    if (!env) return Error{env.error()};
    if (by_name.count(env->name)) return Error{f + ": a second environment named " + env->name};
    Result<std::shared_ptr<const ScenarioMdp>> m = build_scenario(*env, *lib);
    if (!m) return Error{f + ": " + m.error()};
    by_name[env->name] = in.scenarios.size();
    in.scenarios.push_back(*m);
  }
  std::vector<Example> examples;
  for (const std::string& f : example_files) {
    Result<ExampleSet> set = load_examples(f);
    if (!set) return Error{set.error()};
    for (const ScenarioExample& ex : set->examples) {
      auto it = by_name.find(ex.environment);
      if (it == by_name.end()) {
        return Error{f + ": example '" + ex.name + "' was recorded in \"" + ex.environment +
                     "\", which no --environment gives"};
      }
      const ScenarioMdp& m = *in.scenarios[it->second];
      Result<Trajectory> t = encode_example(m, ex);
      if (!t) return Error{f + ": " + m.environment().name + ": " + t.error()};
      examples.push_back({&m.mdp(), std::move(*t), f + ", " + ex.name});
    }
  }
  Result<LearningProblem> problem = LearningProblem::create(std::move(examples), setup->horizon);
  if (!problem) return Error{problem.error()};
  in.problem = std::make_unique<LearningProblem>(std::move(*problem));
  if (Status s = finish_learn_inputs(o, std::move(setup->options), in); !s) return Error{s.error()};
  return in;
}

}  // namespace styleirl::cli
