#include "core/motion/graph/motion_graph.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/motion/base/forward_kinematics.h"

namespace styleirl {

std::vector<int> pose_feature_joints(const Skeleton& s, const PoseFeatureParams& params) {
  double longest = 0;
  for (int j = 0; j < s.num_joints(); ++j) longest = std::max(longest, s.chain_length(j));
  std::vector<int> joints = {0};
  for (int j = 1; j < s.num_joints(); ++j) {
    if (s.offsets[j].norm() >= params.min_bone_fraction * longest) joints.push_back(j);
  }
  return joints;
}

ClipPoses clip_poses(const Motion& m, const TakeAnalysis& a, const ClipRange& clip,
                     const std::vector<int>& joints, int skeleton_group,
                     const PoseFeatureParams& params) {
  const size_t J = static_cast<size_t>(m.num_joints());
  const int k = std::max(1, static_cast<int>(std::lround(0.5 * params.velocity_window_s * m.fps)));
  std::vector<Eigen::Vector3d> p0(J), p1(J), at(J);
  std::vector<Eigen::Quaterniond> rot(J);
  const double weight = 1.0 / std::sqrt(static_cast<double>(joints.size()));
  const double tau = params.velocity_weight_s;
  // Pose at frame f, velocity from frame `from` to `to`.
  auto describe = [&](int f, int from, int to) {
    frame_pose(m, from, p0, rot);
    frame_pose(m, to, p1, rot);
    frame_pose(m, f, at, rot);
    const double theta = a.root.raw_heading[f];
    const Eigen::Matrix3d unturn =
        Eigen::AngleAxisd(-theta, Eigen::Vector3d::UnitY()).toRotationMatrix();
    const Eigen::Vector3d origin(at[0].x(), 0, at[0].z());
    const double dt = (to - from) / m.fps;
    Eigen::VectorXf out(6 * joints.size());
    for (size_t i = 0; i < joints.size(); ++i) {
      const int j = joints[i];
      const Eigen::Vector3d p = unturn * (at[j] - origin);
      const Eigen::Vector3d v =
          dt > 0 ? Eigen::Vector3d(unturn * (p1[j] - p0[j]) / dt) : Eigen::Vector3d::Zero();
      out.segment<3>(6 * i) = (weight * p).cast<float>();
      out.segment<3>(6 * i + 3) = (weight * tau * v).cast<float>();
    }
    return out;
  };
  // Central differences over the take (not the clip), so the end of a clip and the start of
  // the next one cut from the same take describe the same frame identically.
  const int n = m.num_frames;
  ClipPoses poses;
  poses.skeleton_group = skeleton_group;
  poses.start = describe(clip.first, std::max(0, clip.first - k), std::min(n - 1, clip.first + k));
  poses.end = describe(clip.last, std::max(0, clip.last - k), std::min(n - 1, clip.last + k));
  return poses;
}

double pose_distance(const Eigen::VectorXf& a, const Eigen::VectorXf& b) {
  return (a - b).cast<double>().norm();
}

Status MotionGraphParams::validate() const {
  if (!(threshold_m >= 0) || !std::isfinite(threshold_m)) {
    return Error{"the motion graph's threshold must be a finite distance >= 0"};
  }
  return {};
}

std::vector<int32_t> strongly_connected_components(std::span<const int64_t> row_offsets,
                                                   std::span<const int32_t> targets) {
  const int n = static_cast<int>(row_offsets.size()) - 1;
  std::vector<int32_t> index(n, -1), low(n, 0), component(n, -1);
  std::vector<uint8_t> on_stack(n, 0);
  std::vector<int32_t> stack;
  // The explicit call stack: a vertex and the position of the next edge to follow.
  std::vector<std::pair<int32_t, int64_t>> calls;
  int32_t next_index = 0, next_component = 0;
  for (int root = 0; root < n; ++root) {
    if (index[root] >= 0) continue;
    calls.push_back({root, row_offsets[root]});
    index[root] = low[root] = next_index++;
    stack.push_back(root);
    on_stack[root] = 1;
    while (!calls.empty()) {
      auto& [v, e] = calls.back();
      if (e < row_offsets[v + 1]) {
        const int32_t w = targets[e++];
        if (index[w] < 0) {
          index[w] = low[w] = next_index++;
          stack.push_back(w);
          on_stack[w] = 1;
          calls.push_back({w, row_offsets[w]});
        } else if (on_stack[w]) {
          low[v] = std::min(low[v], index[w]);
        }
        continue;
      }
      // All of v's edges are done.
      const int32_t done = v;
      if (low[done] == index[done]) {
        int32_t w;
        do {
          w = stack.back();
          stack.pop_back();
          on_stack[w] = 0;
          component[w] = next_component;
        } while (w != done);
        ++next_component;
      }
      calls.pop_back();
      if (!calls.empty()) {
        const int32_t parent = calls.back().first;
        low[parent] = std::min(low[parent], low[done]);
      }
    }
  }
  return component;
}

MotionGraph MotionGraph::from_lists(
    const std::vector<std::vector<std::pair<int32_t, float>>>& lists) {
  MotionGraph g;
  const int n = static_cast<int>(lists.size());
  g.row_offsets_.assign(1, 0);
  std::vector<int32_t> in_degree(n, 0), out_degree(n, 0);
  std::vector<uint8_t> self(n, 0);
  for (int i = 0; i < n; ++i) {
    for (const auto& [j, cost] : lists[i]) {
      g.targets_.push_back(j);
      g.costs_.push_back(cost);
      if (j == i) {
        self[i] = 1;
      } else {
        ++out_degree[i];
        ++in_degree[j];
      }
    }
    g.row_offsets_.push_back(static_cast<int64_t>(g.targets_.size()));
  }
  const std::vector<int32_t> scc = strongly_connected_components(g.row_offsets_, g.targets_);
  const int32_t raw_count = n == 0 ? 0 : *std::max_element(scc.begin(), scc.end()) + 1;
  std::vector<int32_t> size(raw_count, 0), first(raw_count, n);
  for (int i = 0; i < n; ++i) {
    ++size[scc[i]];
    first[scc[i]] = std::min(first[scc[i]], i);
  }
  // Usable components: two clips or more, or one with a self-edge; largest first.
  std::vector<int32_t> usable;
  for (int32_t c = 0; c < raw_count; ++c) {
    if (size[c] >= 2 || self[first[c]]) usable.push_back(c);
  }
  std::sort(usable.begin(), usable.end(), [&](int32_t a, int32_t b) {
    return size[a] != size[b] ? size[a] > size[b] : first[a] < first[b];
  });
  std::vector<int32_t> renumber(raw_count, -1);
  for (size_t k = 0; k < usable.size(); ++k) {
    renumber[usable[k]] = static_cast<int32_t>(k);
    g.component_sizes_.push_back(size[usable[k]]);
  }
  g.component_.resize(n);
  for (int i = 0; i < n; ++i) {
    g.component_[i] = renumber[scc[i]];
    if (out_degree[i] == 0) g.dead_ends_.push_back(i);
    if (in_degree[i] == 0) g.unreachable_.push_back(i);
    if (out_degree[i] == 0 || in_degree[i] == 0) ++g.num_dangling_;
  }
  return g;
}

MotionGraph MotionGraph::largest_subgraph(std::vector<int32_t>* original) const {
  std::vector<int32_t> keep, new_index(num_clips(), -1);
  for (int i = 0; i < num_clips(); ++i) {
    if (component_[i] == 0) {
      new_index[i] = static_cast<int32_t>(keep.size());
      keep.push_back(i);
    }
  }
  std::vector<std::vector<std::pair<int32_t, float>>> lists(keep.size());
  for (size_t k = 0; k < keep.size(); ++k) {
    const std::span<const int32_t> to = successors(keep[k]);
    const std::span<const float> cost = costs(keep[k]);
    for (size_t e = 0; e < to.size(); ++e) {
      if (new_index[to[e]] >= 0) lists[k].push_back({new_index[to[e]], cost[e]});
    }
  }
  if (original) *original = keep;
  return from_lists(lists);
}

Result<MotionGraph> build_motion_graph(std::span<const ClipPoses> clips,
                                       const MotionGraphParams& params) {
  if (Status s = params.validate(); !s) return Error{s.error()};
  const int n = static_cast<int>(clips.size());
  for (int i = 0; i < n; ++i) {
    if (clips[i].start.size() != clips[i].end.size() || !clips[i].start.allFinite() ||
        !clips[i].end.allFinite()) {
      return Error{"clip " + std::to_string(i) + " has malformed boundary poses"};
    }
  }
  std::vector<std::vector<std::pair<int32_t, float>>> lists(n);
  const double limit = params.threshold_m * params.threshold_m;
  for (int i = 0; i < n; ++i) {
    const Eigen::VectorXf& end = clips[i].end;
    for (int j = 0; j < n; ++j) {
      if (clips[j].skeleton_group != clips[i].skeleton_group || (i == j && !params.self_edges))
        continue;
      if (clips[j].start.size() != end.size()) {
        return Error{"clips " + std::to_string(i) + " and " + std::to_string(j) +
                     " share a skeleton group but not a pose size"};
      }
      const double d2 = (end - clips[j].start).squaredNorm();
      if (d2 <= limit) lists[i].push_back({j, static_cast<float>(std::sqrt(d2))});
    }
  }
  return MotionGraph::from_lists(lists);
}

}  // namespace styleirl
