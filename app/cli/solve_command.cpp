#include <fstream>

#include "app/cli/cli.h"
#include "app/cli/json_output.h"
#include "app/cli/options.h"
#include "app/cli/output_checks.h"
#include "app/cli/solve_options.h"
#include "core/mdp/mdp_binary.h"
#include "core/solve/optimal_policy.h"

namespace styleirl::cli {

Status run_solve(const std::vector<std::string>& args, std::ostream& out) {
  Result<Options> o = Options::parse(args, {"mdp", "weights", "out", "priority", "tie-tolerance"});
  if (!o) return Error{o.error()};
  Result<std::string> mdp_path = o->required("mdp");
  if (!mdp_path) return Error{mdp_path.error()};
  Result<std::string> weights_text = o->required("weights");
  if (!weights_text) return Error{weights_text.error()};
  Result<std::vector<double>> w = parse_number_list(*weights_text, "--weights");
  if (!w) return Error{w.error()};
  Result<std::optional<std::string>> out_path = o->single("out");
  if (!out_path) return Error{out_path.error()};

  if (out_path->has_value()) {
    if (Status s = refuse_output_onto_inputs(**out_path, {*mdp_path}); !s) return s;
  }

  Result<Mdp> mdp = load_mdp(*mdp_path);
  if (!mdp) return Error{mdp.error()};
  Result<SolveParams> params = read_solve_params(*o, mdp->feature_names());
  if (!params) return Error{params.error()};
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
