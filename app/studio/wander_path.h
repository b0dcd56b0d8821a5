#pragma once
// The preview's walk over the motion graph until the scenarios' controllers can drive the
// character: from the first walking clip of the graph's largest component, `clips` clips
// chosen by a seeded random walk along its edges, staying in that component (so it never
// reaches a dead end). Deterministic for a seed on every platform (its own generator).
// Empty when the graph has no component.

#include <vector>

#include "core/motion/graph/clip_tags.h"
#include "core/motion/graph/motion_graph.h"

namespace styleirl::studio {

std::vector<int> wander_path(const MotionGraph& graph, const std::vector<ClipTags>& tags, int clips,
                             unsigned seed);

}  // namespace styleirl::studio
