#include "core/scenario/clip_library.h"

#include <cmath>
#include <filesystem>

#include "core/motion/base/joint_roles.h"

namespace styleirl {

namespace {

std::string take_stem(const std::string& source) {
  const std::string suffix = " (mirrored)";
  if (source.size() > suffix.size() &&
      source.compare(source.size() - suffix.size(), suffix.size(), suffix) == 0) {
    return take_stem(source.substr(0, source.size() - suffix.size())) + suffix;
  }
  return std::filesystem::path(source).stem().string();
}

std::vector<Eigen::Vector2d> start_frame_path(const RootMotion& root, const ClipRange& r) {
  std::vector<Eigen::Vector2d> path;
  const Eigen::Vector2d origin = root.ground[r.first];
  const double heading = root.heading[r.first];
  for (int f = r.first; f <= r.last; ++f) {
    path.push_back(to_facing_frame(root.ground[f] - origin, heading));
  }
  return path;
}

}  // namespace

Result<ClipLibrary> ClipLibrary::make(MotionLibrary lib, const MotionGraph& graph) {
  if (lib.motions.size() != lib.takes.size() || lib.motions.empty()) {
    return Error{"the motion library was built without its takes (keep_motions)"};
  }
  if (graph.num_clips() != static_cast<int>(lib.clips.size())) {
    return Error{"the motion graph has " + std::to_string(graph.num_clips()) +
                 " clips, the library " + std::to_string(lib.clips.size())};
  }
  ClipLibrary out;
  out.errors_ = std::move(lib.errors);
  std::vector<RootMotion> roots;
  for (const Motion& m : lib.motions)
    roots.push_back(extract_root_motion(m, find_joint_roles(m.skeleton)));
  std::vector<int> index_in_take(lib.takes.size(), 0);
  for (size_t c = 0; c < lib.clips.size(); ++c) {
    const LibraryClip& lc = lib.clips[c];
    LibraryClipInfo info;
    info.take = take_stem(lib.takes[lc.take].source);
    info.name = info.take + ":" + std::to_string(index_in_take[lc.take]++);
    info.range = lc.range;
    info.tags = lc.tags;
    info.own = displacement(roots[lc.take], lc.range.first, lc.range.last);
    info.path = start_frame_path(roots[lc.take], lc.range);
    info.start_heading = roots[lc.take].heading[lc.range.first];
    info.head_yaw_rad =
        std::isfinite(lc.tags.head_yaw_to_body_deg) ? lc.tags.head_yaw_to_body_deg * M_PI / 180 : 0;
    for (int32_t s : graph.successors(static_cast<int>(c))) info.successors.push_back(s);
    out.clips_.push_back(std::move(info));
  }
  out.takes_ = std::move(lib.motions);
  return out;
}

Result<ClipLibrary> ClipLibrary::load(const std::vector<std::string>& paths) {
  Result<std::vector<std::string>> files = collect_motion_files(paths);
  if (!files) return Error{files.error()};
  if (files->empty()) return Error{"no motion files (.bvh, .fbx, .gltf, .glb) found"};
  LibraryOptions options;
  options.keep_motions = true;
  MotionLibrary lib = build_library(*files, options);
  if (lib.clips.empty()) {
    return Error{"none of the " + std::to_string(files->size()) +
                 " motion files could be used; the first: " + lib.errors.front()};
  }
  Result<MotionGraph> graph = build_motion_graph(lib.poses);
  if (!graph) return Error{graph.error()};
  return make(std::move(lib), *graph);
}

std::optional<int> ClipLibrary::find(const std::string& name) const {
  for (int c = 0; c < num_clips(); ++c) {
    if (clips_[c].name == name) return c;
  }
  return std::nullopt;
}

}  // namespace styleirl
