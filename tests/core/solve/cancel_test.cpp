// Cancelling a solve (SolveParams::cancel): it stops between passes, fails with
// kSolveCancelled, and leaves a valid policy and a workspace the next solve can use.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <thread>

#include "core/mdp/random_mdp.h"
#include "core/solve/optimal_policy.h"
#include "core/solve/rewards.h"
#include "tests/core/solve/solver_test_util.h"

using namespace styleirl;
using styleirl::testing::bellman_violations;
using styleirl::testing::random_test_mdp;
using styleirl::testing::random_weights;

namespace {
bool valid_policy(const Mdp& mdp, const Policy& p) {
  for (int64_t s = 0; s < mdp.num_states(); ++s) {
    if (p[s] < 0 || p[s] >= mdp.num_actions(static_cast<StateId>(s))) return false;
  }
  return true;
}
}  // namespace

TEST_CASE("a cancelled solve fails as cancelled and leaves the workspace usable", "[solve]") {
  const Mdp mdp = random_test_mdp(200000, 8, 4, 31);
  const std::vector<double> w = random_weights(31, 4), w2 = random_weights(32, 4);
  Result<Solution> reference = solve(mdp, w2);
  REQUIRE(reference.ok());
  std::atomic<bool> cancel{false};
  SolveParams params;
  params.cancel = &cancel;
  SolveWorkspace ws;
  Solution sol;

  SECTION("a flag already set: nothing is solved") {
    cancel = true;
    const Status s = solve_into(mdp, w, params, ws, sol, /*warm=*/false);
    CHECK(is_cancelled(s));
    CHECK(valid_policy(mdp, sol.policy));
  }
  SECTION("set from another thread during the solve, then warm and cold re-solves") {
    // A first solve so the workspace holds an order and the second one is a warm re-solve.
    REQUIRE(solve_into(mdp, w2, {}, ws, sol, false).ok());
    int cancelled = 0;
    for (int delay_ms : {0, 2, 5, 10, 20}) {
      cancel = false;
      Status s;
      std::thread t([&] { s = solve_into(mdp, w, params, ws, sol, delay_ms % 2 == 0); });
      std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
      cancel = true;
      t.join();
      INFO("delay " << delay_ms << " ms");
      if (!s.ok()) {
        CHECK(is_cancelled(s));
        ++cancelled;
      }
      CHECK(valid_policy(mdp, sol.policy));
      // The workspace is usable: a warm solve from the partial policy is the cold answer.
      cancel = false;
      REQUIRE(solve_into(mdp, w2, params, ws, sol, /*warm=*/true).ok());
      CHECK(sol.policy == reference->policy);
    }
    CHECK(cancelled >= 3);  // the solve takes far longer than 20 ms
  }
}

TEST_CASE("a cancel during the tie rule's restricted solves leaves the workspace usable",
          "[solve]") {
  // Features in {0, 0.5} and a zero weight: most states tie, and the tie rule's restricted
  // solves are a large part of the solve.
  RandomMdpSpec spec;
  spec.states = 150000;
  spec.actions = 4;
  spec.features = 3;
  spec.seed = 41;
  spec.quantize = 2;
  Result<Mdp> mdp = make_random_mdp(spec);
  REQUIRE(mdp.ok());
  const std::vector<double> w{1.0, 0.0, 0.0};
  Result<Solution> reference = solve(*mdp, w);
  REQUIRE(reference.ok());
  REQUIRE(reference->tie_solves > 0);
  std::atomic<bool> cancel{false};
  SolveParams params;
  params.cancel = &cancel;
  SolveWorkspace ws;
  Solution sol;
  int cancelled = 0;
  for (int delay_ms : {1, 5, 20, 50, 100}) {
    cancel = false;
    Status s;
    std::thread t([&] { s = solve_into(*mdp, w, params, ws, sol, false); });
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    cancel = true;
    t.join();
    cancelled += is_cancelled(s);
    CHECK((s.ok() || is_cancelled(s)));
    cancel = false;
    REQUIRE(solve_into(*mdp, w, params, ws, sol, /*warm=*/true).ok());
    INFO("delay " << delay_ms << " ms");
    CHECK(sol.policy == reference->policy);
  }
  CHECK(cancelled >= 2);
}
