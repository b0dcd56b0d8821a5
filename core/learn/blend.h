#pragma once
// Blending learned styles (Lee & Popovic 2010, Figure 1f): a controller between two or more
// styles is the optimal policy for an interpolation of their reward weights,
//
//   w = sum_i c_i w_i / ||sum_i c_i w_i||,   c_i >= 0, sum_i c_i = 1,
//
// each style's w_i first scaled to unit norm (learned weights are unit already; this makes
// hand-written ones comparable). The coefficients are normalized to sum 1.

#include <span>
#include <vector>

#include "core/mdp/mdp.h"
#include "core/solve/optimal_policy.h"
#include "core/util/result.h"

namespace styleirl {

// Errors: no styles, a coefficient count that differs from the style count, styles of
// different lengths, a non-finite or negative coefficient, coefficients summing to 0, a style
// that is all zero or not finite, and a blend that cancels to the zero vector.
Result<std::vector<double>> blend_weights(std::span<const std::vector<double>> styles,
                                          std::span<const double> coefficients);

// blend_weights, then the optimal policy of the blend in mdp.
Result<Solution> solve_blend(const Mdp& mdp, std::span<const std::vector<double>> styles,
                             std::span<const double> coefficients, const SolveParams& params = {});

}  // namespace styleirl
