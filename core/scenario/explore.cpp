#include <algorithm>
#include <atomic>
#include <deque>
#include <unordered_map>

#include "core/scenario/scenario_space.h"

namespace styleirl {

namespace {

constexpr int32_t kUnseen = -1;
constexpr uint64_t kDenseVisitBound = uint64_t{1} << 25;

bool cancelled(const std::atomic<bool>* cancel) {
  return cancel && cancel->load(std::memory_order_relaxed);
}

// The states reached from the starts: keys in visit order and their edges (targets as visit
// indices) in CSR form.
struct Reached {
  std::vector<uint64_t> keys;
  std::vector<uint64_t> offsets{0};
  std::vector<SpaceEdge> edges;  // next holds the visit index
  std::vector<uint32_t> start_visits;
};

Result<Reached> reach(const ScenarioSpace& space, std::span<const uint64_t> starts,
                      BuildReport& report, const std::atomic<bool>* cancel) {
  Reached r;
  // A dense table of visit indices while it stays small (4 bytes a key), else a hash map.
  const bool dense = space.bound() <= kDenseVisitBound;
  std::vector<int32_t> visit(dense ? space.bound() : 0, kUnseen);
  std::unordered_map<uint64_t, int32_t> sparse;
  auto see = [&](uint64_t key) {
    int32_t& v = dense ? visit[key] : sparse.try_emplace(key, kUnseen).first->second;
    if (v == kUnseen) {
      v = static_cast<int32_t>(r.keys.size());
      r.keys.push_back(key);
    }
    return static_cast<uint32_t>(v);
  };
  for (uint64_t s : starts) r.start_visits.push_back(see(s));
  DropCounts dropped;
  std::vector<SpaceEdge> out;
  for (size_t i = 0; i < r.keys.size(); ++i) {
    if ((i & 4095) == 0 && cancelled(cancel)) return Error{"cancelled"};
    out.clear();
    space.expand(r.keys[i], out, dropped);
    for (SpaceEdge e : out) {
      e.next = see(e.next);
      r.edges.push_back(e);
    }
    r.offsets.push_back(r.edges.size());
  }
  report.states_reached = static_cast<int64_t>(r.keys.size());
  report.actions_dropped_warp = dropped.warp;
  report.actions_dropped_blocked = dropped.blocked;
  report.actions_dropped_off_map = dropped.off_map;
  return r;
}

// Keeps states with a way on: removes states left with no action, iteratively, then what the
// starts no longer reach.
std::vector<char> prune(const Reached& r) {
  const size_t n = r.keys.size();
  std::vector<uint32_t> out_degree(n), in_offsets(n + 1, 0);
  for (size_t i = 0; i < n; ++i)
    out_degree[i] = static_cast<uint32_t>(r.offsets[i + 1] - r.offsets[i]);
  for (const SpaceEdge& e : r.edges) ++in_offsets[e.next + 1];
  for (size_t i = 0; i < n; ++i) in_offsets[i + 1] += in_offsets[i];
  std::vector<uint32_t> preds(r.edges.size()), fill(in_offsets.begin(), in_offsets.end() - 1);
  for (size_t i = 0; i < n; ++i) {
    for (uint64_t e = r.offsets[i]; e < r.offsets[i + 1]; ++e) {
      preds[fill[r.edges[e].next]++] = static_cast<uint32_t>(i);
    }
  }
  std::vector<char> alive(n, 1);
  std::vector<uint32_t> queue;
  for (size_t i = 0; i < n; ++i) {
    if (out_degree[i] == 0) queue.push_back(static_cast<uint32_t>(i));
  }
  while (!queue.empty()) {
    const uint32_t s = queue.back();
    queue.pop_back();
    alive[s] = 0;
    for (uint32_t p = in_offsets[s]; p < in_offsets[s + 1]; ++p) {
      const uint32_t pred = preds[p];
      if (alive[pred] && --out_degree[pred] == 0) queue.push_back(pred);
    }
  }
  // Reachability again, through living states only.
  std::vector<char> kept(n, 0);
  for (uint32_t s : r.start_visits) {
    if (alive[s] && !kept[s]) {
      kept[s] = 1;
      queue.push_back(s);
    }
  }
  while (!queue.empty()) {
    const uint32_t s = queue.back();
    queue.pop_back();
    for (uint64_t e = r.offsets[s]; e < r.offsets[s + 1]; ++e) {
      const uint32_t t = static_cast<uint32_t>(r.edges[e].next);
      if (alive[t] && !kept[t]) {
        kept[t] = 1;
        queue.push_back(t);
      }
    }
  }
  return kept;
}

}  // namespace

Result<ExploredMdp> explore_space(const ScenarioSpace& space, std::span<const uint64_t> starts,
                                  double gamma, BuildReport& report,
                                  const std::atomic<bool>* cancel) {
  Result<Reached> reached = reach(space, starts, report, cancel);
  if (!reached) return Error{reached.error()};
  const Reached& r = *reached;
  if (cancelled(cancel)) return Error{"cancelled"};
  const std::vector<char> kept = prune(r);
  for (size_t i = 0; i < r.start_visits.size(); ++i) {
    if (!kept[r.start_visits[i]]) {
      return Error{"start " + std::to_string(i) +
                   " has no way on: every path from it ends where no clip can be played"};
    }
  }
  // Kept states in key order.
  std::vector<uint32_t> order;
  for (size_t i = 0; i < r.keys.size(); ++i) {
    if (kept[i]) order.push_back(static_cast<uint32_t>(i));
  }
  std::sort(order.begin(), order.end(),
            [&](uint32_t a, uint32_t b) { return r.keys[a] < r.keys[b]; });
  std::vector<uint32_t> id(r.keys.size(), 0);
  for (size_t k = 0; k < order.size(); ++k) id[order[k]] = static_cast<uint32_t>(k);

  const std::vector<FeatureInfo>& info = space.feature_info();
  std::vector<std::string> names;
  for (const FeatureInfo& f : info) names.push_back(f.name);
  MdpBuilder builder(names);
  builder.set_gamma(gamma);
  int64_t num_edges = 0;
  for (uint32_t v : order) {
    for (uint64_t e = r.offsets[v]; e < r.offsets[v + 1]; ++e) num_edges += kept[r.edges[e].next];
  }
  builder.reserve(static_cast<int64_t>(order.size()), num_edges);
  LargeVector<uint64_t> keys;
  LargeVector<uint32_t> edge_landing;
  keys.reserve(order.size());
  edge_landing.reserve(static_cast<size_t>(num_edges));
  for (size_t k = 0; k < order.size(); ++k) {
    if ((k & 4095) == 0 && cancelled(cancel)) return Error{"cancelled"};
    const uint32_t v = order[k];
    keys.push_back(r.keys[v]);
    builder.add_state();
    for (uint64_t e = r.offsets[v]; e < r.offsets[v + 1]; ++e) {
      SpaceEdge edge = r.edges[e];
      if (!kept[edge.next]) continue;
      const uint32_t next_id = id[edge.next];
      edge.next = r.keys[edge.next];
      space.features(r.keys[v], edge, builder.add_action(next_id));
      edge_landing.push_back(edge.landing);
    }
  }
  for (uint32_t s : r.start_visits) builder.add_start_state(id[s]);
  Result<Mdp> mdp = builder.build();
  if (!mdp) return Error{"the scenario's MDP is invalid (a builder bug): " + mdp.error()};
  report.states = mdp->num_states();
  report.actions = mdp->num_edges();
  report.states_pruned = report.states_reached - report.states;
  return ExploredMdp{std::move(*mdp), std::move(keys), std::move(edge_landing)};
}

}  // namespace styleirl
