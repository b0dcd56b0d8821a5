#pragma once
// ClipLibrary: the motion a scenario is built from, in the form the builders read. Made once
// from a motion library and its graph (core/motion/graph) and shared, immutable, by every
// ScenarioMdp built on it (the takes are needed again to play a rollout, scenario_mdp.h).
//
// Each clip has a stable name, TAKE:K, the take's file stem and the clip's index within the
// take ("walk_turn_left_90:1"; a mirrored take is "walk (mirrored):0"). Examples store clips by
// these names, so they stay decodable when the library gains or loses other clips.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/motion/base/clip.h"
#include "core/motion/base/root_motion.h"
#include "core/motion/graph/clip_tags.h"
#include "core/motion/graph/motion_graph.h"
#include "core/motion/graph/motion_library.h"
#include "core/util/result.h"

namespace styleirl {

struct LibraryClipInfo {
  std::string name;  // TAKE:K
  std::string take;  // the take's file stem
  ClipRange range;   // in ClipLibrary::takes
  ClipTags tags;
  Displacement own;  // the clip's own root displacement (root_motion.h)
  // The root's ground path in the clip's start frame, (left, forward) metres, one point per
  // frame: path.front() is (0, 0), path.back() is (own.dx, own.dz).
  std::vector<Eigen::Vector2d> path;
  double head_yaw_rad = 0;      // mean head heading minus body heading; 0 without a head
  double start_heading = 0;     // the smoothed heading of the clip's first frame in its take
  std::vector<int> successors;  // clips that may follow (the motion graph's edges)
};

class ClipLibrary {
 public:
  // From a library built with keep_motions and its motion graph (same clips, same order).
  // Fails when the library holds no motions or the graph does not match it.
  static Result<ClipLibrary> make(MotionLibrary library, const MotionGraph& graph);
  // Imports the files named (files or directories, motion_library.h), segments, tags and
  // links them with the default parameters.
  static Result<ClipLibrary> load(const std::vector<std::string>& paths);

  int num_clips() const { return static_cast<int>(clips_.size()); }
  const LibraryClipInfo& clip(int c) const { return clips_[c]; }
  const std::vector<Motion>& takes() const { return takes_; }
  // The clip of that name, if any.
  std::optional<int> find(const std::string& name) const;
  // Problems met while loading that left files out (motion_library.h's errors).
  const std::vector<std::string>& errors() const { return errors_; }

 private:
  std::vector<Motion> takes_;
  std::vector<LibraryClipInfo> clips_;
  std::vector<std::string> errors_;
};

}  // namespace styleirl
