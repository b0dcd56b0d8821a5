// evaluate_switched (policy_evaluation.h): re-values only the states whose path reaches a
// switched state, and rebuilds the peeling order in place (docs/solver.md, step 5).
#include <algorithm>
#include <cassert>
#include <cstring>
#include <vector>

#include "core/solve/evaluation_steps.h"
#include "core/solve/policy_evaluation.h"

namespace styleirl {

using namespace evaluation_steps;

int64_t evaluate_switched(double gamma, std::span<double> values, EvaluationWorkspace& ws,
                          int64_t max_dirty, const ValueGrowth* growth, uint8_t* classes) {
  const int64_t n = static_cast<int64_t>(values.size());
  assert(ws.has_order && static_cast<int64_t>(ws.nodes.size()) == n);
  Node* node = ws.nodes.data();
  StateId* order = ws.order.data();
  uint8_t* mark = ws.marks.data();
  const int64_t peeled = ws.peeled;
  std::vector<StateId>& dirty = ws.dirty;
  dirty.clear();

  // 1. Dirty states: switched, or leading to a dirty state along the old policy graph (which a
  // state that did not switch still follows). Cycles first: a cycle is dirty when any of its
  // states switched. Then the peeled states, successors first, so each one's successor is
  // decided before it (a switched state is dirty whatever its successor).
  int64_t at = peeled;
  for (const uint32_t len : ws.cycle_lengths) {
    uint8_t any = 0;
    for (int64_t j = at; j < at + len; ++j) any |= mark[order[j]];
    if (any) {
      if (static_cast<int64_t>(dirty.size()) + len > max_dirty) return -1;
      for (int64_t j = at; j < at + len; ++j) {
        mark[order[j]] = 1;
        dirty.push_back(order[j]);
      }
    }
    at += len;
  }
  for (int64_t i = peeled - 1; i >= 0; --i) {
    const StateId u = order[i];
    if (i >= kAhead) __builtin_prefetch(&node[order[i - kAhead]]);
    const uint8_t m = mark[u] | mark[node[u].succ];
    mark[u] = m;
    if (m) {
      if (static_cast<int64_t>(dirty.size()) == max_dirty) return -1;
      dirty.push_back(u);
    }
  }

  // 2. Drop the dirty states from the order: the clean peeled states keep their order at the
  // end of [0, peeled), the clean cycles theirs at the start of [peeled, n). In between, the
  // two blocks are contiguous: [first_clean, peeled + clean cycle states).
  int64_t w = peeled;
  for (int64_t i = peeled - 1; i >= 0; --i) {
    const StateId u = order[i];
    if (!mark[u]) order[--w] = u;
  }
  const int64_t first_clean = w;
  int64_t cycle_to = peeled, from = peeled;
  size_t kept_cycles = 0;
  for (const uint32_t len : ws.cycle_lengths) {
    if (!mark[order[from]]) {
      std::memmove(order + cycle_to, order + from, len * sizeof(StateId));
      ws.cycle_lengths[kept_cycles++] = len;
      cycle_to += len;
    }
    from += len;
  }
  ws.cycle_lengths.resize(kept_cycles);
  const int64_t clean_end = cycle_to;

  // 3. Evaluate the dirty states alone: the same peeling, with in-degrees counted over dirty
  // predecessors only; clean successors already have their (unchanged) values.
  ValueSetter set{values, growth, classes};
  if (growth != nullptr) {
    // Every state that grows is dirty: all others grew by nothing.
    std::memset(classes, ValueGrowth::kNone, static_cast<size_t>(n));
    for (const StateId u : dirty) restore_baseline(values, node[u], u);
  } else {
    for (const StateId u : dirty) node[u].indegree = 0;
  }
  for (const StateId u : dirty) {
    const StateId t = node[u].succ;
    node[t].indegree += mark[t];
  }
  std::vector<StateId>& peel = ws.dirty_order;
  peel.clear();
  for (const StateId u : dirty) {
    if (node[u].indegree == 0) peel.push_back(u);
  }
  for (size_t i = 0; i < peel.size(); ++i) {
    const StateId t = node[peel[i]].succ;
    if (mark[t] && --node[t].indegree == 0) peel.push_back(t);
  }
  // The rest lie on new cycles (all dirty: a clean state's successor is clean), each valued
  // from its lowest-numbered state as in a full evaluation.
  std::vector<StateId>& cycles = ws.dirty_cycles;
  cycles.resize(dirty.size());  // room for every dirty state
  size_t on_cycles = 0;
  std::sort(dirty.begin(), dirty.end());
  for (const StateId u : dirty) {
    if (node[u].indegree == 0) continue;
    const int64_t len = value_cycle(gamma, u, node, cycles.data() + on_cycles, set);
    on_cycles += static_cast<size_t>(len);
    ws.cycle_lengths.push_back(static_cast<uint32_t>(len));
  }
  cycles.resize(on_cycles);
  for (size_t i = peel.size(); i-- > 0;) {
    set.from_successor(node, gamma, peel[i]);
  }

  // 4. The new order: the dirty peeling order, the clean peeled states and cycles, the new
  // cycles. Every peeled state still comes before its successor: a dirty one's successor is
  // later among the dirty or anywhere among the clean, a clean one's is clean.
  const int64_t new_peeled_dirty = static_cast<int64_t>(peel.size());
  if (new_peeled_dirty != first_clean) {
    std::memmove(order + new_peeled_dirty, order + first_clean,
                 static_cast<size_t>(clean_end - first_clean) * sizeof(StateId));
  }
  std::copy(peel.begin(), peel.end(), order);
  const int64_t cycles_at = new_peeled_dirty + (clean_end - first_clean);
  assert(cycles_at + static_cast<int64_t>(cycles.size()) == n);
  std::copy(cycles.begin(), cycles.end(), order + cycles_at);
  ws.peeled = new_peeled_dirty + (peeled - first_clean);
  for (const StateId u : dirty) mark[u] = 0;
  return set.grown;
}

}  // namespace styleirl
