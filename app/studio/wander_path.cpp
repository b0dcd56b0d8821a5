#include "app/studio/wander_path.h"

#include <cstdint>

namespace styleirl::studio {

namespace {

// SplitMix64: small, fast, the same sequence everywhere.
struct SplitMix {
  uint64_t state;
  uint64_t next() {
    uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
};

}  // namespace

std::vector<int> wander_path(const MotionGraph& graph, const std::vector<ClipTags>& tags, int clips,
                             unsigned seed) {
  std::vector<int> path;
  if (graph.num_components() == 0 || clips <= 0) return path;
  int start = -1;
  for (int c = 0; c < graph.num_clips(); ++c) {
    if (graph.component(c) != 0) continue;
    if (start < 0) start = c;
    if (c < static_cast<int>(tags.size()) && tags[c].walk && !tags[c].turn) {
      start = c;
      break;
    }
  }
  SplitMix rng{seed};
  path.push_back(start);
  while (static_cast<int>(path.size()) < clips) {
    std::vector<int> next;
    for (int32_t s : graph.successors(path.back())) {
      if (graph.component(s) == 0) next.push_back(s);
    }
    if (next.empty()) break;  // cannot happen inside a component; kept for safety
    path.push_back(next[rng.next() % next.size()]);
  }
  return path;
}

}  // namespace styleirl::studio
