#include "app/cli/random_mdp_options.h"

#include <cstdint>

namespace styleirl::cli {

Result<RandomMdpSpec> random_mdp_spec(const Options& o, const RandomMdpSpec& defaults,
                                      int max_features) {
  RandomMdpSpec spec = defaults;
  Result<int64_t> states = o.integer("states", defaults.states, 1, 4294967295LL);
  if (!states) return Error{states.error()};
  Result<int64_t> actions = o.integer("actions", defaults.actions, 1, 100000);
  if (!actions) return Error{actions.error()};
  Result<int64_t> features = o.integer("features", defaults.features, 1, max_features);
  if (!features) return Error{features.error()};
  Result<int64_t> seed = o.integer("seed", static_cast<int64_t>(defaults.seed), 0, INT64_MAX);
  if (!seed) return Error{seed.error()};
  Result<double> gamma = o.real("gamma", defaults.gamma);
  if (!gamma) return Error{gamma.error()};
  spec.states = *states;
  spec.actions = static_cast<int>(*actions);
  spec.features = static_cast<int>(*features);
  spec.seed = static_cast<uint64_t>(*seed);
  spec.gamma = *gamma;
  // --quantize Q: features rounded to multiples of 1/Q (exact ties for the tie rule).
  Result<int64_t> quantize = o.integer("quantize", defaults.quantize, 0, 1000000);
  if (!quantize) return Error{quantize.error()};
  spec.quantize = static_cast<int>(*quantize);
  if (Status s = spec.validate(); !s) return usage_error(s.error());
  return spec;
}

}  // namespace styleirl::cli
