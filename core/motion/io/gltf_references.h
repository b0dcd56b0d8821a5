// Private to core/motion/io: the glTF pre-check of the references between a document's objects.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "core/util/result.h"

namespace styleirl {

// Every index a glTF 2.0 document holds names an object that exists, of the kind the
// specification requires: scene → scenes; scenes' and nodes' node lists → nodes; a node's mesh,
// skin and camera; a primitive's attributes, indices, targets and material; a skin's joints,
// skeleton and inverse bind matrices (a MAT4 accessor with a matrix per joint); an animation
// channel's sampler and target node; a sampler's input (SCALAR) and output accessors; textures'
// images and samplers; materials' textures; images' buffer views. The node hierarchy must be a
// forest (no node with two parents, no cycle). Fails with one line naming the first object that
// breaks a rule. Assimp 5.2 (Debian 12) dereferences such references without checking them.
//
// Beyond the specification, a skin must give its inverseBindMatrices: Assimp 5.2 crashes on a
// skin without them, although glTF allows it (identity matrices).
Status check_gltf_references(const nlohmann::json& root, const std::string& name);

}  // namespace styleirl
