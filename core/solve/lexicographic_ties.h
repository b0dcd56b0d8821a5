#pragma once
// The tie rule of the solver (internal to core/solve): among the policies optimal for w, the one
// whose feature expectations are lexicographically largest in the priority order (Lee & Popovic
// 2010, Sections 4.1 and 4.3: a vertex of the hull, never a point between two).
//
// Method. A_0(s) = the actions whose Q under w is within tol of the best. For each feature f in
// priority order, the MDP restricted to A(s) is solved with Phi_f as the reward (policy iteration
// that switches only the tied states, for any gain above rounding, so it ends at the restricted
// optimum itself whatever policy it starts from), and A(s) keeps the actions within tol_f of that
// optimum; tol_f = tie_tolerance * max |Phi_f| / (1 - gamma). Every A(s) is thus a function of
// the optimal values alone: a warm and a cold solve pick the same policy. A policy greedy in the
// restricted optimum is optimal from every state at once, so the result is lexicographically
// largest from every start state (and in any mean over start states or MDPs). The sequence stops as
// soon as no state has two candidates; what remains tied after the last feature has equal mu in
// every feature, and takes its lowest action index.

#include <atomic>
#include <cstdint>
#include <span>
#include <vector>

#include "core/mdp/mdp.h"
#include "core/solve/policy.h"
#include "core/solve/policy_evaluation.h"

namespace styleirl {

// A state whose tie-rule pick differs from its action.
struct TiePick {
  StateId state;
  int32_t action;
};

// Scratch of the restricted solves (sized on first use, so a solve without ties allocates
// nothing).
struct TieWorkspace {
  EvaluationWorkspace evaluation;
  LargeVector<double> values;     // V of the restricted policy under one feature
  Policy policy;                  // the restricted policy
  std::vector<StateId> states;    // states with two or more candidates
  std::vector<uint32_t> offsets;  // their candidates: cand[offsets[i], offsets[i + 1])
  std::vector<int32_t> cand;
  std::vector<StateId> all_tied;  // every state that had two or more candidates under w
};

struct TieStats {
  int features_used = 0;   // restricted solves (one per feature until no state is tied)
  int evaluations = 0;     // exact evaluations in them
  int64_t tied = 0;        // states with two or more optimal actions
  bool cancelled = false;  // the cancel flag was set: no picks, the answer is unknown
};

// Picks for the states listed in `tied` (each state's margin under w within tol; others cannot
// be tied), given values optimal for the edge rewards r (w . Phi; optimal up to rounding) and a
// policy greedy in them. `graph` is the evaluation that valued `policy` (its order, if it has
// one, and its nodes' successors describe policy's graph: the restricted solves reuse the order;
// a graph that does not match is detected and peeled afresh). `order` is the full priority
// order of the features. Writes the picks that differ from policy. cancel (may be null) is
// checked before every evaluation.
TieStats lexicographic_picks(const Mdp& mdp, const double* r, std::span<const double> values,
                             double tol, double tie_tolerance, std::span<const StateId> tied,
                             const Policy& policy, const EvaluationWorkspace& graph,
                             const std::vector<int>& order, TieWorkspace& ws,
                             std::vector<TiePick>& picks,
                             const std::atomic<bool>* cancel = nullptr);

}  // namespace styleirl
