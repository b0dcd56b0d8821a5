#pragma once
// The motion pipeline for a set of files: import, normalize, analyze, segment into clips, tag
// them, describe their boundary poses, and build the motion graph. A file that cannot be used
// does not stop the others: its one-line error is kept and it is left out.
//
// Takes whose skeletons have the same joint names and parents form one skeleton group; clips
// only connect within a group (motion_graph.h).

#include <functional>
#include <string>
#include <vector>

#include "core/motion/base/clip.h"
#include "core/motion/graph/clip_tags.h"
#include "core/motion/graph/motion_graph.h"
#include "core/motion/graph/segmentation.h"
#include "core/motion/graph/take_analysis.h"
#include "core/motion/io/motion_import.h"
#include "core/motion/io/normalize.h"

namespace styleirl {

struct LibraryOptions {
  ImportOptions import;
  NormalizeOptions normalize;
  AnalysisParams analysis;
  bool segment = true;  // false: every file is one clip, already cut
  SegmentParams segments;
  TagParams tags;
  PoseFeatureParams poses;
  bool keep_motions = false;  // keep every normalized take in MotionLibrary::motions
  // Also add every take mirrored left for right (mirror.h), right after it, with
  // " (mirrored)" after its source. A take that cannot be mirrored gets a warning instead.
  bool mirror = false;
  // How one file becomes a normalized take (filling its report); unset: load_motion(file,
  // import, normalize). The studio and the CLI set one that imports in another process, so that
  // a parser's crash on a hostile file is this file's error, not the caller's end.
  std::function<Result<Motion>(const std::string& file, NormalizeReport& report)> load;
};

struct LibraryTake {
  std::string source;
  int skeleton_group = 0;
  int num_frames = 0;
  double fps = 0;
  NormalizeReport normalized;
  std::vector<std::string> warnings;
};

struct LibraryClip {
  int take = 0;
  ClipRange range;
  ClipTags tags;
};

struct MotionLibrary {
  std::vector<LibraryTake> takes;
  std::vector<LibraryClip> clips;
  std::vector<ClipPoses> poses;     // one per clip
  std::vector<std::string> errors;  // one per file that was left out
  std::vector<Motion> motions;      // one per take, with keep_motions
  int num_skeleton_groups = 0;
};

// The motion files named by paths: a file is taken as it is (whatever its extension, so that
// import reports an unsupported one); a directory gives its .bvh/.fbx/.gltf/.glb files, searched
// recursively, in sorted order. Fails on a path that does not exist.
Result<std::vector<std::string>> collect_motion_files(const std::vector<std::string>& paths);

// Import and normalize one file.
Result<Motion> load_motion(const std::string& path, const ImportOptions& import = {},
                           const NormalizeOptions& normalize = {},
                           NormalizeReport* report = nullptr);

// options.segments must be valid (SegmentParams::validate()).
MotionLibrary build_library(const std::vector<std::string>& files,
                            const LibraryOptions& options = {});

}  // namespace styleirl
