// `styleirl blend`: the controller between learned styles (Lee & Popovic 2010, Figure 1f). Each
// --style is a weight vector (as `learn` prints them); --mix gives one coefficient per style.
// Prints the blended unit weights, the blend's policy and values, and its feature expectations
// from the MDP's start states.

#include "app/cli/cli.h"
#include "app/cli/json_output.h"
#include "app/cli/options.h"
#include "app/cli/output_checks.h"
#include "app/cli/solve_options.h"
#include "core/learn/blend.h"
#include "core/mdp/mdp_binary.h"
#include "core/solve/feature_expectations.h"

namespace styleirl::cli {

Status run_blend(const std::vector<std::string>& args, std::ostream& out) {
  Result<Options> o = Options::parse(args, {"mdp", "style", "mix", "priority", "tie-tolerance"});
  if (!o) return Error{o.error()};
  Result<std::string> mdp_path = o->required("mdp");
  if (!mdp_path) return Error{mdp_path.error()};
  const std::vector<std::string> style_texts = o->all("style");
  if (style_texts.size() < 2) return usage_error("give at least two --style W1,W2,... to blend");
  std::vector<std::vector<double>> styles;
  for (size_t i = 0; i < style_texts.size(); ++i) {
    Result<std::vector<double>> w =
        parse_number_list(style_texts[i], "--style " + std::to_string(i + 1));
    if (!w) return Error{w.error()};
    styles.push_back(std::move(w).value());
  }
  std::vector<double> mix(styles.size(), 1.0 / static_cast<double>(styles.size()));
  if (Result<std::optional<std::string>> m = o->single("mix"); !m) {
    return Error{m.error()};
  } else if (m->has_value()) {
    Result<std::vector<double>> parsed = parse_number_list(**m, "--mix");
    if (!parsed) return Error{parsed.error()};
    mix = std::move(parsed).value();
  }
  Result<std::vector<double>> w = blend_weights(styles, mix);
  if (!w) return usage_error(w.error());  // styles and mix are all arguments

  Result<Mdp> mdp = load_mdp(*mdp_path);
  if (!mdp) return Error{mdp.error()};
  Result<SolveParams> params = read_solve_params(*o, mdp->feature_names());
  if (!params) return Error{params.error()};
  Result<Solution> sol = solve_blend(*mdp, styles, mix, *params);
  if (!sol) return Error{sol.error()};
  if (Status s = check_values_finite(sol->values); !s) return s;
  const std::vector<double> mu =
      mean_policy_feature_expectations(*mdp, sol->policy, mdp->start_states());
  out << "{\"weights\": " << json_array<double>(*w) << ", \"mu\": " << json_array<double>(mu)
      << ", \"policy\": ";
  write_json_array<int32_t>(out, sol->policy);
  out << ", \"values\": ";
  write_json_array<double>(out, sol->values);
  out << ", \"seconds\": " << json_number(sol->seconds) << "}\n";
  return {};
}

}  // namespace styleirl::cli
