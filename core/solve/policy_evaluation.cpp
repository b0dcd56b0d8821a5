#include "core/solve/policy_evaluation.h"

#include <algorithm>
#include <atomic>
#include <cassert>
#include <cstring>

#include "core/solve/evaluation_steps.h"
#include "core/util/parallel.h"

namespace styleirl {

using namespace evaluation_steps;

namespace {
// Evaluations of at least kTeamBelow states run on a team of worker_count() threads, which
// peels and back-fills the rounds of at least kTeamRound states together.
constexpr int64_t kTeamBelow = int64_t{1} << 16;
constexpr int64_t kTeamRound = 4096;

// The team for n states: ws.threads (or worker_count()) threads, at most one per kTeamRound
// states (each member clears a counter for every state to count in-degrees), or 1 below
// kTeamBelow.
int team_size(const EvaluationWorkspace& ws, int64_t n) {
  if (n < kTeamBelow) return 1;
  return static_cast<int>(
      std::clamp<int64_t>(ws.threads > 0 ? ws.threads : worker_count(), 1, n / kTeamRound));
}
// A 16-bit in-degree counter kept in the team's scratch of StateIds.
typedef uint16_t __attribute__((__may_alias__)) AliasingCount;

// A team's scratch: room for each member's outbox (n StateIds in all) and, before them, for
// each member's 16-bit in-degree counts of all n states.
int64_t scratch_size(int64_t n, int members) { return std::max<int64_t>(n, (n * members + 1) / 2); }

// The values of the policy graph the last evaluation ordered, along that order: each cycle from
// its first (lowest-numbered) state, then the peeled states, successors first. The same
// arithmetic as evaluate_gathered, so the same values, without counting or peeling. Like every
// evaluation it leaves each in-degree zero (a sweep may have left its raise there).
void value_along_order(double gamma, std::span<double> values, EvaluationWorkspace& ws) {
  Node* node = ws.nodes.data();
  StateId* order = ws.order.data();
  ValueSetter set{values, nullptr, nullptr};
  int64_t at = ws.peeled;
  for (const uint32_t len : ws.cycle_lengths) {
    // Walks the cycle from its first state, rewriting the same states in the same order.
    [[maybe_unused]] const int64_t walked = value_cycle(gamma, order[at], node, order + at, set);
    assert(walked == len);
    at += len;
  }
  for (int64_t i = ws.peeled - 1; i >= 0; --i) {
    if (i >= kAhead) __builtin_prefetch(&node[order[i - kAhead]]);
    set.from_successor(node, gamma, order[i]);
    node[order[i]].indegree = 0;
  }
}
}  // namespace

void EvaluationWorkspace::prepare(int64_t n) {
  if (static_cast<int64_t>(nodes.size()) != n) has_order = false;
  nodes.resize(n);
  order.resize(n);
  marks.resize(n);
  if (const int members = team_size(*this, n); members > 1) {
    scratch.resize(scratch_size(n, members));
  }
}

void evaluate_policy(const Mdp& mdp, std::span<const double> edge_rewards, const Policy& policy,
                     std::span<double> values, EvaluationWorkspace& ws) {
  const int64_t n = mdp.num_states();
  assert(static_cast<int64_t>(policy.size()) == n);
  assert(static_cast<int64_t>(values.size()) == n);
  const double gamma = mdp.gamma();
  ws.prepare(n);
  EvaluationWorkspace::Node* node = ws.nodes.data();

  // Gather the policy's successor and reward per state (parallel), noting whether every
  // successor is the one the nodes held: then the policy graph is the one the last evaluation
  // ordered (as in a warm re-solve's first evaluation: the same policy, new rewards).
  std::atomic<bool> same_graph{true};
  parallel_for(0, n, [&](int64_t b, int64_t e) {
    bool same = true;
    for (int64_t s = b; s < e; ++s) {
      assert(policy[s] >= 0 && policy[s] < mdp.num_actions(static_cast<StateId>(s)));
      const EdgeId edge = mdp.first_edge(static_cast<StateId>(s)) + static_cast<EdgeId>(policy[s]);
      same &= node[s].take(edge_rewards[edge], mdp.next(edge));
    }
    if (!same) same_graph.store(false, std::memory_order_relaxed);
  });
  evaluate_refilled(gamma, values, ws, same_graph.load(std::memory_order_relaxed));
}

void evaluate_refilled(double gamma, std::span<double> values, EvaluationWorkspace& ws,
                       bool same_graph) {
  if (same_graph && ws.has_order) {
    value_along_order(gamma, values, ws);
  } else {
    (void)evaluate_gathered(gamma, values, ws);
  }
}

int64_t evaluate_gathered(double gamma, std::span<double> values, EvaluationWorkspace& ws,
                          const ValueGrowth* growth, uint8_t* classes) {
  const int64_t n = static_cast<int64_t>(values.size());
  assert(static_cast<int64_t>(ws.nodes.size()) == n && static_cast<int64_t>(ws.order.size()) == n);
  Node* node = ws.nodes.data();
  StateId* order = ws.order.data();
  const int members = team_size(ws, n);
  if (members > 1) ws.scratch.resize(scratch_size(n, members));
  // The scratch holds the members' 16-bit partial in-degrees first, their outboxes later (the
  // two uses are separated by barriers). The counters are read and written through a type that
  // may alias the StateIds (GCC's and Clang's may_alias), so type-based alias analysis cannot
  // reorder the two uses; packing two counters into each StateId instead was 2-10 % slower.
  StateId* outbox = ws.scratch.data();
  auto* partial_counts = reinterpret_cast<AliasingCount*>(ws.scratch.data());
  std::atomic<bool> wrapped{false};
  std::vector<ValueSetter> setters(members, ValueSetter{values, growth, classes});
  ws.rounds.clear();
  ws.cycle_lengths.clear();

  // Shared between the members, written by member 0 between barriers (or per member). Member m
  // owns the states [first_owned[m], first_owned[m + 1]).
  std::vector<int64_t> first_owned(members + 1);
  for (int m = 0; m <= members; ++m) first_owned[m] = n * m / members;
  std::vector<int64_t> unpeeled(members), next_at(members), next_count(members),
      outbox_count(members);
  int64_t round_begin = 0, peeled = 0;
  bool team_round = false;

  run_team(members, [&](int m, SpinBarrier& barrier) {
    const int64_t lo = first_owned[m], hi = first_owned[m + 1];
    // A copy of its own: written through a reference, every store to classes (a uint8_t, which
    // may alias anything) would make the compiler reload the setter's fields and store its count.
    ValueSetter set = setters[m];
    // The improvement sweep left in indegree how much it raised each value (see
    // optimal_policy.cpp): back to the value at the sweep's start, the growth's baseline; the
    // in-degree count starts from zero.
    auto clear_owned = [&](int64_t s) {
      if (growth != nullptr) {
        restore_baseline(values, node[s], static_cast<StateId>(s));
      } else {
        node[s].indegree = 0;
      }
    };
    // In-degrees. Each member counts the successors of its own states into a 16-bit array of
    // its own, then sums every member's counts of the states it owns. (Atomic increments would
    // be full memory barriers, each waiting for its cache miss.) A count that wraps, at 65,536
    // predecessors among one member's states, sends the team to the exact count below.
    if (members > 1) {
      AliasingCount* mine = partial_counts + static_cast<size_t>(m) * static_cast<size_t>(n);
      std::memset(mine, 0, static_cast<size_t>(n) * sizeof(AliasingCount));
      int64_t wraps = 0;
      for (int64_t s = lo; s < hi; ++s) wraps += ++mine[node[s].succ] == 0;
      if (wraps != 0) wrapped.store(true, std::memory_order_relaxed);
      barrier.wait();
    }
    int64_t leaves = 0;
    if (members > 1 && !wrapped.load(std::memory_order_relaxed)) {
      for (int64_t s = lo; s < hi; ++s) {
        clear_owned(s);
        uint32_t count = 0;
        for (int k = 0; k < members; ++k) {
          count += partial_counts[static_cast<size_t>(k) * static_cast<size_t>(n) +
                                  static_cast<size_t>(s)];
        }
        node[s].indegree = count;
        leaves += count == 0;
      }
    } else {
      // Exact: each member reads every state's successor and counts the predecessors of the
      // states it owns; the increments of states it does not own go to a dummy, not a branch.
      for (int64_t s = lo; s < hi; ++s) clear_owned(s);
      barrier.wait();
      uint32_t dummy = 0;
      const auto owned = static_cast<uint64_t>(hi - lo);
      for (int64_t s = 0; s < n; ++s) {
        const StateId t = node[s].succ;
        uint32_t* count = static_cast<uint64_t>(t) - static_cast<uint64_t>(lo) < owned
                              ? &node[t].indegree
                              : &dummy;
        ++*count;
      }
      for (int64_t s = lo; s < hi; ++s) leaves += node[s].indegree == 0;
    }
    next_count[m] = leaves;
    barrier.wait();
    // The leaves: round 0 of the peeling, in member order. Branch-free append: a slot is
    // written for every state and kept only when its count is zero.
    {
      int64_t at = 0;
      for (int k = 0; k < m; ++k) at += next_count[k];
      StateId* out = order + at;
      StateId spare = 0;  // the slot after this member's last leaf is the next member's
      int64_t found = 0;
      for (int64_t s = lo; s < hi; ++s) {
        *(found < leaves ? out + found : &spare) = static_cast<StateId>(s);
        found += node[s].indegree == 0;
      }
    }
    barrier.wait();
    if (m == 0) {
      for (int k = 0; k < members; ++k) {
        peeled += next_count[k];
        unpeeled[k] = first_owned[k + 1] - first_owned[k] - next_count[k];
      }
      for (int64_t k = 0, at = peeled; k < members; ++k) {
        next_at[k] = at;
        at += unpeeled[k];
      }
      team_round = peeled - round_begin >= kTeamRound;
    }
    barrier.wait();
    // Peel in rounds: round k + 1 holds the states whose last predecessor was in round k, so
    // every state's successor is in a later round (or on a cycle). Large rounds are peeled by
    // the team: each member takes a slice of the round, decrements the in-degrees of the
    // successors it owns and passes the others to their owners, which decrement them next; each
    // member lists its new leaves in a part of the unfilled order that its unpeeled states fit.
    // (Member 0 decides whether the team peels the next round: the others must not read the
    // round's bounds, which member 0 changes as soon as the team is done.)
    while (team_round) {
      const int64_t rb = round_begin, len = peeled - round_begin;
      const int64_t b = rb + len * m / members, e = rb + len * (m + 1) / members;
      StateId* out = outbox + (b - rb);
      StateId* next = order + next_at[m];
      int64_t sent = 0, found = 0;
      for (int64_t i = b; i < e; ++i) {
        const StateId t = node[order[i]].succ;
        if (t >= lo && t < hi) {
          next[found] = t;
          found += --node[t].indegree == 0;
        } else {
          out[sent++] = t;
        }
      }
      outbox_count[m] = sent;
      barrier.wait();
      for (int k = 0; k < members; ++k) {
        if (k == m) continue;
        const StateId* in = outbox + len * k / members;
        for (int64_t j = 0; j < outbox_count[k]; ++j) {
          const StateId t = in[j];
          if (t < lo || t >= hi) continue;
          next[found] = t;
          found += --node[t].indegree == 0;
        }
      }
      next_count[m] = found;
      barrier.wait();
      if (m == 0) {
        // The new round, contiguous after the last: [peeled, peeled + sum of found).
        ws.rounds.push_back(rb);
        int64_t to = peeled;
        for (int k = 0; k < members; ++k) {
          std::memmove(order + to, order + next_at[k],
                       static_cast<size_t>(next_count[k]) * sizeof(StateId));
          to += next_count[k];
          unpeeled[k] -= next_count[k];
        }
        round_begin = peeled;
        peeled = to;
        for (int64_t k = 0, at = peeled; k < members; ++k) {
          next_at[k] = at;
          at += unpeeled[k];
        }
        team_round = peeled - round_begin >= kTeamRound;
      }
      barrier.wait();
    }
    if (m == 0) {
      // The small rounds, one by one (Kahn's queue, branch-free as above).
      for (int64_t i = round_begin; i < peeled; ++i) {
        const StateId t = node[order[i]].succ;
        const uint32_t left = --node[t].indegree;
        order[peeled] = t;
        peeled += left == 0;
      }
    }
    // What is left (indegree > 0) lies on cycles. Each member lists its states on cycles, in
    // order, in its part of the scratch (the outboxes are done with); member 0 then values each
    // cycle once, from its lowest-numbered state, and records it after the peeled states.
    if (members > 1) {
      barrier.wait();
      StateId* on_cycles = outbox + lo;
      int64_t found = 0;
      for (int64_t s = lo; s < hi; ++s) {
        on_cycles[found] = static_cast<StateId>(s);
        found += node[s].indegree != 0;
      }
      next_count[m] = found;
      barrier.wait();
    }
    if (m == 0) {
      int64_t at = peeled;
      auto cycle_from = [&](StateId s) {
        if (node[s].indegree == 0) return;  // on a cycle valued already
        const int64_t len = value_cycle(gamma, s, node, order + at, set);
        ws.cycle_lengths.push_back(static_cast<uint32_t>(len));
        at += len;
      };
      if (members > 1) {
        for (int k = 0; k < members; ++k) {
          const StateId* list = outbox + first_owned[k];
          for (int64_t i = 0; i < next_count[k]; ++i) cycle_from(list[i]);
        }
      } else {
        for (int64_t s = 0; s < n; ++s) cycle_from(static_cast<StateId>(s));
      }
      assert(at == n);
      // Peeled states, successors first: the small rounds, then the large ones by the team.
      for (int64_t i = peeled - 1; i >= round_begin; --i) {
        if (i >= round_begin + kAhead) __builtin_prefetch(&node[order[i - kAhead]]);
        set.from_successor(node, gamma, order[i]);
      }
    }
    barrier.wait();
    for (size_t r = ws.rounds.size(); r-- > 0;) {
      const int64_t rb = ws.rounds[r];
      const int64_t len = (r + 1 < ws.rounds.size() ? ws.rounds[r + 1] : round_begin) - rb;
      const int64_t b = rb + len * m / members, e = rb + len * (m + 1) / members;
      for (int64_t i = b; i < e; ++i) {
        if (i + kAhead < e) __builtin_prefetch(&node[order[i + kAhead]]);
        set.from_successor(node, gamma, order[i]);
      }
      barrier.wait();
    }
    setters[m].grown = set.grown;
  });
  ws.peeled = peeled;
  ws.has_order = true;
  std::memset(ws.marks.data(), 0, ws.marks.size());
  int64_t grown = 0;
  for (const ValueSetter& set : setters) grown += set.grown;
  return grown;
}

}  // namespace styleirl
