// `styleirl bench grid`: Convex AL's certified stop against exhaustive enumeration on small grid
// MDPs like issue 12's: 12 x 12 cells with random walls, five actions (stay, north, east,
// south, west; walls and the edge block), six features (five random rectangular regions, 1
// when the action ends in one, and a move indicator), gamma 0.95, three start states and a
// 270-step example from each. The experts are optimal for no reward:
//   noisy:  the optimal policy of a hidden unit w, with a random action one step in four;
//   walker: stays 20 steps, then walks by a shortest path to one region and stays there;
//   mixed:  each step, the action of one of two hidden styles, chosen at random.
// One JSON line: the certified run (iterations, the best one, distance, stop) and, unless
// --no-exhaustive, the run to "no open facet left" (every vertex of Co(U) found), and whether
// their answers agree.

#include <chrono>
#include <cmath>
#include <deque>
#include <memory>

#include "app/cli/cli.h"
#include "app/cli/json_output.h"
#include "app/cli/options.h"
#include "core/learn/convex_learner.h"
#include "core/learn/make_learner.h"
#include "core/mdp/random_mdp.h"
#include "core/solve/optimal_policy.h"

namespace styleirl::cli {

namespace {

constexpr int kSide = 12, kRegions = 5, kSteps = 270;
constexpr int kDx[5] = {0, 0, 1, 0, -1}, kDy[5] = {0, -1, 0, 1, 0};

struct RegionGrid {
  std::unique_ptr<Mdp> mdp;  // stable address: examples point to it
  std::vector<int> cell_of_state;
  std::vector<int> region_of_cell;  // bit r set: the cell is in region r
};

Result<RegionGrid> make_region_grid(uint64_t seed) {
  SplitMix64 rng(seed * 0x9e3779b97f4a7c15ULL + 12);
  std::vector<int> state_of_cell(kSide * kSide, -1);
  RegionGrid g;
  for (int c = 0; c < kSide * kSide; ++c) {
    if (rng.uniform() < 0.12) continue;  // a wall
    state_of_cell[c] = static_cast<int>(g.cell_of_state.size());
    g.cell_of_state.push_back(c);
  }
  g.region_of_cell.assign(kSide * kSide, 0);
  for (int r = 0; r < kRegions; ++r) {
    const int w = 2 + static_cast<int>(rng.below(3)), h = 2 + static_cast<int>(rng.below(3));
    const int x0 = static_cast<int>(rng.below(kSide - w + 1));
    const int y0 = static_cast<int>(rng.below(kSide - h + 1));
    for (int y = y0; y < y0 + h; ++y) {
      for (int x = x0; x < x0 + w; ++x) g.region_of_cell[y * kSide + x] |= 1 << r;
    }
  }
  MdpBuilder b(
      std::vector<std::string>{"region0", "region1", "region2", "region3", "region4", "move"});
  b.set_gamma(0.95);
  for (const int c : g.cell_of_state) {
    b.add_state();
    for (int a = 0; a < 5; ++a) {
      const int x = c % kSide + kDx[a], y = c / kSide + kDy[a];
      if (x < 0 || y < 0 || x >= kSide || y >= kSide || state_of_cell[y * kSide + x] < 0) continue;
      std::span<float> phi = b.add_action(state_of_cell[y * kSide + x]);
      for (int r = 0; r < kRegions; ++r)
        phi[r] = static_cast<float>((g.region_of_cell[y * kSide + x] >> r) & 1);
      phi[kRegions] = a == 0 ? 0.0f : 1.0f;
    }
  }
  const auto n = static_cast<uint64_t>(g.cell_of_state.size());
  for (int i = 0; i < 3; ++i) b.add_start_state(static_cast<int64_t>(rng.below(n)));
  Result<Mdp> mdp = b.build();
  if (!mdp) return Error{mdp.error()};
  g.mdp = std::make_unique<Mdp>(std::move(*mdp));
  return g;
}

Result<Policy> hidden_style(const Mdp& mdp, SplitMix64& rng) {
  std::vector<double> w(static_cast<size_t>(mdp.num_features()));
  double norm = 0.0;
  for (double& x : w) {
    x = 2.0 * rng.uniform() - 1.0;
    norm += x * x;
  }
  for (double& x : w) x /= std::sqrt(norm);
  Result<Solution> s = solve(mdp, w);
  if (!s) return Error{s.error()};
  return std::move(s->policy);
}

// Per state, the action of a shortest path into region r (0, stay, inside it or if none).
Policy toward_region(const RegionGrid& g, int r) {
  const Mdp& m = *g.mdp;
  const auto n = static_cast<size_t>(m.num_states());
  std::vector<int> dist(n, -1);
  std::deque<StateId> queue;
  for (StateId s = 0; s < n; ++s) {
    if ((g.region_of_cell[g.cell_of_state[s]] >> r) & 1) {
      dist[s] = 0;
      queue.push_back(s);
    }
  }
  while (!queue.empty()) {  // moves are symmetric: a breadth-first search from the region
    const StateId s = queue.front();
    queue.pop_front();
    for (int a = 0; a < m.num_actions(s); ++a) {
      const StateId t = m.next(m.first_edge(s) + static_cast<EdgeId>(a));
      if (dist[t] < 0) {
        dist[t] = dist[s] + 1;
        queue.push_back(t);
      }
    }
  }
  Policy p(n, 0);
  for (StateId s = 0; s < n; ++s) {
    for (int a = 0; a < m.num_actions(s) && dist[s] > 0; ++a) {
      const StateId t = m.next(m.first_edge(s) + static_cast<EdgeId>(a));
      if (dist[t] == dist[s] - 1) {
        p[s] = a;
        break;
      }
    }
  }
  return p;
}

Result<std::vector<Example>> grid_examples(const RegionGrid& g, const std::string& kind,
                                           uint64_t seed) {
  SplitMix64 rng(seed * 7919 + 3);
  std::vector<Policy> styles;
  if (kind == "walker") {
    styles.push_back(toward_region(g, static_cast<int>(seed % kRegions)));
  } else {
    for (int i = 0; i < (kind == "mixed" ? 2 : 1); ++i) {
      Result<Policy> p = hidden_style(*g.mdp, rng);
      if (!p) return Error{p.error()};
      styles.push_back(std::move(*p));
    }
  }
  std::vector<Example> out;
  const Mdp& m = *g.mdp;
  for (const StateId start : m.start_states()) {
    Trajectory t;
    StateId s = start;
    for (int i = 0; i < kSteps; ++i) {
      const auto actions = static_cast<uint64_t>(m.num_actions(s));
      int a = styles[rng.below(styles.size())][s];
      if (kind == "walker" && i < 20) a = 0;
      if (kind == "noisy" && rng.uniform() < 0.25) a = static_cast<int>(rng.below(actions));
      t.steps.push_back({s, a});
      s = m.next(m.first_edge(s) + static_cast<EdgeId>(a));
    }
    out.push_back({&m, std::move(t), kind});
  }
  return out;
}

}  // namespace

Status run_bench_grid(const std::vector<std::string>& args, std::ostream& out) {
  Result<Options> o = Options::parse(args, {"seed", "expert", "max-iter"}, {"no-exhaustive"});
  if (!o) return Error{o.error()};
  Result<int64_t> seed = o->integer("seed", 1, 0, 1000000000);
  if (!seed) return Error{seed.error()};
  Result<int64_t> max_iter = o->integer("max-iter", 5000, 1, 1000000);
  if (!max_iter) return Error{max_iter.error()};
  Result<std::optional<std::string>> expert = o->single("expert");
  if (!expert) return Error{expert.error()};
  const std::string kind = expert->value_or("noisy");
  if (kind != "noisy" && kind != "walker" && kind != "mixed") {
    return Error{"--expert must be noisy, walker or mixed, not '" + kind + "'"};
  }
  Result<RegionGrid> grid = make_region_grid(static_cast<uint64_t>(*seed));
  if (!grid) return Error{grid.error()};
  Result<std::vector<Example>> examples = grid_examples(*grid, kind, static_cast<uint64_t>(*seed));
  if (!examples) return Error{examples.error()};
  Result<LearningProblem> problem = LearningProblem::create(*examples);
  if (!problem) return Error{problem.error()};

  out << "{\"seed\": " << *seed << ", \"expert\": " << json_string(kind)
      << ", \"states\": " << grid->mdp->num_states() << ", \"edges\": " << grid->mdp->num_edges();
  LearnerResult runs[2];
  for (int exhaustive = 0; exhaustive < (o->flag("no-exhaustive") ? 1 : 2); ++exhaustive) {
    LearnerOptions options;
    options.stop.max_iterations = static_cast<int>(*max_iter);
    options.certified_stop = exhaustive == 0;
    Result<std::unique_ptr<Learner>> l = make_learner(Algorithm::kConvex, *problem, options);
    if (!l) return Error{l.error()};
    while ((*l)->step()) {
    }
    if ((*l)->stop_reason() == StopReason::kFailed) return Error{"convex failed: " + (*l)->error()};
    const LearnerResult& r = runs[exhaustive] = (*l)->result();
    const auto& convex = dynamic_cast<const ConvexLearner&>(**l);
    const std::string p = exhaustive ? "exhaustive_" : "certified_";
    out << ", \"" << p << "iterations\": " << r.iterations << ", \"" << p
        << "best_iteration\": " << r.best_iteration << ", \"" << p
        << "distance\": " << json_number(r.distance) << ", \"" << p
        << "stop\": " << json_string(std::string(to_string(r.stop))) << ", \"" << p
        << "certified\": " << (r.certified ? "true" : "false") << ", \"" << p
        << "seconds\": " << json_number(r.seconds) << ", \"" << p
        << "forced_saturations\": " << convex.forced_saturations() << ", \"" << p
        << "claim\": " << convex.certifying_claim() << ", \"" << p
        << "solve_seconds\": " << json_number(r.solve_seconds) << ", \"" << p
        << "tie_solves\": " << convex.oracle().tie_solves() << ", \"" << p
        << "tie_seconds\": " << json_number(convex.oracle().tie_seconds());
  }
  if (!o->flag("no-exhaustive")) {
    out << ", \"same_answer\": "
        << (std::abs(runs[0].distance - runs[1].distance) <= 1e-9 * (1.0 + runs[1].distance)
                ? "true"
                : "false");
  }
  out << "}\n";
  return {};
}

}  // namespace styleirl::cli
