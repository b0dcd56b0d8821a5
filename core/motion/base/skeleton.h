#pragma once
// Skeleton: a joint hierarchy in the editable authoring form. Joints are stored parents
// first (parents[i] < i, parents[0] == -1), so one forward pass over the joints visits every
// parent before its children.
//
// A joint's rest transform relative to its parent is offsets[i] (translation) and
// rest_rotations[i] (identity for BVH). End sites (BVH "End Site", or a leaf node with no
// animation) are kept as joints with end_site[i] set: they carry no rotation of their own, but
// they give the position of a toe tip or the top of the head.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "core/util/result.h"

namespace styleirl {

struct Skeleton {
  std::vector<std::string> names;
  std::vector<int> parents;
  std::vector<Eigen::Vector3d> offsets;
  std::vector<Eigen::Quaterniond> rest_rotations;
  std::vector<uint8_t> end_site;

  int num_joints() const { return static_cast<int>(parents.size()); }
  // Joints that are not end sites (what a file format calls its joints).
  int num_animated_joints() const;

  // Appends a joint and returns its index. parent must be an existing joint or -1 (only for
  // the first joint).
  int add_joint(std::string name, int parent, const Eigen::Vector3d& offset,
                const Eigen::Quaterniond& rest_rotation = Eigen::Quaterniond::Identity(),
                bool is_end_site = false);

  // The joint called name, or -1.
  int find(std::string_view name) const;
  // True if joint a is joint b or one of b's ancestors.
  bool is_ancestor(int a, int b) const;
  // Sum of offset lengths from the root down to joint j (a pose-independent length).
  double chain_length(int j) const;

  // Checks sizes, parent order and finite offsets; the error names the joint.
  Status validate() const;
};

}  // namespace styleirl
