#pragma once
// The optimal deterministic policy of a deterministic MDP for reward weights w (R = w . Phi,
// Lee & Popovic 2010, Eq. 5), and its exact values.
//
// Method: policy iteration (Howard) with exact policy evaluation (policy_evaluation.h). Each
// improvement sweep switches a state only when another action's Q-value beats the current one
// by more than rounding (1024 ulps of the largest |V|, or the tie tolerance if smaller), so the
// policy improves strictly and iteration ends; at the end V is the optimum V* (up to rounding)
// whatever policy iteration began from, and the tie-breaking rule below picks among the
// optimal actions once, so that ties cannot make the same w yield different feature
// expectations (the paper, Section 4.3).
// Sweeps skip the states whose margin provably outlasts their successors' value growth
// (value_growth.h; docs/solver.md), which leaves most of a late or warm sweep unread.
//
// Tie-breaking (Lee & Popovic 2010, Sections 4.1 and 4.3). Let tol = tie_tolerance *
// max_e |w . Phi(e)| / (1 - gamma) (a bound on |V|); the actions whose Q*(s, a) >= V*(s) - tol
// are optimal (Q* and V* of the optimum, not of the returned policy: the set does not depend
// on the picks). Among the policies that take only optimal actions, the solver returns the
// one whose feature expectations are lexicographically largest in feature_priority order
// (features not listed follow in index order), from every state at once; equal in every
// feature, the lowest action index. This is a vertex of the hull of the optimal policies' mu,
// never a point between two. It is computed by solves restricted to the actions optimal so
// far, one feature as the reward each, until no state has two candidates (lexicographic_ties.h):
// without ties they cost nothing. The returned values are that policy's own (exact), so they
// may lie below V* by up to tol / (1 - gamma) where picks chain.
//
// Warm start: pass the previous solution (solve_into with warm = true) and iteration begins at
// its policy; after a small change of w few sweeps are needed. The result is the same as a cold
// solve's: the same policy, and values equal to the bit (evaluations of one policy graph agree
// to the bit, policy_evaluation.h). (Starting from the previous values lowered by a bound on the
// reward change would skip the first evaluation, but those values steer the first sweep worse than
// exact ones: it costs one sweep more than it saves, measured.)
//
// Parallel: the reward pass and the improvement sweeps run on worker_count() threads, and so do
// evaluations of 65,536 states or more (policy_evaluation.h).

#include <atomic>
#include <span>
#include <string_view>
#include <vector>

#include "core/mdp/mdp.h"
#include "core/solve/lexicographic_ties.h"
#include "core/solve/policy.h"
#include "core/solve/policy_evaluation.h"
#include "core/util/result.h"

namespace styleirl {

struct SolveParams {
  // Relative tolerance under which two Q-values count as tied (see above). Default 1e-9:
  // well above double rounding for values up to 1e6, well below any difference a user can see.
  double tie_tolerance = 1e-9;
  // Feature indices in tie-breaking priority; empty means 0, 1, ..., K-1.
  std::vector<int> feature_priority;
  // Safety stop for the improvement loop. Policy iteration on these MDPs takes tens of sweeps.
  int max_iterations = 10000;
  // Set by another thread to stop the solve: checked before every sweep, every evaluation and
  // the tie rule (passes of 35-60 ms at 1 M states), so a cancel returns within about one
  // pass. The solve then fails with kSolveCancelled; its Solution holds a valid policy (no
  // answer: a warm start may begin from it) and the workspace stays usable.
  const std::atomic<bool>* cancel = nullptr;

  Status validate(const Mdp& mdp) const;
};

struct Solution {
  std::vector<double> weights;       // the w it is for
  Policy policy;                     // action index per state
  LargeVector<double> values;        // V(s) of that policy (exact)
  int iterations = 0;                // improvement sweeps
  int64_t states_processed = 0;      // over all sweeps: states whose Q-values were read
  int64_t states_rechecked = 0;      //   of which read again as doubles (a near-tie in floats)
  int incremental_evaluations = 0;   // evaluations that re-valued only what switches changed
  int bitmap_sweeps = 0;             // sweeps that first read one bit per successor: grew or not
  int sweeps_without_margins = 0;    // early sweeps that found best edges only (no slack, ties)
  int tie_rounds = 0;                // 1 when the tie rule's picks changed the policy, else 0
  int64_t tied_states = 0;           // states with two or more optimal actions (last round)
  int tie_solves = 0;                // restricted solves, one feature each (tie rule)
  int tie_evaluations = 0;           //   exact evaluations in them
  double tie_seconds = 0.0;          //   their time (part of improvement_seconds)
  double seconds = 0.0;              // whole solve, of which:
  double reward_seconds = 0.0;       //   computing w . Phi per edge
  double evaluation_seconds = 0.0;   //   exact policy evaluations
  double improvement_seconds = 0.0;  //   improvement sweeps and tie-breaking
};

// Reusable scratch memory: keep one per MDP across re-solves so nothing is reallocated.
struct SolveWorkspace {
  LargeVector<double> edge_rewards;
  std::vector<StateId> tied;            // the last sweep's states with a tie (rare)
  std::vector<TiePick> picks;           // the tie rule's picks that differ from the policy
  TieWorkspace tie;                     // the tie rule's restricted solves (used on ties only)
  LargeVector<uint8_t> growth_classes;  // per state: how much its value grew (value_growth.h)
  LargeVector<float> slack;             // per state: a lower bound on its margin to switching
  std::vector<uint64_t> grown_bits;     // per state, one bit: its class is not "no growth"
  EvaluationWorkspace evaluation;

  // Sizes and touches every array for mdp up front (the page faults of ~200 MB cost more than
  // a warm re-solve); solve_into does it on first use otherwise.
  void prepare(const Mdp& mdp);
};

// The error of a cancelled solve (SolveParams::cancel).
inline constexpr std::string_view kSolveCancelled = "solve cancelled";
inline bool is_cancelled(const Status& s) { return !s && s.error() == kSolveCancelled; }

// Cold solve.
Result<Solution> solve(const Mdp& mdp, std::span<const double> w, const SolveParams& params = {});

// Solve into `solution`. With warm = true, solution.policy must be a valid policy for mdp (for
// example the previous result) and iteration starts from it.
// Fails on invalid w or params (solution unchanged), or when max_iterations is reached.
Status solve_into(const Mdp& mdp, std::span<const double> w, const SolveParams& params,
                  SolveWorkspace& workspace, Solution& solution, bool warm);

}  // namespace styleirl
