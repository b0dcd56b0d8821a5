#pragma once
// check_bvh_text: a strict reading of a BVH file's text before Assimp sees it. Assimp accepts
// or rejects a BVH file with little detail (and reads a short file as far as it goes); this
// check gives one precise message naming the line: a broken hierarchy, a bad channel list,
// a row with the wrong number of values, a value that is not a finite number, fewer rows than
// the header declares, no frames. It also bounds what reaches Assimp (nesting depth, joint
// count), so malformed text never gets to a parser we do not control.
//
// More rows than declared is not an error: Assimp reads the declared count and ignores the
// rest (edge_cases/Boxing_Toes.bvh has one extra row), so the summary carries a warning.

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "core/util/result.h"

namespace styleirl {

struct BvhSummary {
  std::vector<std::string> joint_names;  // ROOT and JOINTs in file order (no End Sites)
  int num_end_sites = 0;
  int num_channels = 0;  // values per frame row
  bool root_has_position_channels = false;
  Eigen::Vector3d root_offset = Eigen::Vector3d::Zero();
  int declared_frames = 0;
  int data_rows = 0;  // complete rows present
  double frame_time = 0;
  std::vector<std::string> warnings;  // each starts with the file name
};

// Limits on what the check accepts (far beyond any real skeleton).
inline constexpr int kBvhMaxDepth = 128;
inline constexpr int kBvhMaxJoints = 2048;
inline constexpr double kBvhMinFrameTime = 1e-4;  // 10,000 frames a second

// name is used in messages ("NAME: line 12: ...").
Result<BvhSummary> check_bvh_text(std::string_view text, const std::string& name);

}  // namespace styleirl
