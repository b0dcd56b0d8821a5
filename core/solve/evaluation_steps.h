#pragma once
// Steps shared by the full and the incremental policy evaluation (policy_evaluation.cpp,
// incremental_evaluation.cpp). Internal to core/solve.

#include <bit>
#include <cstdint>
#include <span>

#include "core/solve/policy_evaluation.h"
#include "core/solve/value_growth.h"

namespace styleirl::evaluation_steps {

using Node = EvaluationWorkspace::Node;

// Loops that walk an order and read each listed state's node prefetch the node kAhead states
// on: the order is known ahead, while the loop waits on each node and then on what it points
// to. On random policy graphs of 1 M states, valuing along an order took 5.3 instead of 7.2 ms,
// a team evaluation 15 instead of 19 ms, an incremental one's backward pass 4.3-4.8 instead of
// 5.1-6.1 ms (alternating in one process; 32 to 160 states ahead made no difference).
constexpr int64_t kAhead = 64;

// Sets values and, with growth, classes (counting the states that grew).
struct ValueSetter {
  std::span<double> values;
  const ValueGrowth* growth;
  uint8_t* classes;
  int64_t grown = 0;

  void operator()(StateId u, double value) {
    if (growth != nullptr) {
      const uint8_t c = growth->classify(values[u], value);
      classes[u] = c;
      grown += c != ValueGrowth::kNone;
    }
    values[u] = value;
  }
  // V(u) = r(u) + gamma V(succ(u)), once the successor is valued: the one formula every
  // evaluation uses off the cycles' first states, so all of them agree to the bit.
  void from_successor(const Node* node, double gamma, StateId u) {
    (*this)(u, node[u].reward + gamma * values[node[u].succ]);
  }
};

// Values the cycle through `head`: V(c_0) = sum_{j<L} gamma^j r(c_j) / (1 - gamma^L) at
// c_0 = head, then the rest backwards from c_{L-1}. Writes c_0 .. c_{L-1} to out, zeroes their
// in-degrees, returns L. Both evaluations value every cycle from its lowest-numbered state, so
// they compute the same values.
inline int64_t value_cycle(double gamma, StateId head, Node* node, StateId* out, ValueSetter& set) {
  double sum = 0.0, discount = 1.0;
  int64_t len = 0;
  StateId c = head;
  do {
    out[len++] = c;
    sum += discount * node[c].reward;
    discount *= gamma;
    c = node[c].succ;
  } while (c != head);
  set(head, sum / (1.0 - discount));  // discount == gamma^L
  node[head].indegree = 0;
  for (int64_t j = len - 1; j >= 1; --j) {
    set.from_successor(node, gamma, out[j]);
    node[out[j]].indegree = 0;
  }
  return len;
}

// The improvement sweep left in indegree how much it raised each value (see optimal_policy.cpp):
// back to the value at the sweep's start, the growth's baseline.
inline void restore_baseline(std::span<double> values, Node& node, StateId s) {
  values[s] -= static_cast<double>(std::bit_cast<float>(node.indegree));
  node.indegree = 0;
}

}  // namespace styleirl::evaluation_steps
