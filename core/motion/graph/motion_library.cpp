#include "core/motion/graph/motion_library.h"

#include <algorithm>
#include <filesystem>
#include <map>

#include "core/motion/base/mirror.h"

namespace styleirl {

namespace fs = std::filesystem;

Result<std::vector<std::string>> collect_motion_files(const std::vector<std::string>& paths) {
  std::vector<std::string> files;
  for (const std::string& p : paths) {
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      std::vector<std::string> found;
      for (fs::recursive_directory_iterator it(p, ec), end; !ec && it != end; it.increment(ec)) {
        if (it->is_regular_file(ec) && is_motion_file(it->path()))
          found.push_back(it->path().string());
      }
      if (ec) return Error{p + ": cannot list the directory: " + ec.message()};
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else if (fs::exists(p, ec)) {
      files.push_back(p);
    } else {
      return Error{p + ": no such file or directory"};
    }
  }
  return files;
}

Result<Motion> load_motion(const std::string& path, const ImportOptions& import,
                           const NormalizeOptions& normalize, NormalizeReport* report) {
  Result<Motion> m = import_motion(path, import);
  if (!m) return m;
  Result<NormalizeReport> r = normalize_motion(*m, normalize);
  if (!r) return Error{r.error()};
  if (report) *report = *r;
  return m;
}

namespace {

std::string skeleton_signature(const Skeleton& s) {
  std::string sig;
  for (int j = 0; j < s.num_joints(); ++j) {
    sig += s.names[j];
    sig += '/';
    sig += std::to_string(s.parents[j]);
    sig += ';';
  }
  return sig;
}

}  // namespace

MotionLibrary build_library(const std::vector<std::string>& files, const LibraryOptions& options) {
  MotionLibrary lib;
  std::map<std::string, int> groups;
  std::map<int, std::vector<int>> group_joints;
  // One normalized take: its group, analysis, clips, tags and boundary poses.
  auto add_take = [&](Motion&& m, const NormalizeReport& report) {
    const auto [it, added] =
        groups.emplace(skeleton_signature(m.skeleton), static_cast<int>(groups.size()));
    const int group = it->second;
    if (added) group_joints[group] = pose_feature_joints(m.skeleton, options.poses);
    const int take = static_cast<int>(lib.takes.size());
    lib.takes.push_back({m.source, group, m.num_frames, m.fps, report, m.warnings});

    const TakeAnalysis analysis = analyze_take(m, options.analysis);
    std::vector<ClipRange> ranges;
    if (options.segment) {
      ranges = segment_at_contacts(m.num_frames, m.fps, analysis.contacts, take, options.segments);
    } else {
      ranges = {{take, 0, m.num_frames - 1}};
    }
    for (const ClipRange& r : ranges) {
      lib.clips.push_back({take, r, tag_clip(m, analysis, r, options.tags)});
      lib.poses.push_back(clip_poses(m, analysis, r, group_joints[group], group, options.poses));
    }
    if (options.keep_motions) lib.motions.push_back(std::move(m));
  };
  for (const std::string& file : files) {
    NormalizeReport report;
    Result<Motion> m = options.load ? options.load(file, report)
                                    : load_motion(file, options.import, options.normalize, &report);
    if (!m) {
      lib.errors.push_back(m.error());
      continue;
    }
    if (options.mirror) {
      // The mirror first (it needs the take, which add_take may keep by moving it).
      Result<Motion> mirrored = mirror_motion(*m);
      add_take(std::move(*m), report);
      if (mirrored) {
        add_take(std::move(*mirrored), report);
      } else {
        lib.takes.back().warnings.push_back(mirrored.error() + "; no mirrored take");
      }
    } else {
      add_take(std::move(*m), report);
    }
  }
  lib.num_skeleton_groups = static_cast<int>(groups.size());
  return lib;
}

}  // namespace styleirl
