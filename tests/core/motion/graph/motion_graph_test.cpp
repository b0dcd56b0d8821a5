// The motion graph: Tarjan's components against brute-force reachability, the graph's rules on
// synthetic poses, and the graph built from the real cmu_daz set.

#include <catch2/catch.hpp>

#include <random>
#include <set>

#include "core/motion/graph/motion_graph.h"
#include "core/motion/graph/motion_library.h"
#include "tests/core/motion/motion_test_util.h"

using namespace styleirl;

namespace {

struct Csr {
  std::vector<int64_t> offsets{0};
  std::vector<int32_t> targets;
};

Csr csr(const std::vector<std::vector<int32_t>>& lists) {
  Csr g;
  for (const auto& l : lists) {
    g.targets.insert(g.targets.end(), l.begin(), l.end());
    g.offsets.push_back(static_cast<int64_t>(g.targets.size()));
  }
  return g;
}

// reach[i][j]: j can be reached from i (every vertex reaches itself).
std::vector<std::vector<bool>> reachability(const std::vector<std::vector<int32_t>>& lists) {
  const size_t n = lists.size();
  std::vector<std::vector<bool>> reach(n, std::vector<bool>(n, false));
  for (size_t s = 0; s < n; ++s) {
    std::vector<int32_t> todo = {static_cast<int32_t>(s)};
    reach[s][s] = true;
    while (!todo.empty()) {
      const int32_t v = todo.back();
      todo.pop_back();
      for (const int32_t w : lists[v]) {
        if (!reach[s][w]) {
          reach[s][w] = true;
          todo.push_back(w);
        }
      }
    }
  }
  return reach;
}

// A pose vector of 6 values with the given first coordinate (other entries zero).
Eigen::VectorXf pose(float x) {
  Eigen::VectorXf v = Eigen::VectorXf::Zero(6);
  v[0] = x;
  return v;
}

ClipPoses clip(float start, float end, int group = 0) { return {group, pose(start), pose(end)}; }

}  // namespace

TEST_CASE("Tarjan's components match mutual reachability on random graphs", "[motion][graph]") {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + static_cast<int>(rng() % 30);
    const int degree = static_cast<int>(rng() % 4);
    std::vector<std::vector<int32_t>> lists(n);
    for (int v = 0; v < n; ++v) {
      for (int k = 0; k < degree; ++k) lists[v].push_back(static_cast<int32_t>(rng() % n));
    }
    const Csr g = csr(lists);
    const std::vector<int32_t> comp = strongly_connected_components(g.offsets, g.targets);
    const auto reach = reachability(lists);
    for (int a = 0; a < n; ++a) {
      for (int b = 0; b < n; ++b) {
        const bool together = reach[a][b] && reach[b][a];
        if ((comp[a] == comp[b]) != together)
          FAIL("trial " << trial << " vertices " << a << ", " << b);
      }
    }
  }
}

TEST_CASE("components of a long chain and a long cycle need no recursion", "[motion][graph]") {
  const int n = 200000;
  std::vector<std::vector<int32_t>> chain(n), cycle(n);
  for (int v = 0; v + 1 < n; ++v) chain[v] = {v + 1};
  for (int v = 0; v < n; ++v) cycle[v] = {(v + 1) % n};
  const Csr a = csr(chain), b = csr(cycle);
  const std::vector<int32_t> ca = strongly_connected_components(a.offsets, a.targets);
  CHECK(std::set<int32_t>(ca.begin(), ca.end()).size() == static_cast<size_t>(n));
  const std::vector<int32_t> cb = strongly_connected_components(b.offsets, b.targets);
  CHECK(std::set<int32_t>(cb.begin(), cb.end()).size() == 1);
}

TEST_CASE("edges follow the pose threshold; groups never connect", "[motion][graph]") {
  // Clips 0 -> 1 -> 2 -> 0 match (ends equal the next start), 3 matches nothing, 4 is in
  // another skeleton group with the same poses as 0.
  const std::vector<ClipPoses> clips = {clip(0, 1), clip(1, 2), clip(2, 0), clip(5, 7),
                                        clip(0, 1, 1)};
  MotionGraphParams params;
  params.threshold_m = 0.1;
  Result<MotionGraph> g = build_motion_graph(clips, params);
  REQUIRE(g.ok());
  CHECK(g->num_clips() == 5);
  CHECK(g->num_edges() == 3);
  CHECK(std::vector<int32_t>(g->successors(0).begin(), g->successors(0).end()) ==
        std::vector<int32_t>{1});
  CHECK(g->costs(0)[0] == 0.0f);
  CHECK(g->num_components() == 1);
  CHECK(g->largest_component_size() == 3);
  CHECK(g->component(0) == 0);
  CHECK(g->component(3) == -1);
  CHECK(g->component(4) == -1);
  CHECK(g->num_dangling() == 2);
  CHECK(std::vector<int32_t>(g->dead_ends().begin(), g->dead_ends().end()) ==
        std::vector<int32_t>{3, 4});

  // A larger threshold lets 2's end (0) reach clip 4? No: groups differ. It does let 0 -> 0?
  params.threshold_m = 1.0;
  Result<MotionGraph> wide = build_motion_graph(clips, params);
  REQUIRE(wide.ok());
  for (int i = 0; i < 4; ++i) {
    for (const int32_t j : wide->successors(i)) CHECK(j != 4);
  }
  // Distances are Euclidean: 0's end (1) to 0's start (0) is 1.0, within 1.0: a self-edge.
  bool self = false;
  for (const int32_t j : wide->successors(0)) self = self || j == 0;
  CHECK(self);
  params.self_edges = false;
  Result<MotionGraph> no_self = build_motion_graph(clips, params);
  REQUIRE(no_self.ok());
  for (int i = 0; i < 5; ++i) {
    for (const int32_t j : no_self->successors(i)) CHECK(j != i);
  }
}

TEST_CASE("a single clip is a component only with a self-edge", "[motion][graph]") {
  Result<MotionGraph> loop = build_motion_graph(std::vector<ClipPoses>{clip(0, 0)});
  REQUIRE(loop.ok());
  CHECK(loop->num_components() == 1);
  Result<MotionGraph> lonely = build_motion_graph(std::vector<ClipPoses>{clip(0, 3)});
  REQUIRE(lonely.ok());
  CHECK(lonely->num_components() == 0);
  CHECK(lonely->largest_component_size() == 0);
  CHECK(lonely->largest_subgraph().num_clips() == 0);
  Result<MotionGraph> empty = build_motion_graph(std::vector<ClipPoses>{});
  REQUIRE(empty.ok());
  CHECK(empty->num_clips() == 0);
}

TEST_CASE("components are numbered largest first; the largest subgraph is re-indexed",
          "[motion][graph]") {
  // Component A: clips 1, 3 (two). Component B: clips 0, 2, 4 (three).
  const std::vector<ClipPoses> clips = {clip(10, 20), clip(50, 60), clip(20, 30), clip(60, 50),
                                        clip(30, 10)};
  Result<MotionGraph> g = build_motion_graph(clips);
  REQUIRE(g.ok());
  REQUIRE(g->num_components() == 2);
  CHECK(g->component_size(0) == 3);
  CHECK(g->component_size(1) == 2);
  CHECK(g->component(0) == 0);
  CHECK(g->component(1) == 1);
  std::vector<int32_t> original;
  const MotionGraph big = g->largest_subgraph(&original);
  CHECK(original == std::vector<int32_t>{0, 2, 4});
  CHECK(big.num_clips() == 3);
  CHECK(big.num_edges() == 3);
  CHECK(big.largest_component_size() == 3);
  CHECK(big.num_dangling() == 0);
}

TEST_CASE("bad graph parameters and poses are errors", "[motion][graph]") {
  MotionGraphParams bad;
  bad.threshold_m = -1;
  CHECK_FALSE(bad.validate().ok());
  CHECK_FALSE(build_motion_graph(std::vector<ClipPoses>{clip(0, 0)}, bad).ok());
  ClipPoses broken = clip(0, 0);
  broken.end = Eigen::VectorXf::Zero(3);
  Result<MotionGraph> r = build_motion_graph(std::vector<ClipPoses>{broken});
  REQUIRE_FALSE(r.ok());
  CHECK(r.error() == "clip 0 has malformed boundary poses");
  ClipPoses nan = clip(0, 0);
  nan.start[2] = std::numeric_limits<float>::quiet_NaN();
  CHECK_FALSE(build_motion_graph(std::vector<ClipPoses>{nan}).ok());
}

TEST_CASE("the cmu_daz set forms a partly connected graph of its walks", "[motion][graph][mocap]") {
  STYLEIRL_REQUIRE_MOCAP();
  Result<std::vector<std::string>> files = collect_motion_files({testing::mocap("cmu_daz")});
  REQUIRE(files.ok());
  REQUIRE(files->size() == 9);
  const MotionLibrary lib = build_library(*files);
  REQUIRE(lib.errors.empty());
  CHECK(lib.num_skeleton_groups == 1);  // one shared skeleton (SOURCES.md)
  const int n = static_cast<int>(lib.clips.size());
  CHECK(n >= 45);
  CHECK(n <= 60);
  Result<MotionGraph> g = build_motion_graph(lib.poses);
  REQUIRE(g.ok());

  // Consecutive clips of a take share a frame: the take itself is always a path of the graph.
  for (int i = 0; i + 1 < n; ++i) {
    if (lib.clips[i].take != lib.clips[i + 1].take) continue;
    bool linked = false;
    for (const int32_t j : g->successors(i)) linked = linked || j == i + 1;
    INFO("clip " << i);
    CHECK(linked);
    CHECK(pose_distance(lib.poses[i].end, lib.poses[i + 1].start) == 0);
  }
  // Partial connectivity: the largest component joins the walks of several subjects, but not
  // everything; the last clip of every take ends where no take goes on (or matches another).
  const int largest = g->largest_component_size();
  CHECK(largest >= n / 3);
  CHECK(largest < n);
  CHECK(g->num_dangling() >= 1);
  std::set<std::string> walk_takes, other_takes;
  for (int i = 0; i < n; ++i) {
    const std::string& file = lib.takes[lib.clips[i].take].source;
    if (g->component(i) == 0) {
      walk_takes.insert(file);
      CHECK(lib.clips[i].tags.walk);
    }
  }
  CHECK(walk_takes.size() >= 5);
  // The jog and the jump are not in the walks' component.
  for (int i = 0; i < n; ++i) {
    const std::string& file = lib.takes[lib.clips[i].take].source;
    if (file.find("16_36") != std::string::npos || lib.clips[i].tags.jump)
      CHECK(g->component(i) != 0);
  }
  // A tighter threshold connects less, a looser one more.
  MotionGraphParams tight, loose;
  tight.threshold_m = 0.05;
  loose.threshold_m = 0.3;
  CHECK(build_motion_graph(lib.poses, tight)->largest_component_size() < largest);
  CHECK(build_motion_graph(lib.poses, loose)->largest_component_size() > largest);
}
