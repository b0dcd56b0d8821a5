#pragma once
// The motion graph (Lee & Popovic 2010, Section 3, after Kovar et al. 2002 and Lee et al.
// 2002): nodes are clips, and an edge i -> j says clip j may follow clip i because the end
// pose of i matches the start pose of j.
//
// Pose distance. A boundary pose is described in the clip's own root frame (the root's ground
// position as origin, its heading as +Z, +Y up), so matching is blind to where the character
// stands and which way it faces. It holds, for the skeleton's feature joints (every joint
// whose bone is at least 5% of the longest root-to-joint chain, so fingers and twist bones do
// not outweigh the limbs), each joint's position p and velocity v (a central difference over
// ~1/20 s of the take). The distance between two poses is
//   d = sqrt( mean over joints of |p_a - p_b|^2 + tau^2 |v_a - v_b|^2 )   (metres),
// with tau = velocity_weight_s, so a 1 m/s velocity mismatch counts like a tau metre offset.
// Clips of different skeletons never match. Adjacent clips cut from one take share their
// boundary frame and so always match (d = 0).
//
// Connectivity. Strongly connected components by Tarjan's algorithm (iterative, no
// recursion), numbered by decreasing size, so component 0 is the largest; a single clip is
// usable (a component) only with a self-edge. Dangling clips have no successor or no
// predecessor. largest_subgraph() keeps only the largest component's clips, re-indexed.
//
// MotionGraph is the compact immutable result: CSR successor lists with costs, a component
// per clip. Only build_motion_graph() makes one.

#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "core/motion/base/clip.h"
#include "core/motion/graph/take_analysis.h"
#include "core/util/result.h"

namespace styleirl {

struct PoseFeatureParams {
  double min_bone_fraction = 0.05;  // of the longest root-to-joint chain
  double velocity_window_s = 0.05;
  double velocity_weight_s = 0.1;  // tau above
};

// The joints a pose is described by (see the header).
std::vector<int> pose_feature_joints(const Skeleton& skeleton,
                                     const PoseFeatureParams& params = {});

// Start and end poses of one clip, already weighted so that the distance is the Euclidean
// norm of the difference divided by sqrt(joints).
struct ClipPoses {
  int skeleton_group = 0;  // clips match only within a group
  Eigen::VectorXf start, end;
};

ClipPoses clip_poses(const Motion& motion, const TakeAnalysis& analysis, const ClipRange& clip,
                     const std::vector<int>& joints, int skeleton_group,
                     const PoseFeatureParams& params = {});

// Distance d between two boundary poses (same group and size).
double pose_distance(const Eigen::VectorXf& a, const Eigen::VectorXf& b);

struct MotionGraphParams {
  double threshold_m = 0.1;  // an edge when d <= threshold_m
  bool self_edges = true;    // a clip may follow itself when its end matches its start
  Status validate() const;
};

class MotionGraph {
 public:
  int num_clips() const { return static_cast<int>(row_offsets_.size()) - 1; }
  int64_t num_edges() const { return static_cast<int64_t>(targets_.size()); }
  std::span<const int32_t> successors(int clip) const {
    return {targets_.data() + row_offsets_[clip], targets_.data() + row_offsets_[clip + 1]};
  }
  std::span<const float> costs(int clip) const {
    return {costs_.data() + row_offsets_[clip], costs_.data() + row_offsets_[clip + 1]};
  }
  int num_components() const { return static_cast<int>(component_sizes_.size()); }
  // The component of a clip, or -1 for a clip on no cycle.
  int component(int clip) const { return component_[clip]; }
  int component_size(int c) const { return component_sizes_[c]; }
  // Clips in the largest component (0 if there is none).
  int largest_component_size() const { return component_sizes_.empty() ? 0 : component_sizes_[0]; }
  std::span<const int32_t> dead_ends() const { return dead_ends_; }      // no successor
  std::span<const int32_t> unreachable() const { return unreachable_; }  // no predecessor
  // Clips with no successor or no predecessor.
  int num_dangling() const { return num_dangling_; }

  // The graph restricted to the largest component; original[k] is the clip index in this
  // graph of the new graph's clip k.
  MotionGraph largest_subgraph(std::vector<int32_t>* original = nullptr) const;

 private:
  friend Result<MotionGraph> build_motion_graph(std::span<const ClipPoses>,
                                                const MotionGraphParams&);
  MotionGraph() = default;
  // Builds the arrays and the components from successor lists (target, cost) per clip.
  static MotionGraph from_lists(const std::vector<std::vector<std::pair<int32_t, float>>>& lists);

  std::vector<int64_t> row_offsets_{0};
  std::vector<int32_t> targets_;
  std::vector<float> costs_;
  std::vector<int32_t> component_;
  std::vector<int32_t> component_sizes_;
  std::vector<int32_t> dead_ends_, unreachable_;
  int num_dangling_ = 0;
};

// Edges between all pairs (i, j) of clips whose end / start poses match; fails on bad
// parameters or poses of mismatched sizes within a group.
Result<MotionGraph> build_motion_graph(std::span<const ClipPoses> clips,
                                       const MotionGraphParams& params = {});

// Strongly connected components of a graph given as CSR successor lists: component[v] for
// every vertex, numbered in the order Tarjan's algorithm completes them. Iterative.
std::vector<int32_t> strongly_connected_components(std::span<const int64_t> row_offsets,
                                                   std::span<const int32_t> targets);

}  // namespace styleirl
