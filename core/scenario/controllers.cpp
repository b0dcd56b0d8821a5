#include "core/scenario/controllers.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <queue>

namespace styleirl {

namespace {

// The cost of reaching the goal from each state along the MDP's own actions (Dijkstra over the
// reversed edges), an action costing 2, or 0 when it jumps over an obstacle and jumps_free
// (without jumps_free, jump clips are not used); a large number where the goal is out of reach.
std::vector<int32_t> cost_to_goal(const ScenarioMdp& m, bool jumps_free) {
  const Mdp& mdp = m.mdp();
  const int64_t n = mdp.num_states();
  std::vector<int64_t> offsets(n + 1, 0);
  for (EdgeId e = 0; e < static_cast<EdgeId>(mdp.num_edges()); ++e) ++offsets[mdp.next(e) + 1];
  for (int64_t i = 0; i < n; ++i) offsets[i + 1] += offsets[i];
  std::vector<std::pair<StateId, EdgeId>> preds(mdp.num_edges());
  std::vector<int64_t> fill(offsets.begin(), offsets.end() - 1);
  for (StateId s = 0; s < n; ++s) {
    for (int a = 0; a < mdp.num_actions(s); ++a) {
      const EdgeId e = mdp.first_edge(s) + a;
      preds[fill[mdp.next(e)]++] = {s, e};
    }
  }
  std::vector<int32_t> dist(n, 1 << 20);
  using Item = std::pair<int32_t, StateId>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  for (StateId s = 0; s < n; ++s) {
    if (m.is_goal(s)) {
      dist[s] = 0;
      queue.push({0, s});
    }
  }
  while (!queue.empty()) {
    const auto [d, s] = queue.top();
    queue.pop();
    if (d > dist[s]) continue;
    for (int64_t p = offsets[s]; p < offsets[s + 1]; ++p) {
      const auto [from, e] = preds[p];
      const bool jump = mdp.phi(e)[4] > 0, over = mdp.phi(e)[2] > 0;
      if (jump && !jumps_free) continue;  // the other styles never jump
      const int32_t nd = d + (jumps_free && over ? 0 : 2);
      if (nd < dist[from]) {
        dist[from] = nd;
        queue.push({nd, from});
      }
    }
  }
  return dist;
}

using Score = std::function<double(StateId, int)>;

// Actions searched ahead: enough for a turn in place and a start (navigation), or a turn
// before an obstacle (maps, whose score already holds the path length to the goal).
constexpr int kNavigationLookAhead = 4, kMapLookAhead = 3, kHazardLookAhead = 5;

Score map_score(const ScenarioMdp& m, const std::string& style) {
  auto dist = std::make_shared<std::vector<int32_t>>(cost_to_goal(m, style == "playful"));
  return [&m, style, dist](StateId s, int a) {
    const Mdp& mdp = m.mdp();
    const EdgeId e = mdp.first_edge(s) + a;
    const StateId t = mdp.next(e);
    if (m.is_goal(t)) return 100.0;
    const std::span<const float> phi = mdp.phi(e);
    const LibraryClipInfo& clip = m.clip(m.action_clip(s, a));
    double score = -1.5 * (*dist)[t];
    score -= 1.5 * phi[3] + (clip.tags.stand ? 1.0 : 0.0);  // sidesteps, standing still
    if (style == "normal") score -= 3 * phi[5] + 1.0 * phi[6] + 20 * phi[4];
    if (style == "playful") score += 12 * phi[2] - (phi[4] > 0 && phi[2] == 0 ? 3 : 0);
    if (style == "watchful") score += 5 * phi[7] - 2 * phi[5] - 20 * phi[4];
    return score;
  };
}

Score navigation_score(const ScenarioMdp& m, const std::string& style) {
  return [&m, style](StateId s, int a) {
    const std::span<const float> phi = m.mdp().phi(m.mdp().first_edge(s) + a);
    const double toward = phi[0], facing = phi[2], speed = phi[6];
    if (style == "walk") return 3 * toward + 2.5 * facing - 2 * std::abs(speed - 1.2);
    if (style == "backward") return 3 * toward - 2 * facing - 2 * std::abs(speed - 0.8);
    return 3 * toward + 2.5 * facing + speed;  // run
  };
}

// Bombardment and floor (features of hazard_features.h: damaged, standing, walking, jumping,
// hazard_0, hazard_1, turn). Relaxed walks on and avoids only damage and the closest bomb;
// scared keeps as far from every bomb as it can; procrastinating stands still until a bomb
// would catch it.
Score hazard_score(const ScenarioMdp& m, const std::string& style) {
  return [&m, style](StateId s, int a) {
    const std::span<const float> phi = m.mdp().phi(m.mdp().first_edge(s) + a);
    const double damaged = phi[0], standing = phi[1], walking = phi[2], jumping = phi[3];
    const double near = phi[4] + phi[5], turn = phi[6];
    if (style == "relaxed") {
      return -30 * damaged + 0.6 * walking - 0.8 * phi[4] - 0.8 * jumping + 0.3 * turn;
    }
    if (style == "scared") return -30 * damaged - 12 * near + 0.3 * jumping - 0.2 * standing;
    return -30 * damaged + 2 * standing - 0.3 * near - 0.5 * jumping;  // procrastinating
  };
}

// The best sum of scores over the next depth actions (discounted by 0.9 a step), and the
// first action of that sequence.
std::pair<double, int> look_ahead(const ScenarioMdp& m, const Score& score, StateId s, int depth) {
  double best = -1e300;
  int best_action = 0;
  for (int a = 0; a < m.mdp().num_actions(s); ++a) {
    double v = score(s, a);
    const StateId t = m.mdp().next(m.mdp().first_edge(s) + a);
    if (depth > 1 && !m.is_goal(t)) v += 0.9 * look_ahead(m, score, t, depth - 1).first;
    if (v > best) {
      best = v;
      best_action = a;
    }
  }
  return {best, best_action};
}

}  // namespace

std::vector<std::string> scripted_styles(ScenarioKind kind) {
  if (kind == ScenarioKind::kMap) return {"normal", "playful", "watchful"};
  if (kind == ScenarioKind::kBombardment || kind == ScenarioKind::kFloor) {
    return {"relaxed", "scared", "procrastinating"};
  }
  return {"walk", "backward", "run"};
}

Result<Trajectory> run_scripted(const ScenarioMdp& m, const std::string& style, StateId start,
                                int steps) {
  const std::vector<std::string> styles = scripted_styles(m.kind());
  if (std::find(styles.begin(), styles.end(), style) == styles.end()) {
    return Error{"no scripted controller \"" + style + "\" for the " +
                 scenario_kind_name(m.kind()) + " scenario"};
  }
  const bool hazard = m.kind() == ScenarioKind::kBombardment || m.kind() == ScenarioKind::kFloor;
  const Score score = hazard                           ? hazard_score(m, style)
                      : m.kind() == ScenarioKind::kMap ? map_score(m, style)
                                                       : navigation_score(m, style);
  const int depth = hazard                           ? kHazardLookAhead
                    : m.kind() == ScenarioKind::kMap ? kMapLookAhead
                                                     : kNavigationLookAhead;
  Trajectory t;
  StateId s = start;
  for (int k = 0; k < steps && !m.is_goal(s); ++k) {
    const int best = look_ahead(m, score, s, depth).second;
    t.steps.push_back({s, best});
    s = m.mdp().next(m.mdp().first_edge(s) + best);
  }
  return t;
}

}  // namespace styleirl
