#include <chrono>

#include "app/cli/cli.h"
#include "app/cli/json_output.h"
#include "app/cli/options.h"
#include "app/cli/output_checks.h"
#include "core/mdp/mdp_binary.h"
#include "core/mdp/mdp_json.h"

namespace styleirl::cli {

// Reads an MDP in either format (chosen by its first bytes) and writes it in the format --to
// names (binary by default). Prints {"states", "actions", "features", "to", "read_seconds",
// "write_seconds"}.
Status run_convert(const std::vector<std::string>& args, std::ostream& out) {
  Result<Options> o = Options::parse(args, {"mdp", "out", "to"});
  if (!o) return Error{o.error()};
  Result<std::string> in_path = o->required("mdp");
  if (!in_path) return Error{in_path.error()};
  Result<std::string> out_path = o->required("out");
  if (!out_path) return Error{out_path.error()};
  Result<std::optional<std::string>> to = o->single("to");
  if (!to) return Error{to.error()};
  const std::string format = to->value_or("binary");
  if (format != "binary" && format != "json") {
    return usage_error("--to must be binary or json, got '" + format + "'");
  }
  if (Status s = refuse_output_onto_inputs(*out_path, {*in_path}); !s) return s;
  using Clock = std::chrono::steady_clock;
  const Clock::time_point t0 = Clock::now();
  Result<Mdp> mdp = load_mdp(*in_path);
  if (!mdp) return Error{mdp.error()};
  const Clock::time_point t1 = Clock::now();
  Status written =
      format == "binary" ? save_mdp_binary(*mdp, *out_path) : save_mdp_json(*mdp, *out_path);
  if (!written) return written;
  const Clock::time_point t2 = Clock::now();
  out << "{\"states\": " << mdp->num_states() << ", \"actions\": " << mdp->num_edges()
      << ", \"features\": " << mdp->num_features() << ", \"to\": " << json_string(format)
      << ", \"read_seconds\": " << std::chrono::duration<double>(t1 - t0).count()
      << ", \"write_seconds\": " << std::chrono::duration<double>(t2 - t1).count() << "}\n";
  return {};
}

}  // namespace styleirl::cli
