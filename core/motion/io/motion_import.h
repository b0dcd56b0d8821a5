#pragma once
// import_motion: reads one take from a BVH, FBX, glTF or GLB file through Assimp, in the
// file's own units and axes (normalize_motion() then brings it to metres, +Y up).
//
// What it does:
// - The file's bytes are read once and checked by what they are, never by the file's name
//   (format_check.h): BVH text line by line (bvh_check.h), glTF JSON, GLB, binary and ASCII
//   FBX for nesting depth and declared sizes; anything else is refused. BVH and FBX are then
//   read by Assimp from the same bytes with the reader their content calls for; glTF and GLB
//   must be named .gltf and .glb (Assimp finds their buffer files beside them).
// - The skeleton is the smallest subtree of the scene holding every animated node and every
//   mesh bone; static nodes above it (a glTF "Z_UP" node, an armature) are folded into the
//   root, so the root's translation and rotation are world values. Joints are listed
//   parents first.
// - The chosen animation is sampled at its key rate (keys are copied when they fall on the
//   frames, as in BVH; otherwise positions are interpolated linearly and rotations by slerp).
//   Joints without a channel keep their rest rotation. Only the root's translation is kept;
//   a warning names any other joint whose translation is animated.
//
// - The sampled take holds at most kMaxJointFrames joints x frames (about 400 MB of poses
//   downstream); a longer one is refused with a message giving its frames and joints.
//
// Every failure is one Error whose message starts with the path: no such file, an
// unsupported extension, content that is none of the four formats or fails its check,
// Assimp's own error, no animation, fewer than two frames, too many joint-frames, non-finite
// values.

#include <cstdint>
#include <filesystem>
#include <string>

#include "core/motion/base/clip.h"
#include "core/util/result.h"

namespace styleirl {

// Limits on what an import takes on (far beyond any real take: 8,388,608 joint-frames are,
// for example, 70 joints for 33 minutes at 60 fps).
inline constexpr int64_t kMaxJointFrames = int64_t{1} << 23;
inline constexpr uint64_t kMaxMotionFileBytes = uint64_t{2} << 30;

struct ImportOptions {
  int animation = 0;  // which animation of a file that holds several (glTF, FBX)
};

// True for the extensions import_motion() reads: .bvh, .fbx, .gltf, .glb (any case).
bool is_motion_file(const std::filesystem::path& path);

Result<Motion> import_motion(const std::string& path, const ImportOptions& options = {});

}  // namespace styleirl
