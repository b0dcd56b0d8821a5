#pragma once
// Exact evaluation of a deterministic policy on a deterministic MDP.
//
// V(s) = r(s) + gamma * V(succ(s)) with succ and r fixed by the policy. The policy graph is
// functional, so each state's path ends in a cycle c_0..c_{L-1}; there
//   V(c_0) = (sum_{j<L} gamma^j r(c_j)) / (1 - gamma^L)      (closed-form geometric tail)
// and every other state follows back along its path. Cost O(N), no iteration, no truncation.
//
// Order of work: peel the policy graph from its leaves (Kahn's algorithm on in-degrees), which
// leaves exactly the cycle states; value the cycles in closed form; then value the peeled states
// in reverse peeling order, when each one's successor is already known. Unlike following paths
// one pointer at a time, this keeps many independent memory reads in flight. The peeling goes
// in rounds whose states are independent of each other; from 65,536 states on, a team of
// worker_count() threads peels and values the large rounds together (docs/solver.md, step 3),
// with the same values to the bit.

#include <cstdint>
#include <span>
#include <vector>

#include "core/mdp/mdp.h"
#include "core/solve/policy.h"
#include "core/solve/value_growth.h"
#include "core/util/large_allocator.h"

namespace styleirl {

// Arrays reused across evaluations (sized on first use). One 16-byte record per state holds
// what the peeling and back-filling read of a state, so each costs one cache miss.
//
// After an evaluation, `order` describes the policy graph it evaluated, which is what lets the
// next evaluation be incremental (evaluate_switched): order[0, peeled) is a peeling order (every
// state before its successor), order[peeled, n) the cycles, each stored contiguously from its
// lowest-numbered state, with their lengths in cycle_lengths.
struct EvaluationWorkspace {
  struct Node {
    double reward;      // reward of the chosen action
    StateId succ;       // successor under the policy
    uint32_t indegree;  // unpeeled predecessors; 0 once the state is valued

    // Takes the chosen edge's reward and successor; says whether the successor was already
    // that one (when it is for every state, the policy graph is the one last ordered).
    bool take(double edge_reward, StateId edge_next) {
      const bool same = succ == edge_next;
      reward = edge_reward;
      succ = edge_next;
      return same;
    }
  };
  LargeVector<Node> nodes;
  LargeVector<StateId> order;
  std::vector<uint32_t> cycle_lengths;
  int64_t peeled = 0;
  bool has_order = false;  // order describes the last evaluation's policy graph
  // 1 for the states that switched since the last evaluation (set by whoever switches them,
  // for evaluate_switched), 0 for all others: every evaluation leaves all of them 0.
  LargeVector<uint8_t> marks;
  // Scratch of evaluate_switched, sized to the states it re-values.
  std::vector<StateId> dirty, dirty_order, dirty_cycles;
  // Scratch of a team evaluation: the successors a member passes to their owners, and where
  // each large round of the peeling starts in order.
  LargeVector<StateId> scratch;
  std::vector<int64_t> rounds;
  // Threads of an evaluation of at least 65,536 states; 0: worker_count().
  int threads = 0;

  // Sizes (and touches) the arrays for an MDP of n states, so the first evaluation does not
  // pay for page faults.
  void prepare(int64_t n);
};

// values[s] = V^pi(s) for every state, given edge rewards (size num_edges) and a valid policy.
void evaluate_policy(const Mdp& mdp, std::span<const double> edge_rewards, const Policy& policy,
                     std::span<double> values, EvaluationWorkspace& ws);

// The second half of evaluate_policy, for callers that fill the nodes themselves and compare
// each successor with the one the node held (same_graph: all were equal). Then, if the last
// evaluation left its order (ws.has_order), the policy graph is the one it ordered, and only
// the values are recomputed along that order; otherwise evaluate_gathered runs.
void evaluate_refilled(double gamma, std::span<double> values, EvaluationWorkspace& ws,
                       bool same_graph);

// evaluate_refilled for any policy graph, for callers that fill the nodes themselves (the
// solver's improvement sweep does, while it has each chosen action at hand): ws.nodes[s] must hold
// the chosen action's reward and successor; in-degrees are counted here. With `growth` set, also
// writes into classes[s] (n bytes) each state's growth class (value_growth.h): how much its value
// rose from what `values` held at the start of the improvement sweep, which is what `values` holds
// now minus the raise the sweep left, as float bits, in each node's indegree field (zero for a
// state the sweep did not raise; every indegree is zero after an evaluation). Returns how many
// states grew; 0 without `growth`.
int64_t evaluate_gathered(double gamma, std::span<double> values, EvaluationWorkspace& ws,
                          const ValueGrowth* growth = nullptr, uint8_t* classes = nullptr);

// evaluate_gathered for a policy that differs from the last evaluated one (ws.has_order) only
// at the states with ws.marks[s] = 1, whose nodes hold their new action; `values` must hold the
// last evaluation's exact values at every other state. Re-values only the states whose path
// reaches a switched state (found in one pass over the last peeling order), with the same
// arithmetic as a full evaluation, so the values are identical to evaluate_gathered's; classes
// as there (all others get kNone). Gives up, changing no value, when more than max_dirty states
// need re-valuing: returns -1, and the caller runs evaluate_gathered (marks and raises stay as
// they were). Otherwise returns how many states grew (0 without `growth`).
int64_t evaluate_switched(double gamma, std::span<double> values, EvaluationWorkspace& ws,
                          int64_t max_dirty, const ValueGrowth* growth = nullptr,
                          uint8_t* classes = nullptr);

}  // namespace styleirl
