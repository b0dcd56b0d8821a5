#include "core/motion/base/skeleton.h"

#include <cmath>

namespace styleirl {

int Skeleton::num_animated_joints() const {
  int n = 0;
  for (const uint8_t e : end_site) n += e ? 0 : 1;
  return n;
}

int Skeleton::add_joint(std::string name, int parent, const Eigen::Vector3d& offset,
                        const Eigen::Quaterniond& rest_rotation, bool is_end_site) {
  assert(parent < num_joints() && (parent >= 0 || parents.empty()));
  names.push_back(std::move(name));
  parents.push_back(parent);
  offsets.push_back(offset);
  rest_rotations.push_back(rest_rotation);
  end_site.push_back(is_end_site ? 1 : 0);
  return num_joints() - 1;
}

int Skeleton::find(std::string_view name) const {
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<int>(i);
  }
  return -1;
}

bool Skeleton::is_ancestor(int a, int b) const {
  for (int j = b; j >= 0; j = parents[j]) {
    if (j == a) return true;
  }
  return false;
}

double Skeleton::chain_length(int j) const {
  double length = 0;
  for (; j > 0; j = parents[j]) length += offsets[j].norm();
  return length;
}

Status Skeleton::validate() const {
  const size_t n = parents.size();
  if (n == 0) return Error{"the skeleton has no joints"};
  if (names.size() != n || offsets.size() != n || rest_rotations.size() != n ||
      end_site.size() != n) {
    return Error{"the skeleton's arrays have different lengths"};
  }
  if (parents[0] != -1) return Error{"the first joint '" + names[0] + "' must be the root"};
  for (size_t i = 0; i < n; ++i) {
    const std::string who = "joint " + std::to_string(i) + " '" + names[i] + "'";
    if (i > 0 && (parents[i] < 0 || parents[i] >= static_cast<int>(i))) {
      return Error{who + " has parent " + std::to_string(parents[i]) +
                   " (parents must come before their children)"};
    }
    if (!offsets[i].allFinite()) return Error{who + " has a non-finite offset"};
    const double qn = rest_rotations[i].norm();
    if (!std::isfinite(qn) || std::abs(qn - 1.0) > 1e-6) {
      return Error{who + " has a rest rotation that is not a unit quaternion"};
    }
  }
  return {};
}

}  // namespace styleirl
