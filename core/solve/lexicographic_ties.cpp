#include "core/solve/lexicographic_ties.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>

#include "core/util/parallel.h"

namespace styleirl {

namespace {

constexpr double kNone = -std::numeric_limits<double>::infinity();

// A_0: the tied states' actions within tol of their best Q under w, for the states with two
// or more (the others are not tied after all). Fills ws.states, ws.offsets, ws.cand.
void optimal_candidates(const Mdp& mdp, const double* r, std::span<const double> values, double tol,
                        std::span<const StateId> tied, TieWorkspace& ws) {
  std::vector<StateId> sorted(tied.begin(), tied.end());
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  ws.states.clear();
  ws.offsets.assign(1, 0);
  ws.cand.clear();
  const double gamma = mdp.gamma();
  for (const StateId s : sorted) {
    const EdgeId first = mdp.first_edge(s);
    const int actions = mdp.num_actions(s);
    double best = kNone;
    for (int a = 0; a < actions; ++a)
      best = std::max(best, r[first + a] + gamma * values[mdp.next(first + a)]);
    const size_t start = ws.cand.size();
    for (int a = 0; a < actions; ++a) {
      if (r[first + a] + gamma * values[mdp.next(first + a)] >= best - tol) ws.cand.push_back(a);
    }
    if (ws.cand.size() - start < 2) {
      ws.cand.resize(start);
      continue;
    }
    ws.states.push_back(s);
    ws.offsets.push_back(static_cast<uint32_t>(ws.cand.size()));
  }
}

// Fills every state's node with feature f's value on its action under ws.policy; returns the
// largest |Phi_f| there and on the candidates' edges (the scale of feature f's values).
// *same_graph: every successor is the one of the graph ws.evaluation last ordered; that graph's
// nodes are `graph` (the solver's, whose order was copied) or, when null, ws.evaluation's own.
double fill_feature_nodes(const Mdp& mdp, int f, const EvaluationWorkspace::Node* graph,
                          TieWorkspace& ws, bool* same_graph) {
  EvaluationWorkspace::Node* node = ws.evaluation.nodes.data();
  const int32_t* policy = ws.policy.data();
  std::mutex mutex;
  double max_abs = 0.0;
  bool same = true;
  parallel_for(0, mdp.num_states(), [&](int64_t b, int64_t e) {
    double local = 0.0;
    bool local_same = true;
    for (int64_t s = b; s < e; ++s) {
      const EdgeId edge = mdp.first_edge(static_cast<StateId>(s)) + static_cast<EdgeId>(policy[s]);
      const double x = mdp.phi(edge)[f];
      const bool kept = node[s].take(x, mdp.next(edge));
      local_same &= graph != nullptr ? graph[s].succ == node[s].succ : kept;
      local = std::max(local, std::abs(x));
    }
    const std::lock_guard<std::mutex> lock(mutex);
    max_abs = std::max(max_abs, local);
    same = same && local_same;
  });
  *same_graph = same;
  for (size_t i = 0; i < ws.states.size(); ++i) {
    const EdgeId first = mdp.first_edge(ws.states[i]);
    for (uint32_t j = ws.offsets[i]; j < ws.offsets[i + 1]; ++j) {
      max_abs = std::max(max_abs, std::abs(static_cast<double>(mdp.phi(first + ws.cand[j])[f])));
    }
  }
  return max_abs;
}

// Q under feature f of candidate j of tied state i, from ws.values.
double feature_q(const Mdp& mdp, int f, const TieWorkspace& ws, size_t i, uint32_t j) {
  const EdgeId edge = mdp.first_edge(ws.states[i]) + static_cast<EdgeId>(ws.cand[j]);
  return static_cast<double>(mdp.phi(edge)[f]) + mdp.gamma() * ws.values[mdp.next(edge)];
}

// Policy iteration on the MDP restricted to the candidates, with Phi_f as reward: switches a
// tied state for a gain above `gain` (rounding level), so it ends; ws.values then hold the
// restricted optimum. The nodes hold Phi_f on ws.policy's edges; same_graph: the graph
// ws.evaluation last ordered, so the first evaluation only values along that order. Only tied
// states switch, so the evaluations after the first re-value only the states whose path
// reaches a switch (evaluate_switched), up to an eighth of the states; the values are the same
// to the bit as full evaluations'. Returns the number of evaluations, or -1 when cancelled.
int solve_restricted(const Mdp& mdp, int f, double gain, bool same_graph, TieWorkspace& ws,
                     const std::atomic<bool>* cancel) {
  const int64_t max_dirty = std::max<int64_t>(mdp.num_states() / 8, 1);
  int evaluations = 0;
  bool switched = true;
  for (int round = 0; round < 1000 && switched; ++round) {
    if (cancel != nullptr && cancel->load(std::memory_order_relaxed)) {
      for (const StateId s : ws.states) ws.evaluation.marks[s] = 0;
      return -1;
    }
    if (round == 0) {
      evaluate_refilled(mdp.gamma(), ws.values, ws.evaluation, same_graph);
    } else if (evaluate_switched(mdp.gamma(), ws.values, ws.evaluation, max_dirty) < 0) {
      (void)evaluate_gathered(mdp.gamma(), ws.values, ws.evaluation);
    }
    ++evaluations;
    switched = false;
    for (size_t i = 0; i < ws.states.size(); ++i) {
      const StateId s = ws.states[i];
      double best = kNone, current = kNone;
      int32_t best_action = ws.policy[s];
      for (uint32_t j = ws.offsets[i]; j < ws.offsets[i + 1]; ++j) {
        const double q = feature_q(mdp, f, ws, i, j);
        if (ws.cand[j] == ws.policy[s]) current = q;
        if (q > best) {
          best = q;
          best_action = ws.cand[j];
        }
      }
      if (best > current + gain) {
        ws.policy[s] = best_action;
        const EdgeId edge = mdp.first_edge(s) + static_cast<EdgeId>(best_action);
        ws.evaluation.nodes[s].take(mdp.phi(edge)[f], mdp.next(edge));
        ws.evaluation.marks[s] = 1;
        switched = true;
      }
    }
  }
  return evaluations;
}

// Keeps the candidates within tol_f of the restricted optimum, and the states that still have
// two or more; a state left with one takes it (ws.policy already holds it: it is optimal).
void prune(const Mdp& mdp, int f, double tol_f, TieWorkspace& ws) {
  size_t kept_states = 0;
  std::vector<uint32_t> offsets{0};
  size_t out = 0;
  for (size_t i = 0; i < ws.states.size(); ++i) {
    double best = kNone;
    for (uint32_t j = ws.offsets[i]; j < ws.offsets[i + 1]; ++j) {
      best = std::max(best, feature_q(mdp, f, ws, i, j));
    }
    const size_t start = out;
    for (uint32_t j = ws.offsets[i]; j < ws.offsets[i + 1]; ++j) {
      if (feature_q(mdp, f, ws, i, j) >= best - tol_f) ws.cand[out++] = ws.cand[j];
    }
    if (out - start < 2) {
      out = start;
      continue;
    }
    ws.states[kept_states++] = ws.states[i];
    offsets.push_back(static_cast<uint32_t>(out));
  }
  ws.states.resize(kept_states);
  ws.cand.resize(out);
  ws.offsets = std::move(offsets);
}

}  // namespace

TieStats lexicographic_picks(const Mdp& mdp, const double* r, std::span<const double> values,
                             double tol, double tie_tolerance, std::span<const StateId> tied,
                             const Policy& policy, const EvaluationWorkspace& graph,
                             const std::vector<int>& order, TieWorkspace& ws,
                             std::vector<TiePick>& picks, const std::atomic<bool>* cancel) {
  TieStats stats;
  picks.clear();
  optimal_candidates(mdp, r, values, tol, tied, ws);
  stats.tied = static_cast<int64_t>(ws.states.size());
  if (ws.states.empty()) return stats;
  ws.all_tied = ws.states;

  const int64_t n = mdp.num_states();
  ws.evaluation.prepare(n);
  ws.values.resize(n);
  ws.policy.assign(policy.begin(), policy.end());
  // The first feature's graph is the policy's, which `graph` ordered: its order is copied.
  const EvaluationWorkspace::Node* graph_nodes = nullptr;
  if (graph.has_order && static_cast<int64_t>(graph.order.size()) == n) {
    std::copy(graph.order.begin(), graph.order.end(), ws.evaluation.order.begin());
    ws.evaluation.cycle_lengths = graph.cycle_lengths;
    ws.evaluation.peeled = graph.peeled;
    ws.evaluation.has_order = true;
    graph_nodes = graph.nodes.data();
  }
  for (const int f : order) {
    bool same_graph = false;
    const double max_abs = fill_feature_nodes(mdp, f, graph_nodes, ws, &same_graph);
    graph_nodes = nullptr;  // later features: the graph ws.evaluation itself ordered last
    ++stats.features_used;
    if (max_abs == 0.0) continue;  // Phi_f is 0 on every edge that matters: all tie
    const double tol_f = tie_tolerance * max_abs / (1.0 - mdp.gamma());
    // As the solver's own switches (optimal_policy.cpp): any gain above 1024 ulps of |V_f|.
    const double gain = std::min(
        tol_f, 1024 * std::numeric_limits<double>::epsilon() * max_abs / (1 - mdp.gamma()));
    const int evaluations = solve_restricted(mdp, f, gain, same_graph, ws, cancel);
    if (evaluations < 0) {
      stats.cancelled = true;
      return stats;
    }
    stats.evaluations += evaluations;
    prune(mdp, f, tol_f, ws);
    if (ws.states.empty()) break;
  }
  // Equal in every feature: the lowest index.
  for (size_t i = 0; i < ws.states.size(); ++i) ws.policy[ws.states[i]] = ws.cand[ws.offsets[i]];
  for (const StateId s : ws.all_tied) {
    if (ws.policy[s] != policy[s]) picks.push_back({s, ws.policy[s]});
  }
  return stats;
}

}  // namespace styleirl
