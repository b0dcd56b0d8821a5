#pragma once
// Edge rewards R(s, a) = w . Phi(s, a) (Lee & Popovic 2010, Eq. 5), computed once per weight
// vector and reused by every sweep of a solve.

#include <span>

#include "core/mdp/mdp.h"

namespace styleirl {

// Checks that w has one finite entry per feature of mdp.
Status validate_weights(const Mdp& mdp, std::span<const double> w);

// How the dot products are computed. Every kernel adds the products in the same order (even
// features in one sum, odd ones in another, then the two), so all give the same rewards to the
// bit; kAuto takes the widest one this CPU has (AVX2, else SSE2 on x86-64, else plain C++).
enum class RewardKernel { kAuto, kPortable };

// out[e] = sum_k w[k] * Phi(e)[k], accumulated in double. out.size() must be num_edges().
// Parallel over edges. Returns max_e |out[e]|.
double compute_rewards(const Mdp& mdp, std::span<const double> w, std::span<double> out,
                       RewardKernel kernel = RewardKernel::kAuto);

// The same pass over a range of edges, on the calling thread, for callers that interleave it
// with their own work (the solver picks each state's start action while its rewards are still
// in cache): out[e] for e in [begin, end), with the bits compute_rewards gives them; returns the
// largest |out[e]| there (0 for an empty range). w must be validated, and outlive this object.
class RewardRange {
 public:
  RewardRange(const Mdp& mdp, std::span<const double> w, RewardKernel kernel = RewardKernel::kAuto);
  double operator()(int64_t begin, int64_t end, double* out) const {
    return fn_(phi_, w_, k_, begin, end, out + begin);
  }

  // Writes the reward of edge e to out[e - begin].
  using Fn = double (*)(const float* phi, const double* w, int k, int64_t begin, int64_t end,
                        double* out);

 private:
  Fn fn_;
  const float* phi_;
  const double* w_;
  int k_;
};

}  // namespace styleirl
