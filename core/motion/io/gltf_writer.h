#pragma once
// save_gltf: a Motion as glTF 2.0 through Assimp's exporter (glTF2 for .gltf with its .bin
// beside it, GLB for .glb): one node per joint (end sites included) under a root node, the
// joint's rest transform its offset and the first frame's rotation, and one animation
// sampling every frame: the root's translation and every joint's local rotation, linear, at
// the motion's frame rate. There is no mesh: tools show the skeleton, and retarget from it.

#include <string>

#include "core/motion/base/clip.h"
#include "core/util/result.h"

namespace styleirl {

// The motion must be valid (Motion::validate). Fails naming path when the extension is not
// .gltf or .glb or Assimp cannot write it.
Status save_gltf(const Motion& motion, const std::string& path);

}  // namespace styleirl
