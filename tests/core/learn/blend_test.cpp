#include <catch2/catch.hpp>

#include <cmath>

#include "core/learn/blend.h"
#include "tests/core/learn/learn_test_util.h"

using namespace styleirl;

TEST_CASE("blending interpolates unit styles and normalizes", "[learn][blend]") {
  const std::vector<std::vector<double>> styles = {{1, 0}, {0, 2}};  // the second is scaled
  Result<std::vector<double>> half = blend_weights(styles, std::vector<double>{1, 1});
  REQUIRE(half.ok());
  CHECK((*half)[0] == Approx(std::sqrt(0.5)));
  CHECK((*half)[1] == Approx(std::sqrt(0.5)));
  Result<std::vector<double>> all_first = blend_weights(styles, std::vector<double>{3, 0});
  REQUIRE(all_first.ok());
  CHECK(*all_first == std::vector<double>{1, 0});
  // Coefficients are normalized: (0.25, 0.75) and (1, 3) blend the same.
  CHECK(*blend_weights(styles, std::vector<double>{0.25, 0.75}) ==
        *blend_weights(styles, std::vector<double>{1, 3}));
}

TEST_CASE("the blend's policy is the optimal policy of the blended weights", "[learn][blend]") {
  const Mdp m = testing::random_mdp(50, 4, 3, 8);
  const std::vector<std::vector<double>> styles = {{0.6, -0.8, 0}, {0, 0.6, 0.8}};
  Result<Solution> s = solve_blend(m, styles, std::vector<double>{0.3, 0.7});
  REQUIRE(s.ok());
  Result<Solution> direct = solve(m, *blend_weights(styles, std::vector<double>{0.3, 0.7}));
  REQUIRE(direct.ok());
  CHECK(s->policy == direct->policy);
}

TEST_CASE("invalid blends are clear errors", "[learn][blend]") {
  const std::vector<std::vector<double>> two = {{1, 0}, {0, 1}};
  auto error_of = [](std::vector<std::vector<double>> styles, std::vector<double> c) {
    Result<std::vector<double>> w = blend_weights(styles, c);
    REQUIRE(!w.ok());
    return w.error();
  };
  CHECK(error_of({}, {}) == "blending needs at least one style");
  CHECK(error_of(two, {1}).find("needs as many coefficients") != std::string::npos);
  CHECK(error_of(two, {1, std::nan("")}).find("blend coefficient 1 must be a finite number >= 0") ==
        0);
  CHECK(error_of(two, {1, -1}).find("blend coefficient 1") == 0);
  CHECK(error_of(two, {0, 0}) == "blend coefficients must not all be zero");
  CHECK(error_of({{1, 0}, {1, 0, 0}}, {1, 1}).find("style 1 has 3 weights") == 0);
  CHECK(error_of({{1, 0}, {0, 0}}, {1, 1}) == "style 1 is all zero");
  CHECK(error_of({{1, 0}, {std::nan(""), 0}}, {1, 1}) == "style 1 has a non-finite weight");
  CHECK(error_of({{1, 0}, {-1, 0}}, {1, 1}).find("cancels out") != std::string::npos);
}
