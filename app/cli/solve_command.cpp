#include <fstream>

#include "app/cli/cli.h"
#include "app/cli/json_output.h"
#include "app/cli/options.h"
#include "app/cli/output_checks.h"
#include "core/mdp/mdp_json.h"
#include "core/solve/optimal_policy.h"

namespace styleirl::cli {

namespace {

Result<SolveParams> solve_params(const Options& o) {
  SolveParams params;
  if (Result<std::optional<std::string>> p = o.single("priority"); !p) {
    return Error{p.error()};
  } else if (p->has_value()) {
    Result<std::vector<double>> list = parse_number_list(**p, "--priority");
    if (!list) return Error{list.error()};
    for (double f : *list) {
      if (f != static_cast<int>(f))
        return usage_error("--priority lists feature indices (integers)");
      for (const int seen : params.feature_priority) {
        if (seen == static_cast<int>(f)) {
          return usage_error("--priority lists feature " + std::to_string(seen) + " twice");
        }
      }
      params.feature_priority.push_back(static_cast<int>(f));
    }
  }
  Result<double> tol = o.real("tie-tolerance", params.tie_tolerance);
  if (!tol) return Error{tol.error()};
  params.tie_tolerance = *tol;
  return params;
}

}  // namespace

Status run_solve(const std::vector<std::string>& args, std::ostream& out) {
  Result<Options> o = Options::parse(args, {"mdp", "weights", "out", "priority", "tie-tolerance"});
  if (!o) return Error{o.error()};
  Result<std::string> mdp_path = o->required("mdp");
  if (!mdp_path) return Error{mdp_path.error()};
  Result<std::string> weights_text = o->required("weights");
  if (!weights_text) return Error{weights_text.error()};
  Result<std::vector<double>> w = parse_number_list(*weights_text, "--weights");
  if (!w) return Error{w.error()};
  Result<SolveParams> params = solve_params(*o);
  if (!params) return Error{params.error()};
  Result<std::optional<std::string>> out_path = o->single("out");
  if (!out_path) return Error{out_path.error()};

  if (out_path->has_value()) {
    if (Status s = refuse_output_onto_inputs(**out_path, {*mdp_path}); !s) return s;
  }

  Result<Mdp> mdp = load_mdp_json(*mdp_path);
  if (!mdp) return Error{mdp.error()};
  Result<Solution> sol = solve(*mdp, *w, *params);
  if (!sol) return Error{"--weights: " + sol.error()};
  if (Status s = check_values_finite(sol->values); !s) return Error{"--weights: " + s.error()};

  auto write = [&](std::ostream& s) {
    s << "{\"policy\": ";
    write_json_array<int32_t>(s, sol->policy);
    s << ", \"values\": ";
    write_json_array<double>(s, sol->values);
    s << ", \"seconds\": " << json_number(sol->seconds) << ", \"iterations\": " << sol->iterations
      << "}\n";
  };
  if (out_path->has_value()) {
    std::ofstream file(**out_path);
    if (!file) return Error{"cannot write " + **out_path};
    write(file);
    file.close();
    if (!file) return Error{"writing " + **out_path + " failed"};
  } else {
    write(out);
  }
  return {};
}

}  // namespace styleirl::cli
