#include "core/motion/base/mirror.h"

#include <map>
#include <string>

#include "core/motion/base/joint_roles.h"

namespace styleirl {

namespace {

// The side word's position in words and the words with the other side, or -1 if no side.
int flip_side(std::vector<std::string>& words) {
  for (size_t i = 0; i < words.size(); ++i) {
    std::string& w = words[i];
    if (w == "left" || w == "right" || w == "l" || w == "r") {
      w = w == "left" ? "right" : w == "right" ? "left" : w == "l" ? "r" : "l";
      return static_cast<int>(i);
    }
  }
  return -1;
}

// name with a leading l/L swapped for r/R or back; name itself if it starts otherwise.
std::string swap_first_side_letter(std::string name) {
  if (name.size() < 2) return name;
  char& c = name[0];
  c = c == 'l' ? 'r' : c == 'r' ? 'l' : c == 'L' ? 'R' : c == 'R' ? 'L' : c;
  return name;
}

std::string joined(const std::vector<std::string>& words) {
  std::string key;
  for (const std::string& w : words) key += w + ' ';
  return key;
}

// R -> M R M for the reflection M = diag(-1, 1, 1).
Eigen::Quaterniond reflect(const Eigen::Quaterniond& q) {
  return Eigen::Quaterniond(q.w(), q.x(), -q.y(), -q.z());
}

Eigen::Vector3d reflect(const Eigen::Vector3d& v) { return {-v.x(), v.y(), v.z()}; }

}  // namespace

Result<std::vector<int>> mirror_partners(const Skeleton& skeleton, const std::string& source) {
  const int n = skeleton.num_joints();
  std::map<std::string, int> by_words;
  std::vector<std::vector<std::string>> words(n);
  for (int j = 0; j < n; ++j) {
    words[j] = name_words(skeleton.names[j]);
    by_words.emplace(joined(words[j]), j);  // a repeated name keeps its first joint
  }
  std::vector<int> partner(n, -1);
  for (int j = 0; j < n; ++j) {
    std::vector<std::string> flipped = words[j];
    const bool has_side = flip_side(flipped) >= 0;
    if (!has_side && skeleton.end_site[j]) continue;  // paired by its parent below
    if (!has_side) {
      // A side letter glued to one lowercase word (CMU's lhand, rfemur) pairs only when the
      // other side's name exists; otherwise (LowerBack) the joint is on the middle.
      const int other = skeleton.find(swap_first_side_letter(skeleton.names[j]));
      partner[j] = other >= 0 ? other : j;
      continue;
    }
    const auto it = by_words.find(joined(flipped));
    if (it != by_words.end()) partner[j] = it->second;
  }
  // End sites not paired by name pair through their parents: with themselves under a joint of
  // the middle, else with the first unpaired end site under the parent's partner. (Joints come
  // parents first, and an end site's parent is no end site, so it has been paired, or failed.)
  for (int j = 0; j < n; ++j) {
    if (partner[j] >= 0 || !skeleton.end_site[j] || skeleton.parents[j] < 0) continue;
    const int parent = skeleton.parents[j];
    const int other_parent = partner[parent];
    if (other_parent == parent) {
      partner[j] = j;
      continue;
    }
    for (int k = 0; k < n && other_parent >= 0; ++k) {
      if (k != j && skeleton.parents[k] == other_parent && skeleton.end_site[k] && partner[k] < 0) {
        partner[j] = k;
        partner[k] = j;
        break;
      }
    }
  }
  for (int j = 0; j < n; ++j) {
    const std::string where = source + ": cannot mirror: joint '" + skeleton.names[j] + "'";
    if (partner[j] < 0) {
      std::vector<std::string> flipped = words[j];
      return Error{where + (flip_side(flipped) >= 0
                                ? " has a side but no joint of the other side"
                                : " (an end site) has no end site to pair with under '" +
                                      skeleton.names[partner[skeleton.parents[j]]] + "'")};
    }
    if (partner[partner[j]] != j) {
      return Error{where + " and '" + skeleton.names[partner[partner[j]]] + "' both pair with '" +
                   skeleton.names[partner[j]] + "'"};
    }
    const int parent = skeleton.parents[j];
    const int other_parent = skeleton.parents[partner[j]];
    if ((parent < 0) != (other_parent < 0) || (parent >= 0 && partner[parent] != other_parent)) {
      return Error{where + " pairs with '" + skeleton.names[partner[j]] +
                   "', but their parents are not a pair"};
    }
  }
  return partner;
}

Result<Motion> mirror_motion(const Motion& motion) {
  if (Status s = motion.validate(); !s) return Error{s.error()};
  Result<std::vector<int>> pairs = mirror_partners(motion.skeleton, motion.source);
  if (!pairs) return Error{pairs.error()};
  const std::vector<int>& partner = *pairs;
  const int n = motion.num_joints();

  Motion out = motion;
  out.source = motion.source + " (mirrored)";
  for (int j = 0; j < n; ++j) {
    out.skeleton.offsets[j] = reflect(motion.skeleton.offsets[partner[j]]);
    out.skeleton.rest_rotations[j] = reflect(motion.skeleton.rest_rotations[partner[j]]);
  }
  for (int f = 0; f < motion.num_frames; ++f) {
    const auto from = motion.frame_rotations(f);
    const auto to = out.frame_rotations(f);
    for (int j = 0; j < n; ++j) to[j] = reflect(from[partner[j]]);
    out.root_translations[f] = reflect(motion.root_translations[f]);
  }
  return out;
}

}  // namespace styleirl
