#include "core/solve/rollout.h"

#include <cassert>

namespace styleirl {

Trajectory record_policy(const Mdp& mdp, const Policy& policy, StateId start, int steps) {
  assert(static_cast<int64_t>(start) < mdp.num_states() &&
         static_cast<int64_t>(policy.size()) == mdp.num_states());
  Trajectory t;
  StateId s = start;
  for (int i = 0; i < steps; ++i) {
    t.steps.push_back({s, policy[s]});
    s = mdp.next(mdp.first_edge(s) + static_cast<EdgeId>(policy[s]));
  }
  return t;
}

}  // namespace styleirl
