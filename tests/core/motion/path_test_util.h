#pragma once
// Shared by the transition, foot cleanup and clip path tests: the bundled starter library
// loaded once (its takes kept), its motion graph, and the per-frame motion of joints.

#include <catch2/catch.hpp>

#include <algorithm>
#include <vector>

#include "core/motion/base/forward_kinematics.h"
#include "core/motion/graph/motion_library.h"
#include "core/motion/playback/clip_path.h"

namespace styleirl::testing {

struct LoadedLibrary {
  MotionLibrary lib;
  MotionGraph graph;  // only build_motion_graph() makes one: built in place
  LoadedLibrary(MotionLibrary l, MotionGraph g) : lib(std::move(l)), graph(std::move(g)) {}
  std::vector<ClipRange> ranges;  // one per clip, range.motion indexes lib.motions
};

inline LoadedLibrary load_library(const std::vector<std::string>& paths) {
  LibraryOptions options;
  options.keep_motions = true;
  Result<std::vector<std::string>> files = collect_motion_files(paths);
  REQUIRE(files.ok());
  MotionLibrary lib = build_library(*files, options);
  REQUIRE(lib.errors.empty());
  Result<MotionGraph> g = build_motion_graph(lib.poses);
  REQUIRE(g.ok());
  LoadedLibrary l(std::move(lib), std::move(*g));
  for (const LibraryClip& c : l.lib.clips) l.ranges.push_back(c.range);
  return l;
}

// assets/motions, loaded on first use.
inline const LoadedLibrary& starter() {
  static const LoadedLibrary l =
      load_library({std::string(STYLEIRL_SOURCE_DIR) + "/assets/motions"});
  return l;
}

// The graph's edges i -> j between clips of different takes (within a take, a path is the
// take itself and needs no blend).
inline std::vector<std::pair<int, int>> cross_take_edges(const LoadedLibrary& l) {
  std::vector<std::pair<int, int>> edges;
  for (int i = 0; i < l.graph.num_clips(); ++i) {
    for (const int32_t j : l.graph.successors(i)) {
      if (l.lib.clips[i].take != l.lib.clips[j].take) edges.emplace_back(i, j);
    }
  }
  return edges;
}

// Below this per-frame joint motion a clip stands nearly still (a breathing stand moves 3 mm a
// frame): continuity is judged against this much instead, so a 2 cm settle over a 0.2 s blend
// between two standing clips does not count as a pop.
inline constexpr double kStillStep = 0.005;

// The largest distance any joint moves from one frame to the next, over frames [first, last].
inline double max_joint_step(const Motion& m, int first, int last) {
  const size_t J = static_cast<size_t>(m.num_joints());
  const std::vector<Eigen::Vector3d> p = world_positions(m);
  double best = 0;
  for (int f = std::max(0, first); f < std::min(last, m.num_frames - 1); ++f) {
    for (size_t j = 0; j < J; ++j) {
      best = std::max(best, (p[(f + 1) * J + j] - p[f * J + j]).norm());
    }
  }
  return best;
}

// The same for a clip range of a take.
inline double max_joint_step(const Motion& take, const ClipRange& r) {
  return max_joint_step(take, r.first, r.last);
}

inline double max_root_step(const Motion& m, int first, int last) {
  double best = 0;
  for (int f = std::max(0, first); f < std::min(last, m.num_frames - 1); ++f) {
    best = std::max(best, (m.root_translations[f + 1] - m.root_translations[f]).norm());
  }
  return best;
}

// A path built twice: without and with the foot cleanup.
struct RawAndCleaned {
  ClipPath raw, cleaned;
};
inline RawAndCleaned build_raw_and_cleaned(std::span<const Motion> takes,
                                           const std::vector<PathClip>& path) {
  ClipPathParams raw;
  raw.clean_feet = false;
  Result<ClipPath> a = ClipPath::build(takes, path, raw);
  Result<ClipPath> b = ClipPath::build(takes, path);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  return {std::move(*a), std::move(*b)};
}

// measure_foot_slide() of a path against its own source clips.
inline FootSlide path_foot_slide(const ClipPath& p, bool ground_only = false) {
  return measure_foot_slide(p.motion(), p.roles(), p.contacts(), ground_only, &p.foot_reference());
}

}  // namespace styleirl::testing
