#include "core/motion/io/gltf_writer.h"

#include <filesystem>
#include <memory>

#include <assimp/scene.h>
#include <assimp/Exporter.hpp>

namespace styleirl {

namespace {

aiVector3D to_ai(const Eigen::Vector3d& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}

aiQuaternion to_ai(const Eigen::Quaterniond& q) {
  return {static_cast<float>(q.w()), static_cast<float>(q.x()), static_cast<float>(q.y()),
          static_cast<float>(q.z())};
}

// The joints as a node tree (parents come first, so each parent exists when its child does).
aiNode* make_nodes(const Motion& m) {
  const Skeleton& sk = m.skeleton;
  const int n = sk.num_joints();
  std::vector<aiNode*> nodes(static_cast<size_t>(n));
  std::vector<std::vector<aiNode*>> children(static_cast<size_t>(n));
  for (int j = 0; j < n; ++j) {
    nodes[j] = new aiNode(sk.names[j]);
    const Eigen::Vector3d t = j == 0 ? m.root_translations[0] : sk.offsets[j];
    const aiQuaternion r = to_ai(m.rotations[static_cast<size_t>(j)]);
    nodes[j]->mTransformation = aiMatrix4x4(aiVector3D(1, 1, 1), r, to_ai(t));
    if (j > 0) children[static_cast<size_t>(sk.parents[j])].push_back(nodes[j]);
  }
  auto* root = new aiNode("motion");
  root->mNumChildren = 1;
  root->mChildren = new aiNode* [1] { nodes[0] };
  nodes[0]->mParent = root;
  for (int j = 0; j < n; ++j) {
    const std::vector<aiNode*>& c = children[static_cast<size_t>(j)];
    if (c.empty()) continue;
    nodes[j]->mNumChildren = static_cast<unsigned>(c.size());
    nodes[j]->mChildren = new aiNode*[c.size()];
    for (size_t k = 0; k < c.size(); ++k) {
      nodes[j]->mChildren[k] = c[k];
      c[k]->mParent = nodes[j];
    }
  }
  return root;
}

aiNodeAnim* make_channel(const Motion& m, int j) {
  auto* ch = new aiNodeAnim();
  ch->mNodeName = aiString(m.skeleton.names[j]);
  const unsigned frames = static_cast<unsigned>(m.num_frames);
  const unsigned positions = j == 0 ? frames : 1;
  ch->mNumPositionKeys = positions;
  ch->mPositionKeys = new aiVectorKey[positions];
  for (unsigned f = 0; f < positions; ++f) {
    ch->mPositionKeys[f] =
        aiVectorKey(f, to_ai(j == 0 ? m.root_translations[f] : m.skeleton.offsets[j]));
  }
  ch->mNumRotationKeys = frames;
  ch->mRotationKeys = new aiQuatKey[frames];
  for (unsigned f = 0; f < frames; ++f) {
    const size_t at = static_cast<size_t>(f) * m.num_joints() + j;
    ch->mRotationKeys[f] = aiQuatKey(f, to_ai(m.rotations[at]));
  }
  ch->mNumScalingKeys = 1;
  ch->mScalingKeys = new aiVectorKey[1]{aiVectorKey(0, aiVector3D(1, 1, 1))};
  return ch;
}

}  // namespace

Status save_gltf(const Motion& m, const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  const char* format = ext == ".gltf" ? "gltf2" : ext == ".glb" ? "glb2" : nullptr;
  if (!format) return Error{path + ": a glTF file must be named .gltf or .glb"};
  if (m.num_frames < 1 || m.num_joints() < 1) return Error{path + ": the motion is empty"};
  aiScene scene;
  scene.mRootNode = make_nodes(m);
  scene.mMaterials = new aiMaterial* [1] { new aiMaterial() };
  scene.mNumMaterials = 1;
  auto* anim = new aiAnimation();
  anim->mName = aiString(std::filesystem::path(m.source).stem().string());
  anim->mTicksPerSecond = m.fps;
  anim->mDuration = m.num_frames - 1;
  std::vector<aiNodeAnim*> channels;
  for (int j = 0; j < m.num_joints(); ++j) channels.push_back(make_channel(m, j));
  anim->mNumChannels = static_cast<unsigned>(channels.size());
  anim->mChannels = new aiNodeAnim*[channels.size()];
  std::copy(channels.begin(), channels.end(), anim->mChannels);
  scene.mNumAnimations = 1;
  scene.mAnimations = new aiAnimation* [1] { anim };
  Assimp::Exporter exporter;
  // The glTF exporter finds the folder for its .bin from the path, so it is given in full.
  std::error_code ec;
  const std::string full = std::filesystem::absolute(path, ec).string();
  if (exporter.Export(&scene, format, ec ? path : full) != aiReturn_SUCCESS) {
    const std::string why = exporter.GetErrorString();
    return Error{path + ": the glTF export failed" + (why.empty() ? "" : ": " + why)};
  }
  return {};
}

}  // namespace styleirl
