#include "core/motion/base/joint_roles.h"

#include <algorithm>
#include <cctype>

#include "core/motion/base/forward_kinematics.h"

namespace styleirl {

namespace {

bool has_word(const std::vector<std::string>& words, std::initializer_list<std::string_view> any) {
  for (const std::string& w : words) {
    for (std::string_view a : any) {
      if (w == a) return true;
    }
  }
  return false;
}

enum class Side { kNone, kLeft, kRight };

Side side_of(const std::vector<std::string>& words) {
  const bool left = has_word(words, {"left", "l"});
  const bool right = has_word(words, {"right", "r"});
  if (left == right) return Side::kNone;
  return left ? Side::kLeft : Side::kRight;
}

int depth(const Skeleton& s, int j) {
  int d = 0;
  for (; j > 0; j = s.parents[j]) ++d;
  return d;
}

// The lowest common ancestor of joints a and b.
int common_ancestor(const Skeleton& s, int a, int b) {
  while (a != b) {
    if (a > b) {
      a = s.parents[a];
    } else {
      b = s.parents[b];
    }
  }
  return a;
}

struct SideRoles {
  int foot = -1, toe = -1, leg_top = -1;
};

SideRoles find_side(const Skeleton& s, Side side,
                    const std::vector<std::vector<std::string>>& words) {
  SideRoles r;
  int deepest_leg = -1;
  for (int j = 0; j < s.num_joints(); ++j) {
    if (s.end_site[j] || side_of(words[j]) != side) continue;
    if (has_word(words[j], {"foot", "ankle"}) && (r.foot < 0 || depth(s, j) < depth(s, r.foot))) {
      r.foot = j;
    }
    if (has_word(words[j], {"leg", "thigh", "upleg", "shin", "knee", "calf", "femur", "tibia",
                            "toe", "toes"}) &&
        (deepest_leg < 0 || depth(s, j) > depth(s, deepest_leg))) {
      deepest_leg = j;
    }
  }
  if (r.foot < 0 && deepest_leg >= 0 && depth(s, deepest_leg) >= 3) r.foot = s.parents[deepest_leg];
  return r;
}

}  // namespace

std::vector<std::string> name_words(std::string_view name) {
  std::vector<std::string> words;
  std::string w;
  auto flush = [&] {
    if (!w.empty()) words.push_back(w);
    w.clear();
  };
  for (size_t i = 0; i < name.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(name[i]);
    if (!std::isalnum(c)) {
      flush();
      continue;
    }
    if (!w.empty()) {
      const unsigned char p = static_cast<unsigned char>(name[i - 1]);
      const bool next_lower =
          i + 1 < name.size() && std::islower(static_cast<unsigned char>(name[i + 1]));
      const bool boundary = (std::islower(p) && std::isupper(c)) ||
                            (std::isalpha(p) != 0) != (std::isalpha(c) != 0) ||
                            (std::isupper(p) && std::isupper(c) && next_lower);
      if (boundary) flush();
    }
    w += static_cast<char>(std::tolower(c));
  }
  flush();
  return words;
}

JointRoles find_joint_roles(const Skeleton& s) {
  std::vector<std::vector<std::string>> words(s.num_joints());
  for (int j = 0; j < s.num_joints(); ++j) words[j] = name_words(s.names[j]);
  JointRoles roles;
  SideRoles left = find_side(s, Side::kLeft, words);
  SideRoles right = find_side(s, Side::kRight, words);
  const std::vector<Eigen::Vector3d> rest = rest_positions(s);
  auto toe_of = [&](int foot) {
    int best = -1;
    double far = 0;
    for (int j = foot + 1; j < s.num_joints(); ++j) {
      if (!s.is_ancestor(foot, j)) continue;
      const double d = (rest[j] - rest[foot]).norm();
      if (d > far) {
        far = d;
        best = j;
      }
    }
    return best;
  };
  if (left.foot >= 0 && right.foot >= 0 && left.foot != right.foot) {
    roles.left_foot = left.foot;
    roles.right_foot = right.foot;
    roles.left_toe = toe_of(left.foot);
    roles.right_toe = toe_of(right.foot);
    const int hub = common_ancestor(s, left.foot, right.foot);
    auto leg_top = [&](int foot) {
      const double leg = s.chain_length(foot) - s.chain_length(hub);
      std::vector<int> path;
      for (int j = foot; j != hub; j = s.parents[j]) path.push_back(j);
      for (auto it = path.rbegin(); it != path.rend(); ++it) {
        if ((rest[*it] - rest[hub]).norm() > 0.02 * leg) return *it;
      }
      return foot;
    };
    if (hub != left.foot && hub != right.foot) {
      roles.left_leg_top = leg_top(left.foot);
      roles.right_leg_top = leg_top(right.foot);
    }
  }
  for (int j = 0; j < s.num_joints(); ++j) {
    if (s.end_site[j] || !has_word(words[j], {"arm", "upperarm", "shldr"})) continue;
    const Side side = side_of(words[j]);
    if (side == Side::kNone) continue;
    int& top = side == Side::kLeft ? roles.left_arm_top : roles.right_arm_top;
    if (top < 0 || depth(s, j) < depth(s, top)) top = j;
  }
  for (int j = 0; j < s.num_joints(); ++j) {
    if (!s.end_site[j] && has_word(words[j], {"head"}) &&
        (roles.head < 0 || depth(s, j) < depth(s, roles.head))) {
      roles.head = j;
    }
  }
  return roles;
}

}  // namespace styleirl
