#include "core/solve/optimal_policy.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cassert>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>

#include "core/solve/rewards.h"
#include "core/solve/value_growth.h"
#include "core/util/parallel.h"

namespace styleirl {

void SolveWorkspace::prepare(const Mdp& mdp) {
  edge_rewards.resize(mdp.num_edges());
  growth_classes.resize(mdp.num_states());
  slack.resize(mdp.num_states());
  grown_bits.resize(static_cast<size_t>((mdp.num_states() + 63) / 64));
  evaluation.prepare(mdp.num_states());
}

Status SolveParams::validate(const Mdp& mdp) const {
  if (!(tie_tolerance >= 0.0 && tie_tolerance < 1.0)) {
    return Error{"tie_tolerance must be in [0, 1)"};
  }
  if (max_iterations < 1) return Error{"max_iterations must be at least 1"};
  std::vector<bool> seen(mdp.num_features(), false);
  for (int f : feature_priority) {
    if (f < 0 || f >= mdp.num_features()) {
      return Error{"feature_priority names feature " + std::to_string(f) + ", but the MDP has " +
                   std::to_string(mdp.num_features()) + " features"};
    }
    if (seen[f]) return Error{"feature_priority lists feature " + std::to_string(f) + " twice"};
    seen[f] = true;
  }
  return {};
}

namespace {

// Full priority order: the listed features, then the rest in index order.
std::vector<int> priority_order(const SolveParams& params, int k) {
  std::vector<int> order = params.feature_priority;
  std::vector<bool> listed(k, false);
  for (int f : order) listed[f] = true;
  for (int f = 0; f < k; ++f) {
    if (!listed[f]) order.push_back(f);
  }
  return order;
}

// The largest float <= x (a lower bound must not round up). Branch-free: whether x rounds up
// is a coin toss, and a mispredicted branch in a sweep throws away the reads in flight (with a
// branch here a full sweep took 25 % longer).
inline float float_below(double x) {
  const float f = static_cast<float>(x);
  const uint32_t bits = std::bit_cast<uint32_t>(f);
  // One float down: bits - 1 above zero, bits + 1 below zero (and from -0), 0x80000001 from +0.
  const uint32_t down = bits + 2 * (bits >> 31) - 1 + (bits == 0) * 0x80000002u;
  const uint32_t rounded_up = static_cast<double>(f) > x;
  return std::bit_cast<float>(bits + rounded_up * (down - bits));
}
// c ? a : b as bit operations, for a c that is unpredictable (the compiler may branch on ?:).
inline float select(bool c, float a, float b) {
  const uint32_t mask = 0u - static_cast<uint32_t>(c);
  const uint32_t x = std::bit_cast<uint32_t>(a), y = std::bit_cast<uint32_t>(b);
  return std::bit_cast<float>(y ^ ((x ^ y) & mask));
}
// The bits of float_below(x).
inline uint32_t float_bits_below(double x) { return std::bit_cast<uint32_t>(float_below(x)); }
// The bits of the smallest float >= x, for finite x >= 0 (a float's successor is its bits + 1).
inline uint32_t float_bits_above(double x) {
  const float f = static_cast<float>(x);
  return std::bit_cast<uint32_t>(f) + (static_cast<double>(f) < x);
}

// What a sweep reads of one state's Q-values.
struct Scan {
  double current;      // Q of the chosen action
  double best;         // the largest Q
  double other;        // the largest Q of the other actions (without margins: -inf unless the
                       // best edge is another)
  uint64_t best_edge;  // the first edge with the largest Q
};

// What every sweep of one solve reads and writes.
struct SolveState {
  const Mdp& mdp;
  const double* rewards;  // per edge
  double tol;             // tie tolerance (absolute): a margin within it is a tie
  double switch_gain;     // a switch gains more than this (rounding level, at most tol)
  const ValueGrowth& growth;
  double shadow_error;  // a bound on how far a Q from the float copy lies below the exact one
  double* values;
  Policy& policy;
  float* slack;
  EvaluationWorkspace& eval;
  std::vector<StateId>& tied;       // the sweep's states with a margin within tol (ties)
  const std::atomic<bool>* cancel;  // SolveParams::cancel, checked once a block of states
};
// How one sweep goes: with margins or not; checking bounds (classes, and the grown bitmap) or
// not; reading the values' float copy (shadow) or the values only.
struct SweepPlan {
  bool margins = true;
  const uint8_t* classes = nullptr;
  const uint64_t* grown_bits = nullptr;
  double largest_growth = INFINITY;
  uint32_t* shadow = nullptr;
};
struct SweepCounts {
  int64_t switched = 0;   // states that took another action
  int64_t processed = 0;  // states whose Q-values were read
  int64_t rechecked = 0;  // of those, read again as doubles (float copy too coarse)
};

// One improvement sweep, Gauss-Seidel style: each state's value is updated in place to its
// (possibly new) action's Q under the current values, so improvements found early in the sweep
// reach later states at once. Invariant: V <= T_pi V (V never exceeds what the current policy
// earns), values only increase, so exact evaluation afterwards gives V^pi' >= V >= V^pi, strictly
// where a state switched. Workers read each other's values with relaxed atomics: a stale read is
// an older, smaller value, which keeps the invariant.
//
// Skipping settled states. slack[s] is a lower bound on s's margin, Q(s, chosen) minus the best
// other Q(s, a), under the values at the start of this sweep. Between two sweeps every Q(s, a)
// grows by gamma * the growth of V(next(s, a)) at most, which `classes` bounds (value_growth.h,
// written by the evaluation in between). So with `classes` set, the sweep first lowers slack[s]
// by gamma * bound(the largest class among s's successors), reading one byte per action; when
// the bound still exceeds tol, s provably keeps its action with no tie, and is skipped without
// reading a single value. Before that, the largest growth anywhere (largest_growth, the bound
// of the largest class) bounds every successor's: a state whose slack outlasts gamma times it
// is skipped without reading its successors at all (after a 1 % change of w, 78 % of the
// states in a warm re-solve's checked sweeps; its slack is lowered by that coarser bound).
// (Skipping only costs Gauss-Seidel some propagation; the sweep that ends iteration has
// checked every state, by bound or by its Q-values.)
// A processed state gets its exact margin as slack (0 when it switches, so it is processed next
// time); when it keeps its action with a tie (margin within tol), it goes to `tied` (which holds
// this sweep's ties only). A skipped state has no tie (its margin provably exceeds tol). So
// when a sweep switches nothing, `tied` lists every state the tie rule has to decide.
//
// The sweep also fills the evaluation's nodes (chosen reward and successor), which saves
// evaluate_gathered a pass, and leaves in each processed node's indegree field the float bits of
// how much the sweep itself raised the state's value (rounded up), from which evaluate_gathered
// recovers the value at the start of the sweep to classify the growth. (Every indegree is zero
// after an evaluation, so skipped states read as not raised.)
//
// A sweep with classes is late: it prepares an incremental evaluation (evaluate_switched). It
// raises only the values of the states that switch, so every other value stays the last
// evaluation's exact one, marks the switched states in eval.marks, and keeps eval.order intact.
// (It gives up the Gauss-Seidel raises of states that keep their action, which matter little
// once few states switch.)
//
// Without `margins` (an early sweep, where so many states switch that the next sweep cannot
// be checked), the sweep finds only each state's best edge and its current action's Q, not
// the best other Q: its loop over the edges, which waits on the value reads, has fewer
// instructions, so more reads are in flight (sweeps 10-15 % faster). It then leaves every
// slack at 0 and lists no ties, so the sweep after it must not check, and it cannot end
// iteration. (The current Q is read before that loop: if another worker raises the value
// in between, a switch may gain less than tol over the raised Q; it is still a step that
// keeps the invariant, and only sweeps with margins can end iteration.)
//
// Float values (with shadow). The Q-values are first computed from a float copy of the values,
// rounded down: half the bytes of doubles, so more of the values the sweep gathers at random
// stay in cache when other tenants crowd the shared L3 (sweeps 25-45 % faster there; on a
// quiet host no faster, where the gathers are bound by the misses a core keeps in flight). Each
// such Q is a lower bound on the exact one, at most shadow_error below it. So a switch by more
// than tol + shadow_error is one by more than tol, a margin of more than tol + shadow_error
// (less shadow_error, it is the slack) is one of more than tol, and the invariant holds with
// those lower bounds (a kept value never falls: the larger of the old value and the Q). The
// rest, near-ties (about 1 processed state in 70,000 on the benchmark MDP; over half where
// rewards differ by less than floats resolve), is left unchanged, listed, and processed again
// from the doubles after its block. A sweep without margins only switches what the floats
// decide. Every write of a value also writes its copy, so later states see the raise.
// Returns the sweep's counts.
SweepCounts improve(const SolveState& solve, const SweepPlan& plan) {
  const Mdp& mdp = solve.mdp;
  const double* r = solve.rewards;
  double* v = solve.values;
  const double tol = solve.tol;
  Policy& policy = solve.policy;
  const ValueGrowth& growth = solve.growth;
  float* slack = solve.slack;
  std::vector<StateId>& ties = solve.tied;
  const bool margins = plan.margins;
  const uint8_t* classes = plan.classes;
  const uint64_t* grown_bits = plan.grown_bits;
  const double largest_growth = plan.largest_growth;
  uint32_t* shadow = plan.shadow;
  assert(classes == nullptr || solve.eval.has_order);
  assert(margins || classes == nullptr);
  const bool late = classes != nullptr;
  const double gamma = mdp.gamma();
  const uint64_t* offsets = mdp.row_offsets().data();
  const StateId* next = mdp.next_states().data();
  EvaluationWorkspace::Node* node = solve.eval.nodes.data();
  uint8_t* mark = solve.eval.marks.data();
  std::atomic<int64_t> changed{0}, looked_at{0}, rechecked{0};
  const std::atomic<bool>* cancel = solve.cancel;
  auto stopped = [cancel] { return cancel != nullptr && cancel->load(std::memory_order_relaxed); };
  ties.clear();
  std::mutex ties_mutex;
  parallel_for(0, mdp.num_states(), [&](int64_t b, int64_t e) {
    // Whether s is skipped, in two steps that each lower slack[s] when they settle it.
    // First, without reading successors: lowers slack[s] by the largest growth anywhere and
    // returns true when that settles s (written without a branch: in a warm re-solve it settles
    // 64-81 % of the states, in no predictable pattern).
    auto settled_by_largest = [&](int64_t s) {
      const double bound = static_cast<double>(slack[s]) - gamma * largest_growth;
      const bool skip = bound > tol;
      slack[s] = select(skip, float_below(bound), slack[s]);
      return skip;
    };
    // Then by its successors' growth, for a state the largest growth did not settle.
    auto settled = [&](int64_t s) {
      if (grown_bits != nullptr) {
        uint64_t any = 0;
        for (uint64_t edge = offsets[s]; edge < offsets[s + 1]; ++edge) {
          const StateId t = next[edge];
          any |= grown_bits[t >> 6] >> (t & 63);
        }
        if ((any & 1) == 0) return slack[s] > tol;  // no successor grew: the slack stands
      }
      uint8_t top = 0;
      for (uint64_t edge = offsets[s]; edge < offsets[s + 1]; ++edge) {
        top = std::max(top, classes[next[edge]]);
      }
      const double bound = static_cast<double>(slack[s]) - gamma * growth.bound(top);
      const bool skip = bound > tol;
      slack[s] = select(skip, float_below(bound), slack[s]);
      return skip;
    };
    int64_t local = 0, count = 0;
    std::vector<StateId> local_ties;
    auto value = [v](StateId s) {
      return std::atomic_ref<double>(v[s]).load(std::memory_order_relaxed);
    };
    // Ties are rare. They are listed while a block of states is processed and copied out after
    // the block: a call inside the loop over states, even one never taken, made the compiler
    // keep the loop's pointers in memory, and the sweep 20 % slower. The tie rule
    // (lexicographic_ties.h) runs after a sweep that switches nothing, on the states listed.
    constexpr int64_t kBlock = 256;
    StateId tied[kBlock], deferred[kBlock];
    int64_t num_tied = 0, num_deferred = 0;
    auto pick_ties = [&] {
      local_ties.insert(local_ties.end(), tied, tied + num_tied);
      num_tied = 0;
    };
    // The Q-values of one state, with `read` giving a successor's value. Captures by value
    // what the loop over edges reads: through references, the relaxed atomic reads of values
    // made the compiler reload them on every edge.
    auto scan = [r, next, gamma, margins](auto read, uint64_t first, uint64_t last,
                                          uint64_t chosen) {
      // Locals, not a Scan's fields: with fields the compiler kept them in memory and branched.
      constexpr double kNone = -std::numeric_limits<double>::infinity();
      double current = 0.0, best = kNone, other = kNone;
      uint64_t best_edge = first;
      if (margins) {
        // One pass of selects, not branches (the outcome is unpredictable): the best edge,
        // the current action's Q, and the best Q of the other actions (for the margin).
        for (uint64_t edge = first; edge < last; ++edge) {
          const double q = r[edge] + gamma * read(next[edge]);
          const bool is_chosen = edge == chosen;
          current = is_chosen ? q : current;
          other = std::max(other, is_chosen ? kNone : q);
          const bool better = q > best;
          best = better ? q : best;
          best_edge = better ? edge : best_edge;
        }
      } else {
        // The best edge only; the best other Q is known when the best edge is not the chosen.
        current = r[chosen] + gamma * read(next[chosen]);
        for (uint64_t edge = first; edge < last; ++edge) {
          const double q = r[edge] + gamma * read(next[edge]);
          const bool better = q > best;
          best = better ? q : best;
          best_edge = better ? edge : best_edge;
        }
        other = best_edge == chosen ? kNone : best;
      }
      return Scan{current, best, other, best_edge};
    };
    // Writes s's outcome: its action, value (and float copy), slack, node and mark.
    auto settle = [&, r, next](StateId s, uint64_t first, uint64_t chosen, double old,
                               double updated, bool switches, float new_slack) {
      policy[s] = static_cast<int32_t>(chosen - first);
      slack[s] = new_slack;
      local += switches;
      std::atomic_ref<double>(v[s]).store(updated, std::memory_order_relaxed);
      if (shadow != nullptr) {
        std::atomic_ref<uint32_t>(shadow[s]).store(float_bits_below(updated),
                                                   std::memory_order_relaxed);
      }
      node[s].take(r[chosen], next[chosen]);
      node[s].indegree = float_bits_above(std::max(updated - old, 0.0));
      if (late) mark[s] = switches;
    };
    auto process_exact = [&, offsets, tol, gain = solve.switch_gain, value, margins](StateId s) {
      const uint64_t first = offsets[s], last = offsets[s + 1];
      uint64_t chosen = first + static_cast<uint64_t>(policy[s]);
      const double old = v[s];
      const Scan q = scan(value, first, last, chosen);
      // Early sweeps switch half the states at random: selects again.
      const bool switches = q.other > q.current + gain;
      chosen = switches ? q.best_edge : chosen;
      const double margin = q.current - q.other;
      tied[num_tied] = s;  // listed, without a branch, when its margin is within tol: a tie
      num_tied += margins && !switches && !(margin > tol);
      settle(s, first, chosen, old,
             switches ? q.best
             : late   ? old
                      : q.current,
             switches, switches || !margins ? 0.0f : float_below(margin));
    };
    auto shadow_value = [shadow](StateId s) {
      return static_cast<double>(std::bit_cast<float>(
          std::atomic_ref<uint32_t>(shadow[s]).load(std::memory_order_relaxed)));
    };
    auto process_from_floats = [&, offsets, tol, shadow_value, margins, gain = solve.switch_gain,
                                error = solve.shadow_error](StateId s) {
      const uint64_t first = offsets[s], last = offsets[s + 1];
      uint64_t chosen = first + static_cast<uint64_t>(policy[s]);
      const double old = v[s];
      const Scan q = scan(shadow_value, first, last, chosen);
      // Each Q here is at most error below the exact one (see above).
      const bool switches = q.other > q.current + error + gain;
      const double margin = q.current - q.other - error;
      const bool ambiguous = margins && !switches && !(margin > tol);
      deferred[num_deferred] = s;
      num_deferred += ambiguous;
      chosen = switches ? q.best_edge : chosen;
      // No value falls: a lower-bound Q may lie below the old value. An ambiguous state
      // keeps its value for the exact pass.
      const double kept = late || ambiguous ? old : std::max(old, q.current);
      settle(s, first, chosen, old, switches ? q.best : kept, switches,
             switches || !margins || ambiguous ? 0.0f : float_below(margin));
    };
    auto process = [&](StateId s) {
      if (shadow == nullptr) {
        process_exact(s);
      } else {
        process_from_floats(s);
      }
    };
    int64_t local_rechecked = 0;
    auto finish_block = [&] {
      for (int64_t i = 0; i < num_deferred; ++i) process_exact(deferred[i]);
      local_rechecked += num_deferred;
      num_deferred = 0;
      pick_ties();
    };
    if (classes == nullptr) {
      for (int64_t from = b; from < e; from += kBlock) {
        if (stopped()) break;  // cancelled: the sweep ends early (the solve fails)
        const int64_t to = std::min(e, from + kBlock);
        for (int64_t s = from; s < to; ++s) process(static_cast<StateId>(s));
        finish_block();
      }
      count = e - b;
    } else {
      // Each block lists the states the largest growth leaves, then checks them by their
      // successors, prefetching a listed state's successors 8 states ahead: warm re-solves'
      // sweeps 5-15 % faster than deciding each state inline (listing without the prefetch
      // was slower than inline; 8 ahead 3 % faster than 4).
      StateId left[kBlock];
      for (int64_t from = b; from < e; from += kBlock) {
        if (stopped()) break;  // cancelled: the sweep ends early (the solve fails)
        const int64_t to = std::min(e, from + kBlock);
        int64_t num_left = 0;
        for (int64_t s = from; s < to; ++s) {
          left[num_left] = static_cast<StateId>(s);
          num_left += !settled_by_largest(s);
        }
        for (int64_t i = 0; i < num_left; ++i) {
          if (i + 8 < num_left) __builtin_prefetch(&next[offsets[left[i + 8]]]);
          const StateId s = left[i];
          if (settled(s)) continue;
          process(s);
          ++count;
        }
        finish_block();
      }
    }
    changed += local;
    if (!local_ties.empty()) {
      const std::lock_guard<std::mutex> lock(ties_mutex);
      ties.insert(ties.end(), local_ties.begin(), local_ties.end());
    }
    looked_at += count;
    rechecked += local_rechecked;
  });
  return SweepCounts{changed.load(), looked_at.load(), rechecked.load()};
}

// The float copy of the values the sweeps read: float_below(values[s]) as bits, in scratch
// (grown to one entry per state if smaller), for every state or, with `only`, for those listed
// there. Returns its start.
uint32_t* fill_shadow(std::span<const double> values, LargeVector<StateId>& scratch,
                      const std::vector<StateId>* only) {
  static_assert(sizeof(StateId) == sizeof(uint32_t));
  const auto n = static_cast<int64_t>(values.size());
  if (static_cast<int64_t>(scratch.size()) < n) scratch.resize(n);
  uint32_t* shadow = scratch.data();
  if (only != nullptr) {
    for (const StateId s : *only) shadow[s] = float_bits_below(values[s]);
  } else {
    parallel_for(0, n, [&](int64_t b, int64_t e) {
      for (int64_t s = b; s < e; ++s) shadow[s] = float_bits_below(values[s]);
    });
  }
  return shadow;
}

// bits[s / 64] bit s % 64 = (classes[s] != kNone), for every state.
void mark_grown(const LargeVector<uint8_t>& classes, std::vector<uint64_t>& bits) {
  const auto n = static_cast<int64_t>(classes.size());
  parallel_for(0, static_cast<int64_t>(bits.size()), [&](int64_t b, int64_t e) {
    for (int64_t word = b; word < e; ++word) {
      uint64_t x = 0;
      const int64_t first = word * 64, count = std::min<int64_t>(64, n - first);
      for (int64_t j = 0; j < count; ++j) {
        x |= static_cast<uint64_t>(classes[first + j] != ValueGrowth::kNone) << j;
      }
      bits[word] = x;
    }
  });
}

// The rewards, the start policy and the first evaluation's nodes, in one pass over the states
// (instead of a reward pass, a pass for the start policy and one to gather its rewards): each
// block's rewards are computed, and while they are in cache, a cold solve gives each state
// the myopic action, argmax_a r(s, a) (the first of equals: a far better start than an
// arbitrary action), and every state's node gets its action's reward and successor.
// *same_graph: every successor was the one its node held (a warm re-solve's policy graph, when
// the last evaluation was of it). Returns max_e |r(e)|.
// A cancel (checked once a block) ends the pass early; the caller then fails the solve, and a
// cold one sets every action to 0 so the policy stays valid.
double start_pass(const Mdp& mdp, const RewardRange& rewards, double* r, Policy& policy,
                  bool myopic, EvaluationWorkspace& eval, bool* same_graph,
                  const std::atomic<bool>* cancel) {
  const uint64_t* offsets = mdp.row_offsets().data();
  const StateId* next = mdp.next_states().data();
  EvaluationWorkspace::Node* node = eval.nodes.data();
  std::mutex mutex;
  double max_abs = 0.0;
  bool same = true;
  parallel_for(0, mdp.num_states(), [&](int64_t b, int64_t e) {
    constexpr int64_t kBlock = 256;
    double local_max = 0.0;
    bool local_same = true;
    for (int64_t from = b; from < e; from += kBlock) {
      if (cancel != nullptr && cancel->load(std::memory_order_relaxed)) break;
      const int64_t to = std::min(e, from + kBlock);
      local_max = std::max(local_max, rewards(static_cast<int64_t>(offsets[from]),
                                              static_cast<int64_t>(offsets[to]), r));
      for (int64_t s = from; s < to; ++s) {
        assert(myopic || (policy[s] >= 0 && policy[s] < mdp.num_actions(static_cast<StateId>(s))));
        uint64_t chosen = offsets[s] + static_cast<uint64_t>(policy[s]);
        if (myopic) {
          chosen = offsets[s];
          for (uint64_t edge = offsets[s] + 1; edge < offsets[s + 1]; ++edge) {
            chosen = r[edge] > r[chosen] ? edge : chosen;
          }
          policy[s] = static_cast<int32_t>(chosen - offsets[s]);
        }
        local_same &= node[s].take(r[chosen], next[chosen]);
      }
    }
    const std::lock_guard<std::mutex> lock(mutex);
    max_abs = std::max(max_abs, local_max);
    same = same && local_same;
  });
  *same_graph = same;
  return max_abs;
}

}  // namespace

Status solve_into(const Mdp& mdp, std::span<const double> w, const SolveParams& params,
                  SolveWorkspace& ws, Solution& solution, bool warm) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  auto since = [](Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
  };
  if (Status s = validate_weights(mdp, w); !s) return s;
  if (Status s = params.validate(mdp); !s) return s;
  const int64_t n = mdp.num_states();
  assert(!warm || static_cast<int64_t>(solution.policy.size()) == n);
  solution.policy.resize(n);
  solution.values.resize(n);
  solution.evaluation_seconds = solution.improvement_seconds = 0.0;
  solution.states_processed = 0;
  solution.states_rechecked = 0;
  solution.incremental_evaluations = 0;
  solution.bitmap_sweeps = 0;
  solution.sweeps_without_margins = 0;
  solution.tie_rounds = 0;
  solution.tie_solves = 0;
  solution.tie_evaluations = 0;
  solution.tie_seconds = 0.0;

  auto t = Clock::now();
  ws.prepare(mdp);
  bool same_graph = false;
  const double max_reward =
      start_pass(mdp, RewardRange(mdp, w), ws.edge_rewards.data(), solution.policy, !warm,
                 ws.evaluation, &same_graph, params.cancel);
  const double tol = params.tie_tolerance * max_reward / (1.0 - mdp.gamma());
  const double* r = ws.edge_rewards.data();
  solution.reward_seconds = since(t);

  auto cancelled = [&] {
    return params.cancel != nullptr && params.cancel->load(std::memory_order_relaxed);
  };
  // A sweep leaves nodes, marks and raises (in the in-degree fields) for an evaluation that a
  // cancel skips: the next solve must not reuse the last order, and find every mark and
  // in-degree 0, as after an evaluation.
  auto abandon = [&] {
    ws.evaluation.has_order = false;
    std::fill(ws.evaluation.marks.begin(), ws.evaluation.marks.end(), uint8_t{0});
    for (EvaluationWorkspace::Node& node : ws.evaluation.nodes) node.indegree = 0;
    return Error{std::string(kSolveCancelled)};
  };
  if (cancelled()) {
    if (!warm) std::fill(solution.policy.begin(), solution.policy.end(), 0);
    return abandon();
  }
  {
    const auto te = Clock::now();
    evaluate_refilled(mdp.gamma(), solution.values, ws.evaluation, same_graph);
    solution.evaluation_seconds += since(te);
  }
  // Gauss-Seidel sweeps that skip every state whose margin provably outlasts its successors'
  // value growth (improve). The check reads a class per successor, which costs nearly what a
  // full sweep's value reads do once the classes (n bytes) outgrow the core's cache, and the
  // evaluation before it classifies every growth; it pays once it skips most states, so it
  // waits until a sweep switches fewer than n / 32 states. (From n / 4, an earlier rule, cold
  // solves took 15-25 % longer here: 0.5 M and 1 M states, 512 KB of L2 a core; from n / 64,
  // warm re-solves 7-14 % longer, whose first sweep switches about n / 40 after a 1 % change
  // of w; from n / 16, cold solves 5-11 % longer.)
  const std::vector<int> priority = priority_order(params, mdp.num_features());
  const int64_t check_below = n / 32;
  // Every checked sweep is late (an incremental evaluation after it): it follows a sweep that
  // switched fewer than n / 32 states, below the n / 16 at which incremental evaluations
  // stop paying. One gives up when more than n / 16 states need re-valuing (one switch at a
  // hub can reach most).
  const int64_t max_dirty = std::max<int64_t>(n / 16, 1);
  // Growth classes resolve down to a 256th of the tie tolerance; decreases up to 64 ulps of
  // the largest |V| are rounding (exact policy iteration never lowers a value).
  const double value_bound = max_reward / (1.0 - mdp.gamma());
  const double rounding = 64 * std::numeric_limits<double>::epsilon() * value_bound;
  const ValueGrowth growth(std::max({tol / 256, rounding, 1e-300}), rounding);
  // Once few states grow, a sweep first reads one bit per successor (a bitmap of n / 8 bytes,
  // which stays in the fastest caches) and looks at the classes only of states with a grown
  // successor.
  const int64_t few_grown = n / 16;
  // Sweeps read a float copy of the values first (improve), kept in the evaluation's scratch,
  // which is free between evaluations (no memory added). A value rounded down to a float is
  // less than 2^-23 |V| (or 2^-149) below it, and |V| <= value_bound: gamma times that,
  // doubled for the rounding of the sums, bounds the error of a Q. From 1e30 on (floats end
  // near 3.4e38) the sweeps read the doubles only.
  const bool use_shadow = value_bound < 1e30;
  const double shadow_error = mdp.gamma() * (0x1p-22 * value_bound + 0x1p-148);
  // The copy is stale: no sweep has filled it since the last full evaluation (which may use
  // the scratch). The sweeps keep it current, and after an incremental evaluation the states
  // it re-valued are refilled at once.
  bool shadow_stale = true;
  bool few_grew = false;
  // The last evaluation classified growth (it followed a sweep with margins that switched
  // fewer than check_below states), so the next sweep checks; and its largest growth.
  bool classified = false;
  // A switch must gain more than rounding (1024 ulps of the largest |V|), not more than tol:
  // iteration then ends at the optimum itself (up to rounding) from any start policy, so the
  // tie rule's candidates, the actions within tol of it, are the same warm or cold. (Switching
  // only for gains above tol left a policy up to tol / (1 - gamma) below the optimum that
  // depended on where iteration began; on the map scenarios, whose float features make many
  // near-ties of about tol, the candidates then differed, and the picks never settled.)
  const double switch_gain =
      std::min(tol, 1024 * std::numeric_limits<double>::epsilon() * value_bound);
  const SolveState state{mdp,
                         r,
                         tol,
                         switch_gain,
                         growth,
                         shadow_error,
                         solution.values.data(),
                         solution.policy,
                         ws.slack.data(),
                         ws.evaluation,
                         ws.tied,
                         params.cancel};
  double largest_growth = INFINITY;
  // The tie rule's picks were applied: the evaluation after them ends the solve.
  bool picked = false;
  solution.tied_states = 0;
  int64_t switched = n;
  int iterations = 0;
  while (true) {
    if (cancelled()) return abandon();
    if (iterations == params.max_iterations) {
      return Error{"policy iteration did not converge in " + std::to_string(iterations) +
                   " sweeps (raise max_iterations)"};
    }
    // The first sweep of a solve has no slack or classes of this w to go by. Once few states
    // switch, the sweep checks, and is late: the evaluation after it re-values only what those
    // switches changed (unless that turns out to be too much).
    // A sweep needs margins unless so many states switch in it that the next one will not
    // check: taken to be the case after a sweep that switched n / 8 states or more (switches
    // fall two- to fourfold a sweep there, and checks need fewer than n / 32). A warm
    // re-solve's first sweep may switch few, so it has margins.
    const bool margins = iterations > 0 ? switched < std::max<int64_t>(n / 8, 1) : warm;
    const bool check = classified;
    const bool bitmap = check && few_grew;
    solution.bitmap_sweeps += bitmap;
    solution.sweeps_without_margins += !margins;
    ++iterations;
    t = Clock::now();
    uint32_t* shadow = nullptr;
    if (use_shadow) {
      shadow = shadow_stale ? fill_shadow(solution.values, ws.evaluation.scratch, nullptr)
                            : ws.evaluation.scratch.data();
      shadow_stale = false;
    }
    const SweepCounts counts =
        improve(state, SweepPlan{margins, check ? ws.growth_classes.data() : nullptr,
                                 bitmap ? ws.grown_bits.data() : nullptr, largest_growth, shadow});
    switched = counts.switched;
    solution.states_processed += counts.processed;
    solution.states_rechecked += counts.rechecked;
    solution.improvement_seconds += since(t);
    if (cancelled()) return abandon();  // the sweep may have ended early
    if (switched == 0) {
      if (!margins) {
        // No ties listed: a sweep with margins decides (the policy is unchanged; no sweep
        // without margins follows a classifying evaluation, so nothing is classified).
        assert(!classified);
        continue;
      }
      if (ws.tied.empty()) break;
      if (cancelled()) return abandon();
      // V is optimal (up to rounding): the tie rule picks among the actions within tol of it,
      // once. Its picks may take actions up to tol below the best, which lowers values by up to
      // tol / (1 - gamma); they are not improved on again (the rule's candidates are defined by
      // the optimum, not by the values the picks leave), only evaluated.
      const auto tt = Clock::now();
      const TieStats tie_stats = lexicographic_picks(
          mdp, r, solution.values, tol, params.tie_tolerance, ws.tied, solution.policy,
          ws.evaluation, priority, ws.tie, ws.picks, params.cancel);
      solution.tied_states = tie_stats.tied;
      solution.tie_solves += tie_stats.features_used;
      solution.tie_evaluations += tie_stats.evaluations;
      solution.tie_seconds += since(tt);
      solution.improvement_seconds += since(tt);
      if (tie_stats.cancelled) return abandon();
      if (ws.picks.empty()) break;
      solution.tie_rounds = 1;
      for (const TiePick& tie : ws.picks) {
        const uint64_t edge = mdp.first_edge(tie.state) + static_cast<uint64_t>(tie.action);
        solution.policy[tie.state] = tie.action;
        ws.evaluation.nodes[tie.state].take(r[edge], mdp.next(edge));
        if (check) ws.evaluation.marks[tie.state] = 1;
      }
      switched = static_cast<int64_t>(ws.picks.size());
      picked = true;
    }
    if (cancelled()) return abandon();
    const auto te = Clock::now();
    // Growth classes only for a sweep that will check them.
    classified = switched < check_below && margins && !picked;
    const ValueGrowth* grow = classified ? &growth : nullptr;
    int64_t grown = check ? evaluate_switched(mdp.gamma(), solution.values, ws.evaluation,
                                              max_dirty, grow, ws.growth_classes.data())
                          : -1;
    if (grown >= 0) {
      ++solution.incremental_evaluations;
      if (use_shadow) fill_shadow(solution.values, ws.evaluation.scratch, &ws.evaluation.dirty);
    } else {
      shadow_stale = true;
      grown = evaluate_gathered(mdp.gamma(), solution.values, ws.evaluation, grow,
                                ws.growth_classes.data());
    }
    few_grew = grow != nullptr && grown <= few_grown;
    if (grow != nullptr) {
      uint8_t top = ValueGrowth::kNone;
      for (const uint8_t c : ws.growth_classes) top = std::max(top, c);
      largest_growth = growth.bound(top);
    }
    if (few_grew) mark_grown(ws.growth_classes, ws.grown_bits);
    solution.evaluation_seconds += since(te);
    if (picked) break;
  }
  solution.weights.assign(w.begin(), w.end());
  solution.iterations = iterations;
  solution.seconds = since(t0);
  return {};
}

Result<Solution> solve(const Mdp& mdp, std::span<const double> w, const SolveParams& params) {
  SolveWorkspace ws;
  Solution solution;
  if (Status s = solve_into(mdp, w, params, ws, solution, /*warm=*/false); !s) {
    return Error{s.error()};
  }
  return solution;
}

}  // namespace styleirl
