// `styleirl learn`: learns reward weights from examples with one learner and prints its JSON
// (learn_inputs.h lists the fields).

#include <fstream>

#include "app/cli/cli.h"
#include "app/cli/learn_inputs.h"
#include "app/cli/output_checks.h"
#include "core/learn/make_learner.h"

namespace styleirl::cli {

Status run_learn(const std::vector<std::string>& args, std::ostream& out) {
  std::set<std::string> valued = kLearnValued;
  valued.insert({"algo", "out"});
  Result<Options> o = Options::parse(args, valued);
  if (!o) return Error{o.error()};
  Result<std::optional<std::string>> algo_name = o->single("algo");
  if (!algo_name) return Error{algo_name.error()};
  const std::string requested = algo_name->value_or("convex");
  Result<Algorithm> algo =
      requested == "auto" ? Result<Algorithm>(Algorithm::kConvex) : parse_algorithm(requested);
  if (!algo) return usage_error("--algo: " + algo.error() + " or auto");
  Result<std::optional<std::string>> out_path = o->single("out");
  if (!out_path) return Error{out_path.error()};
  if (out_path->has_value()) {
    std::vector<std::string> inputs = o->all("mdp");
    for (const std::string& d : o->all("demos")) inputs.push_back(d);
    if (Status s = refuse_output_onto_inputs(**out_path, inputs); !s) return s;
  }
  Result<LearnInputs> in = read_learn_inputs(*o);
  if (!in) return Error{in.error()};
  // --algo auto picks by the feature count, and says so; an explicit convex on a feature set
  // its hull cannot handle gets the same advice before it starts.
  const AlgorithmChoice advice = recommended_algorithm(in->problem->num_features());
  std::string note;
  if (requested == "auto") {
    algo = advice.algorithm;
    note = "auto picked " + std::string(to_string(advice.algorithm)) + ": " + advice.why;
  } else if (*algo == Algorithm::kConvex && advice.algorithm != Algorithm::kConvex) {
    note = "warning: " + advice.why + " (try --algo projection or --algo auto)";
  }

  Result<std::unique_ptr<Learner>> learner =
      make_learner(*algo, std::move(*in->problem), in->options);
  if (!learner) return Error{learner.error()};
  while ((*learner)->step()) {
  }
  if ((*learner)->stop_reason() == StopReason::kFailed) {
    return Error{std::string((*learner)->name()) + " failed: " + (*learner)->error()};
  }
  if (out_path->has_value()) {
    std::ofstream file(**out_path);
    if (!file) return Error{"cannot write " + **out_path};
    write_learner_json(file, **learner, note);
    file.close();
    if (!file) return Error{"writing " + **out_path + " failed"};
  } else {
    write_learner_json(out, **learner, note);
  }
  return {};
}

}  // namespace styleirl::cli
