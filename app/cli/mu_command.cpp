#include "app/cli/cli.h"
#include "app/cli/json_output.h"
#include "app/cli/options.h"
#include "app/cli/output_checks.h"
#include "app/cli/solve_options.h"
#include "core/mdp/demonstrations_json.h"
#include "core/mdp/mdp_binary.h"
#include "core/solve/feature_expectations.h"
#include "core/solve/optimal_policy.h"

namespace styleirl::cli {

// mu of the optimal policy for --weights, averaged over the MDP's start states (Eq. 6), or of
// the recorded trajectories of --demos, averaged over trajectories (Eq. 7).
Status run_mu(const std::vector<std::string>& args, std::ostream& out) {
  Result<Options> o =
      Options::parse(args, {"mdp", "weights", "demos", "priority", "tie-tolerance"});
  if (!o) return Error{o.error()};
  Result<std::string> mdp_path = o->required("mdp");
  if (!mdp_path) return Error{mdp_path.error()};
  if (o->has("weights") == o->has("demos")) {
    return usage_error(
        "give exactly one of --weights (a policy's mu) and --demos (the examples' mu)");
  }
  if (o->has("demos") && (o->has("priority") || o->has("tie-tolerance"))) {
    return usage_error(
        "--priority and --tie-tolerance choose among tied optimal policies: they go with "
        "--weights, not --demos");
  }
  Result<Mdp> mdp = load_mdp(*mdp_path);
  if (!mdp) return Error{mdp.error()};
  Result<SolveParams> params = read_solve_params(*o, mdp->feature_names());
  if (!params) return Error{params.error()};

  std::vector<double> mu;
  if (o->has("weights")) {
    Result<std::string> text = o->required("weights");
    if (!text) return Error{text.error()};
    Result<std::vector<double>> w = parse_number_list(*text, "--weights");
    if (!w) return Error{w.error()};
    Result<Solution> sol = solve(*mdp, *w, *params);
    if (!sol) return Error{"--weights: " + sol.error()};
    if (Status s = check_values_finite(sol->values); !s) return Error{"--weights: " + s.error()};
    mu = mean_policy_feature_expectations(*mdp, sol->policy, mdp->start_states());
  } else {
    Result<std::string> path = o->required("demos");
    if (!path) return Error{path.error()};
    Result<Demonstrations> demos = load_demonstrations_json(*path);
    if (!demos) return Error{demos.error()};
    if (Status s = validate_demonstrations(*demos, *mdp, *path); !s) return s;
    mu = mean_trajectory_feature_sum(*mdp, *demos);
  }
  out << "{\"mu\": " << json_array<double>(mu) << ", \"feature_names\": [";
  for (size_t k = 0; k < mdp->feature_names().size(); ++k) {
    out << (k ? ", " : "") << json_string(mdp->feature_names()[k]);
  }
  out << "]}\n";
  return {};
}

}  // namespace styleirl::cli
