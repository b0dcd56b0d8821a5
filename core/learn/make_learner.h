#pragma once
// The learners by name, for the CLI and the app: "convex" (Lee & Popovic 2010, Algorithm 1),
// "projection" and "maxmargin" (Abbeel & Ng 2004).

#include <memory>
#include <string>
#include <string_view>

#include "core/learn/learner.h"

namespace styleirl {

enum class Algorithm { kConvex, kProjection, kMaxMargin };

inline constexpr Algorithm kAllAlgorithms[] = {Algorithm::kConvex, Algorithm::kProjection,
                                               Algorithm::kMaxMargin};

std::string_view to_string(Algorithm algorithm);
// "convex", "projection" or "maxmargin"; otherwise an error listing them.
Result<Algorithm> parse_algorithm(std::string_view name);

// Convex AL's hull in K dimensions has up to O(n^(K/2)) facets for n points: beyond this many
// features it cannot stay practical for the hundreds of points a style needs (measured:
// learners.md, Many features), and projection AL, the paper's advice for large K, is the one
// that scales. recommended_algorithm picks by that rule and says why.
inline constexpr int kConvexMaxFeatures = 10;
struct AlgorithmChoice {
  Algorithm algorithm;
  std::string why;
};
AlgorithmChoice recommended_algorithm(int num_features);

// Validates options (against the problem's feature count and each MDP's solver parameters)
// and makes the learner.
Result<std::unique_ptr<Learner>> make_learner(Algorithm algorithm, LearningProblem problem,
                                              const LearnerOptions& options);

}  // namespace styleirl
