#pragma once
// --priority and --tie-tolerance, as solve, mu, learn, compare and blend read them.
//
// --priority F1,F2,... names features (by name, as the MDP's feature_names spell them) or by
// index (0-based), in tie-breaking priority: among the policies optimal for w, the one whose
// feature expectations are lexicographically largest in that order (optimal_policy.h); the
// features not listed follow in index order. --tie-tolerance T (default 1e-9) is the relative
// tolerance under which two Q-values count as tied.

#include <set>
#include <span>
#include <string>

#include "app/cli/options.h"
#include "core/solve/optimal_policy.h"

namespace styleirl::cli {

inline const std::set<std::string> kSolveValued = {"priority", "tie-tolerance"};

// Errors name the option and the entry: an unknown name (listing the features), an index out
// of range, a feature listed twice, a tolerance outside [0, 1).
Result<SolveParams> read_solve_params(const Options& o, std::span<const std::string> features);

}  // namespace styleirl::cli
