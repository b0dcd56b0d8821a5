// The solver's warm-start contract on real scenario MDPs (core/solve/optimal_policy.h): a solve
// that reuses the workspace and starts from the policy of a solve with other weights returns
// the same policy, and the same values to the bit, as a cold solve of the same weights. The
// map styles' blends leave many exact ties (the tie rule's restricted solves), where a warm
// start once kept a different optimal policy on map_open_6m
// (and both hit the tie rule's round limit).

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "core/learn/blend.h"
#include "core/scenario/environment_json.h"
#include "core/solve/optimal_policy.h"
#include "tests/core/scenario/scenario_test_util.h"

namespace styleirl {
namespace {

// The bundled map styles' weights (assets/styles/map_{normal,playful,watchful}.style.json).
const std::vector<std::vector<double>> kMapStyles = {
    {-0.099966012161871579, 0.67870688106545096, -0.085724215811549626, -0.11178664472019181,
     -0.64835808370152737, -0.24135182862396706, -0.012619669675734291, 0.17533027390779565},
    {0.090684335470536587, 0.9587953019328378, 0.12501304183335163, -0.2270369824706692,
     0.03091231856151647, 0.012786605838513061, -0.050623444920486815, 0.04039884095659322},
    {0.038544660367164654, 0.85669173264792964, -0.074185685803857121, -0.04797100889181611,
     -0.48084089986909151, -0.074256400272888323, 0.065566105210192641, 0.12557050838768546}};

std::shared_ptr<const ScenarioMdp> shipped(const std::string& name) {
  Result<Environment> env =
      load_environment(std::string(STYLEIRL_SOURCE_DIR) + "/assets/environments/" + name);
  REQUIRE(env.ok());
  Result<std::shared_ptr<const ScenarioMdp>> m = build_scenario(*env, testing::starter_clips());
  INFO((m.ok() ? "" : m.error()));
  REQUIRE(m.ok());
  return *m;
}

std::vector<double> blend(std::vector<double> c) {
  Result<std::vector<double>> w = blend_weights(kMapStyles, c);
  REQUIRE(w.ok());
  return *w;
}

// Solves every w of the sequence warm in one workspace (the first cold) and each cold on its
// own; the policies and the values must be equal.
void check_sequence(const Mdp& mdp, const std::vector<std::vector<double>>& sequence,
                    const SolveParams& params = {}) {
  SolveWorkspace ws;
  Solution warm;
  bool first = true;
  for (const std::vector<double>& w : sequence) {
    REQUIRE(solve_into(mdp, w, params, ws, warm, !first).ok());
    first = false;
    Result<Solution> cold = solve(mdp, w, params);
    REQUIRE(cold.ok());
    int64_t differ = 0, first_differ = -1;
    double worst = 0.0;
    for (int64_t s = 0; s < mdp.num_states(); ++s) {
      if (warm.policy[s] != cold->policy[s]) {
        if (differ++ == 0) first_differ = s;
      }
      worst = std::max(worst, std::abs(warm.values[s] - cold->values[s]));
    }
    INFO("w = " << ::Catch::Detail::stringify(w) << ", first differing state " << first_differ
                << ", cold tie solves " << cold->tie_solves << ", warm " << warm.tie_solves);
    CHECK(differ == 0);
    CHECK(worst == 0.0);  // one policy graph evaluates to the same values, to the bit
  }
}

}  // namespace

TEST_CASE("warm and cold solves agree on map_open_6m along blend sweeps", "[scenario][solve]") {
  const auto m = shipped("map_open_6m.json");
  check_sequence(m->mdp(), {blend({1, 0, 0}), blend({0.5, 0.5, 0}), blend({0, 1, 0}),
                            blend({0, 0.5, 0.5}), blend({0, 0, 1}), blend({1, 0, 0})});
  // Backwards, and with jumps between far-apart weights.
  check_sequence(m->mdp(), {blend({0, 0, 1}), blend({0.25, 0.75, 0}), blend({1, 0, 0}),
                            blend({0.2, 0.4, 0.4}), blend({0, 1, 0})});
}

TEST_CASE("warm and cold solves agree on map_crates along blend sweeps", "[scenario][solve]") {
  const auto m = shipped("map_crates.json");
  check_sequence(m->mdp(), {blend({1, 0, 0}), blend({0.75, 0.25, 0}), blend({0.5, 0.5, 0}),
                            blend({0, 0.5, 0.5}), blend({1, 0, 0})});
}

TEST_CASE("warm and cold solves agree on a small map, any priority", "[scenario][solve]") {
  Result<std::shared_ptr<const ScenarioMdp>> m =
      build_scenario(testing::small_map(), testing::starter_clips());
  REQUIRE(m.ok());
  SolveParams params;
  params.feature_priority = {3, 0};
  check_sequence((*m)->mdp(),
                 {blend({1, 0, 0}), blend({0.3, 0.3, 0.4}), blend({0, 1, 0}), blend({0, 0, 1}),
                  blend({0.6, 0.4, 0})},
                 params);
}

}  // namespace styleirl
