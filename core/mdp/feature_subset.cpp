#include "core/mdp/feature_subset.h"

#include <string>
#include <vector>

namespace styleirl {

Result<Mdp> select_features(const Mdp& mdp, std::span<const int> features) {
  const int k_all = mdp.num_features();
  if (features.empty()) return Error{"no feature is selected"};
  std::vector<bool> seen(static_cast<size_t>(k_all), false);
  std::vector<std::string> names;
  for (size_t i = 0; i < features.size(); ++i) {
    const int f = features[i];
    if (f < 0 || f >= k_all) {
      return Error{"feature selection entry " + std::to_string(i) + ": index " + std::to_string(f) +
                   " is outside the MDP's " + std::to_string(k_all) + " features"};
    }
    if (seen[f]) {
      return Error{"feature selection entry " + std::to_string(i) + ": feature '" +
                   mdp.feature_names()[f] + "' is selected twice"};
    }
    seen[f] = true;
    names.push_back(mdp.feature_names()[f]);
  }
  const size_t k = features.size();
  const auto edges = static_cast<size_t>(mdp.num_edges());
  LargeVector<uint64_t> offsets(mdp.row_offsets().begin(), mdp.row_offsets().end());
  LargeVector<StateId> next(mdp.next_states().begin(), mdp.next_states().end());
  LargeVector<float> phi(edges * k);
  const std::span<const float> src = mdp.features();
  for (size_t e = 0; e < edges; ++e) {
    const float* row = src.data() + e * static_cast<size_t>(k_all);
    for (size_t j = 0; j < k; ++j) phi[e * k + j] = row[features[j]];
  }
  MdpBuilder builder(std::move(names));
  builder.set_gamma(mdp.gamma());
  for (StateId s : mdp.start_states()) builder.add_start_state(s);
  builder.adopt_arrays(std::move(offsets), std::move(next), std::move(phi));
  return builder.build();
}

}  // namespace styleirl
