#pragma once
// import_motion: reads one take from a BVH, FBX, glTF or GLB file through Assimp, in the
// file's own units and axes (normalize_motion() then brings it to metres, +Y up).
//
// What it does:
// - BVH text is first checked line by line (bvh_check.h) for precise messages, then read by
//   Assimp from the same buffer.
// - The skeleton is the smallest subtree of the scene holding every animated node and every
//   mesh bone; static nodes above it (a glTF "Z_UP" node, an armature) are folded into the
//   root, so the root's translation and rotation are world values. Joints are listed
//   parents first.
// - The chosen animation is sampled at its key rate (keys are copied when they fall on the
//   frames, as in BVH; otherwise positions are interpolated linearly and rotations by slerp).
//   Joints without a channel keep their rest rotation. Only the root's translation is kept;
//   a warning names any other joint whose translation is animated.
//
// Every failure is one Error whose message starts with the path: no such file, an
// unsupported extension, malformed BVH text, Assimp's own error, no animation, fewer than
// two frames, non-finite values.

#include <filesystem>
#include <string>

#include "core/motion/base/clip.h"
#include "core/util/result.h"

namespace styleirl {

struct ImportOptions {
  int animation = 0;  // which animation of a file that holds several (glTF, FBX)
};

// True for the extensions import_motion() reads: .bvh, .fbx, .gltf, .glb (any case).
bool is_motion_file(const std::filesystem::path& path);

Result<Motion> import_motion(const std::string& path, const ImportOptions& options = {});

}  // namespace styleirl
