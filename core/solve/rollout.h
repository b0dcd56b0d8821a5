#pragma once
// Rolling a deterministic policy out over a deterministic MDP: the (state, action) steps it takes,
// in the same form as a recorded example (core/mdp/trajectory.h).

#include "core/mdp/mdp.h"
#include "core/mdp/trajectory.h"
#include "core/solve/policy.h"

namespace styleirl {

// Follows `policy` from `start` for `steps` steps. Contract (asserted): start < num_states and
// policy has one valid action index per state.
Trajectory record_policy(const Mdp& mdp, const Policy& policy, StateId start, int steps);

}  // namespace styleirl
