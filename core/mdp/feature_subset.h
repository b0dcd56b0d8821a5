#pragma once
// The same MDP seen through fewer features: for learning a style from a chosen subset of a
// scenario's features (Lee & Popovic 2010, Section 4.2: the designer picks the features the
// style is about). States, actions, next states, gamma and starts are the source's, so any
// trajectory or policy valid in one is valid in the other; the features are the chosen columns
// of Phi, in the order given.

#include <span>

#include "core/mdp/mdp.h"
#include "core/util/result.h"

namespace styleirl {

// Fails, naming the entry, when `features` is empty, lists an index outside [0, K) or lists one
// twice. Copies the arrays (the source stays as it is): about 12 + 4 k bytes per action for k
// chosen features.
Result<Mdp> select_features(const Mdp& mdp, std::span<const int> features);

}  // namespace styleirl
