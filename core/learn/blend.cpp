#include "core/learn/blend.h"

#include <cmath>
#include <string>

namespace styleirl {

Result<std::vector<double>> blend_weights(std::span<const std::vector<double>> styles,
                                          std::span<const double> coefficients) {
  if (styles.empty()) return Error{"blending needs at least one style"};
  if (coefficients.size() != styles.size()) {
    return Error{"blending " + std::to_string(styles.size()) +
                 " styles needs as many coefficients, got " + std::to_string(coefficients.size())};
  }
  const size_t k = styles.front().size();
  double total = 0.0;
  for (size_t i = 0; i < coefficients.size(); ++i) {
    const double c = coefficients[i];
    if (!std::isfinite(c) || c < 0.0) {
      return Error{"blend coefficient " + std::to_string(i) + " must be a finite number >= 0"};
    }
    total += c;
  }
  if (total <= 0.0) return Error{"blend coefficients must not all be zero"};
  std::vector<double> w(k, 0.0);
  for (size_t i = 0; i < styles.size(); ++i) {
    const std::vector<double>& s = styles[i];
    if (s.size() != k) {
      return Error{"style " + std::to_string(i) + " has " + std::to_string(s.size()) +
                   " weights, but style 0 has " + std::to_string(k)};
    }
    double norm = 0.0;
    for (double x : s) {
      if (!std::isfinite(x))
        return Error{"style " + std::to_string(i) + " has a non-finite weight"};
      norm += x * x;
    }
    norm = std::sqrt(norm);
    if (norm == 0.0) return Error{"style " + std::to_string(i) + " is all zero"};
    const double scale = coefficients[i] / total / norm;
    for (size_t j = 0; j < k; ++j) w[j] += scale * s[j];
  }
  double norm = 0.0;
  for (double x : w) norm += x * x;
  norm = std::sqrt(norm);
  if (!(norm > 1e-12)) {
    return Error{"the blend cancels out (the styles' weights point in opposite directions)"};
  }
  for (double& x : w) x /= norm;
  return w;
}

Result<Solution> solve_blend(const Mdp& mdp, std::span<const std::vector<double>> styles,
                             std::span<const double> coefficients, const SolveParams& params) {
  Result<std::vector<double>> w = blend_weights(styles, coefficients);
  if (!w) return Error{w.error()};
  return solve(mdp, *w, params);
}

}  // namespace styleirl
