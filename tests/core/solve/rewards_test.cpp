#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <vector>

#include "core/mdp/mdp.h"
#include "core/mdp/random_mdp.h"
#include "core/solve/rewards.h"

using namespace styleirl;

TEST_CASE("every reward kernel gives the same rewards to the bit, for every feature count",
          "[solve]") {
  // The widest kernel this CPU has (AVX2 on the project's machine) against the portable one,
  // for K = 1 to 17 (the unrolled counts, odd and even tails, the generic loop), with features
  // and weights of both signs, zeros, and magnitudes far apart, so that any other order of
  // addition, or a fused multiply-add, would show in the last bits (or in the sign of a zero).
  SplitMix64 rng(42);
  for (int k = 1; k <= 17; ++k) {
    MdpBuilder b(k);
    b.set_gamma(0.9);
    const int states = 300;
    for (int s = 0; s < states; ++s) {
      b.add_state();
      for (int a = 0; a < 3; ++a) {
        std::vector<float> phi(k);
        for (float& x : phi) {
          const uint64_t kind = rng.below(8);
          x = kind == 0 ? 0.0f
              : kind == 1
                  ? -0.0f
                  : static_cast<float>((rng.uniform() - 0.5) * std::pow(10.0, rng.below(7)));
        }
        b.add_action(static_cast<int64_t>(rng.below(states)), phi);
      }
    }
    b.add_start_state(0);
    Result<Mdp> mdp = b.build();
    REQUIRE(mdp.ok());
    std::vector<double> w(k);
    for (double& x : w)
      x = (rng.uniform() - 0.5) * std::pow(10.0, rng.below(5)) * (rng.below(6) != 0);
    std::vector<double> fast(mdp->num_edges()), portable(mdp->num_edges());
    const double max_fast = compute_rewards(*mdp, w, fast, RewardKernel::kAuto);
    const double max_portable = compute_rewards(*mdp, w, portable, RewardKernel::kPortable);
    INFO("K = " << k);
    CHECK(max_fast == max_portable);
    REQUIRE(std::memcmp(fast.data(), portable.data(), fast.size() * sizeof(double)) == 0);
  }
}
