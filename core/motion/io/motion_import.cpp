#include "core/motion/io/motion_import.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include <assimp/config.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "core/motion/io/bvh_check.h"
#include "core/motion/io/format_check.h"

namespace styleirl {

namespace {

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

Eigen::Vector3d to_eigen(const aiVector3D& v) { return {v.x, v.y, v.z}; }
Eigen::Quaterniond to_eigen(const aiQuaternion& q) {
  return Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized();
}
Eigen::Matrix4d to_eigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d e;
  for (unsigned r = 0; r < 4; ++r) {
    for (unsigned c = 0; c < 4; ++c) e(r, c) = m[r][c];
  }
  return e;
}

// A rigid transform with uniform scale, taken from a node matrix.
struct Similarity {
  double scale = 1;
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
};

// Splits m into scale, rotation and translation; reports non-uniform scale or a mirror.
Similarity decompose(const Eigen::Matrix4d& m, bool& uniform) {
  Similarity s;
  Eigen::Matrix3d linear = m.topLeftCorner<3, 3>();
  const Eigen::Vector3d scales(linear.col(0).norm(), linear.col(1).norm(), linear.col(2).norm());
  uniform =
      scales.maxCoeff() - scales.minCoeff() <= 1e-4 * scales.maxCoeff() && linear.determinant() > 0;
  s.scale = scales.mean();
  if (s.scale > 0) {
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(linear, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d r = svd.matrixU() * svd.matrixV().transpose();
    if (r.determinant() < 0) r = -r;  // a mirror cannot be a rotation; keep the proper part
    s.rotation = Eigen::Quaterniond(r).normalized();
  }
  s.translation = m.topRightCorner<3, 1>();
  return s;
}

Result<std::string> read_whole_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path + ": cannot open the file"};
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return Error{path + ": reading the file failed"};
  return text.str();
}

template <typename Key>
double key_time(const Key& k) {
  return k.mTime;
}

// Value of a key track at time t (clamped at both ends).
Eigen::Vector3d sample(const aiVectorKey* keys, unsigned n, double t) {
  if (n == 1 || t <= keys[0].mTime) return to_eigen(keys[0].mValue);
  if (t >= keys[n - 1].mTime) return to_eigen(keys[n - 1].mValue);
  const aiVectorKey* hi = std::upper_bound(
      keys, keys + n, t, [](double x, const aiVectorKey& k) { return x < k.mTime; });
  const aiVectorKey* lo = hi - 1;
  const double span = hi->mTime - lo->mTime;
  const double a = span > 0 ? (t - lo->mTime) / span : 0.0;
  return (1 - a) * to_eigen(lo->mValue) + a * to_eigen(hi->mValue);
}

Eigen::Quaterniond sample(const aiQuatKey* keys, unsigned n, double t) {
  if (n == 1 || t <= keys[0].mTime) return to_eigen(keys[0].mValue);
  if (t >= keys[n - 1].mTime) return to_eigen(keys[n - 1].mValue);
  const aiQuatKey* hi =
      std::upper_bound(keys, keys + n, t, [](double x, const aiQuatKey& k) { return x < k.mTime; });
  const aiQuatKey* lo = hi - 1;
  const double span = hi->mTime - lo->mTime;
  const double a = span > 0 ? (t - lo->mTime) / span : 0.0;
  return to_eigen(lo->mValue).slerp(a, to_eigen(hi->mValue)).normalized();
}

// True if keys fall on frame times t0 + f * step for f = 0..frames-1.
template <typename Key>
bool keys_on_frames(const Key* keys, unsigned n, int frames, double t0, double step) {
  if (static_cast<int>(n) != frames) return false;
  for (unsigned i = 0; i < n; ++i) {
    if (std::abs(keys[i].mTime - (t0 + i * step)) > 1e-3 * step) return false;
  }
  return true;
}

std::string format_fps(double fps) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", fps);
  return buf;
}

std::string format_count(double x) {
  if (!std::isfinite(x)) return "infinitely many";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f", x);
  return buf;
}

// Snaps a frame rate read from key spacing to a whole number when it is within 0.01% of one
// (a BVH Frame Time of 0.016667 s is 60 fps, not 59.9988).
double snap_fps(double fps) {
  const double r = std::round(fps);
  return r > 0 && std::abs(fps - r) <= 1e-4 * fps ? r : fps;
}

class SceneReader {
 public:
  SceneReader(const aiScene& scene, const aiAnimation& anim, const std::string& source)
      : scene_(scene), anim_(anim), source_(source) {}

  Result<Motion> read() {
    for (unsigned c = 0; c < anim_.mNumChannels; ++c) {
      const aiNodeAnim* ch = anim_.mChannels[c];
      if (ch && ch->mNumRotationKeys + ch->mNumPositionKeys > 0) {
        channels_[ch->mNodeName.C_Str()] = ch;
      }
    }
    for (unsigned m = 0; m < scene_.mNumMeshes; ++m) {
      for (unsigned b = 0; b < scene_.mMeshes[m]->mNumBones; ++b) {
        bones_.insert(scene_.mMeshes[m]->mBones[b]->mName.C_Str());
      }
    }
    if (channels_.empty()) return Error{source_ + ": the animation animates no node"};
    mark_joints(scene_.mRootNode);
    if (joint_paths_.empty()) {
      return Error{source_ + ": no node of the scene matches the animation's channels"};
    }
    const aiNode* root = skeleton_root();
    Motion motion;
    motion.source = source_;
    add_joints(root, -1, motion.skeleton);
    if (motion.skeleton.num_joints() < 2) {
      return Error{source_ + ": the skeleton has only one joint ('" + motion.skeleton.names[0] +
                   "')"};
    }
    if (Status s = sample_frames(motion); !s) return Error{s.error()};
    return motion;
  }

 private:
  // Records for every node whether its subtree holds a joint (an animated node or a bone),
  // and the path to each joint.
  bool mark_joints(const aiNode* node) {
    path_.push_back(node);
    bool holds = is_joint(node);
    if (holds) joint_paths_.push_back(path_);
    for (unsigned i = 0; i < node->mNumChildren; ++i) {
      if (mark_joints(node->mChildren[i])) holds = true;
    }
    if (holds) holds_joint_.insert(node);
    path_.pop_back();
    return holds;
  }

  bool is_joint(const aiNode* node) const {
    const std::string name = node->mName.C_Str();
    return channels_.count(name) > 0 || bones_.count(name) > 0;
  }

  // The lowest common ancestor of all joints, then down through unanimated nodes with a
  // single joint-holding child (armature and helper nodes).
  const aiNode* skeleton_root() {
    size_t common = joint_paths_[0].size();
    for (const std::vector<const aiNode*>& p : joint_paths_) {
      size_t k = 0;
      while (k < common && k < p.size() && p[k] == joint_paths_[0][k]) ++k;
      common = k;
    }
    const aiNode* root = joint_paths_[0][common - 1];
    while (channels_.count(root->mName.C_Str()) == 0) {
      const aiNode* only = nullptr;
      int count = 0;
      for (unsigned i = 0; i < root->mNumChildren; ++i) {
        if (holds_joint_.count(root->mChildren[i])) {
          only = root->mChildren[i];
          ++count;
        }
      }
      if (count != 1) break;
      root = only;
    }
    // The static transform of everything above the root.
    Eigen::Matrix4d above = Eigen::Matrix4d::Identity();
    for (const aiNode* n = root->mParent; n; n = n->mParent) {
      above = to_eigen(n->mTransformation) * above;
    }
    bool uniform = true;
    above_ = decompose(above, uniform);
    if (!uniform) {
      warnings_.push_back(source_ +
                          ": the nodes above the skeleton scale it unevenly or mirror "
                          "it; their mean scale and rotation are used");
    }
    return root;
  }

  void add_joints(const aiNode* node, int parent, Skeleton& skeleton) {
    Eigen::Matrix4d local = to_eigen(node->mTransformation);
    bool uniform = true;
    const Similarity s = decompose(local, uniform);
    if (std::abs(s.scale - 1) > 1e-3 || !uniform) scaled_nodes_ = true;
    bool has_child = false;
    for (unsigned i = 0; i < node->mNumChildren; ++i) {
      if (included(node->mChildren[i])) has_child = true;
    }
    const bool animated = channels_.count(node->mName.C_Str()) > 0;
    Eigen::Vector3d offset = s.translation;
    Eigen::Quaterniond rest = s.rotation;
    if (parent < 0) {
      offset = above_.scale * (above_.rotation * offset) + above_.translation;
      rest = above_.rotation * rest;
    } else {
      offset *= above_.scale;
    }
    const int self = skeleton.add_joint(node->mName.C_Str(), parent, offset, rest.normalized(),
                                        !animated && !has_child && parent >= 0);
    nodes_.push_back(node);
    for (unsigned i = 0; i < node->mNumChildren; ++i) {
      if (included(node->mChildren[i])) add_joints(node->mChildren[i], self, skeleton);
    }
  }

  // A child belongs to the skeleton if it holds a joint, or if it is a bare leaf (a BVH End
  // Site, a glTF "_end" node): no meshes, no children.
  bool included(const aiNode* child) const {
    return holds_joint_.count(child) > 0 || (child->mNumChildren == 0 && child->mNumMeshes == 0);
  }

  Status sample_frames(Motion& motion) {
    const double tps = anim_.mTicksPerSecond > 0 ? anim_.mTicksPerSecond : 25.0;
    // Key spacing: the median over the channel with the most rotation or position keys.
    const aiNodeAnim* densest = nullptr;
    unsigned most = 0;
    double t0 = std::numeric_limits<double>::infinity();
    double t1 = -std::numeric_limits<double>::infinity();
    std::vector<const aiNodeAnim*> joint_channels(nodes_.size(), nullptr);
    for (size_t j = 0; j < nodes_.size(); ++j) {
      auto it = channels_.find(nodes_[j]->mName.C_Str());
      if (it == channels_.end()) continue;
      const aiNodeAnim* ch = it->second;
      joint_channels[j] = ch;
      for (unsigned n : {ch->mNumRotationKeys, j == 0 ? ch->mNumPositionKeys : 0u}) {
        if (n > most) {
          most = n;
          densest = ch;
        }
      }
      if (ch->mNumRotationKeys > 1) {
        t0 = std::min(t0, ch->mRotationKeys[0].mTime);
        t1 = std::max(t1, ch->mRotationKeys[ch->mNumRotationKeys - 1].mTime);
      }
      if (j == 0 && ch->mNumPositionKeys > 1) {
        t0 = std::min(t0, ch->mPositionKeys[0].mTime);
        t1 = std::max(t1, ch->mPositionKeys[ch->mNumPositionKeys - 1].mTime);
      }
    }
    if (!densest || most < 2 || !(t1 > t0)) {
      return Error{source_ + ": the animation has fewer than 2 frames (no key changes over time)"};
    }
    std::vector<double> gaps;
    const bool by_rotation = densest->mNumRotationKeys == most;
    for (unsigned i = 1; i < most; ++i) {
      const double dt = by_rotation
                            ? densest->mRotationKeys[i].mTime - densest->mRotationKeys[i - 1].mTime
                            : densest->mPositionKeys[i].mTime - densest->mPositionKeys[i - 1].mTime;
      if (dt > 0 && std::isfinite(dt)) gaps.push_back(dt);
    }
    if (gaps.empty()) return Error{source_ + ": the animation's key times do not increase"};
    std::nth_element(gaps.begin(), gaps.begin() + static_cast<long>(gaps.size() / 2), gaps.end());
    const double step_ticks = gaps[gaps.size() / 2];
    motion.fps = snap_fps(tps / step_ticks);
    const double frames_real = (t1 - t0) / step_ticks + 1;
    const int J = motion.num_joints();
    if (!std::isfinite(frames_real) || frames_real * J > static_cast<double>(kMaxJointFrames)) {
      return Error{source_ + ": sampled at its key spacing (" + format_fps(motion.fps) +
                   " fps) the animation has " + format_count(frames_real) + " frames of " +
                   std::to_string(J) + " joints, more than the " + std::to_string(kMaxJointFrames) +
                   " joint-frames (joints x frames) an import may hold"};
    }
    const int frames = static_cast<int>(std::floor(frames_real + 0.5));
    if (frames < 2) return Error{source_ + ": the animation has fewer than 2 frames"};
    motion.num_frames = frames;
    motion.rotations.resize(static_cast<size_t>(frames) * J);
    motion.root_translations.resize(frames);

    for (int j = 0; j < J; ++j) {
      const aiNodeAnim* ch = joint_channels[j];
      const Eigen::Quaterniond fixed = j == 0 ? above_.rotation : Eigen::Quaterniond::Identity();
      if (!ch || ch->mNumRotationKeys == 0) {
        // The rest rotation; for the root it already includes the nodes above.
        for (int f = 0; f < frames; ++f)
          motion.frame_rotations(f)[j] = motion.skeleton.rest_rotations[j];
        continue;
      }
      const bool direct =
          keys_on_frames(ch->mRotationKeys, ch->mNumRotationKeys, frames, t0, step_ticks);
      for (int f = 0; f < frames; ++f) {
        const Eigen::Quaterniond q =
            direct ? to_eigen(ch->mRotationKeys[f].mValue)
                   : sample(ch->mRotationKeys, ch->mNumRotationKeys, t0 + f * step_ticks);
        motion.frame_rotations(f)[j] = (fixed * q).normalized();
      }
    }
    const aiNodeAnim* root = joint_channels[0];
    const bool root_moves = root && root->mNumPositionKeys > 0;
    const bool direct = root_moves && keys_on_frames(root->mPositionKeys, root->mNumPositionKeys,
                                                     frames, t0, step_ticks);
    for (int f = 0; f < frames; ++f) {
      if (!root_moves) {
        motion.root_translations[f] = motion.skeleton.offsets[0];
        continue;
      }
      const Eigen::Vector3d t =
          direct ? to_eigen(root->mPositionKeys[f].mValue)
                 : sample(root->mPositionKeys, root->mNumPositionKeys, t0 + f * step_ticks);
      motion.root_translations[f] = above_.scale * (above_.rotation * t) + above_.translation;
    }
    warn_about_ignored_channels(motion, joint_channels);
    motion.warnings.insert(motion.warnings.end(), warnings_.begin(), warnings_.end());
    return {};
  }

  void warn_about_ignored_channels(const Motion& motion,
                                   const std::vector<const aiNodeAnim*>& joint_channels) {
    std::vector<std::string> moved;
    bool scaled = scaled_nodes_;
    for (int j = 1; j < motion.num_joints(); ++j) {
      const aiNodeAnim* ch = joint_channels[j];
      if (!ch) continue;
      const Eigen::Vector3d rest = motion.skeleton.offsets[j] / above_.scale;
      const double tolerance = 0.01 * std::max(rest.norm(), 1e-6);
      for (unsigned k = 0; k < ch->mNumPositionKeys; ++k) {
        if ((to_eigen(ch->mPositionKeys[k].mValue) - rest).norm() > tolerance) {
          moved.push_back(motion.skeleton.names[j]);
          break;
        }
      }
      for (unsigned k = 0; k < ch->mNumScalingKeys && !scaled; ++k) {
        if ((to_eigen(ch->mScalingKeys[k].mValue) - Eigen::Vector3d::Ones()).norm() > 1e-3)
          scaled = true;
      }
    }
    if (!moved.empty()) {
      std::string list;
      for (size_t i = 0; i < moved.size() && i < 5; ++i) list += (i ? ", '" : "'") + moved[i] + "'";
      if (moved.size() > 5) list += " and " + std::to_string(moved.size() - 5) + " more";
      warnings_.push_back(source_ + ": the translation of " + list +
                          " is animated; only the root's translation is kept");
    }
    if (scaled) warnings_.push_back(source_ + ": joint scaling is ignored");
  }

  const aiScene& scene_;
  const aiAnimation& anim_;
  const std::string& source_;
  std::unordered_map<std::string, const aiNodeAnim*> channels_;
  std::unordered_set<std::string> bones_;
  std::unordered_set<const aiNode*> holds_joint_;
  std::vector<const aiNode*> path_;
  std::vector<std::vector<const aiNode*>> joint_paths_;
  std::vector<const aiNode*> nodes_;  // the skeleton's joints, in skeleton order
  Similarity above_;
  bool scaled_nodes_ = false;
  std::vector<std::string> warnings_;
};

}  // namespace

bool is_motion_file(const std::filesystem::path& path) {
  const std::string ext = lower_extension(path);
  return ext == ".bvh" || ext == ".fbx" || ext == ".gltf" || ext == ".glb";
}

namespace {

// The file's bytes, with its format found and checked (format_check.h). A file that is not
// BVH by content but is named .bvh gets check_bvh_text's precise message.
struct CheckedFile {
  std::string bytes;
  MotionFormat format = MotionFormat::kBvh;
  BvhSummary bvh;  // for BVH text
};

Result<CheckedFile> read_and_check(const std::string& path) {
  std::error_code ec;
  const uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxMotionFileBytes) {
    return Error{path + ": the file is larger than " + std::to_string(kMaxMotionFileBytes >> 30) +
                 " GiB"};
  }
  Result<std::string> bytes = read_whole_file(path);
  if (!bytes) return Error{bytes.error()};
  CheckedFile file;
  file.bytes = std::move(bytes).value();
  Result<MotionFormat> format = sniff_motion_format(file.bytes, path);
  if (!format && lower_extension(path) != ".bvh") return Error{format.error()};
  file.format = format ? *format : MotionFormat::kBvh;
  if (file.format == MotionFormat::kBvh) {
    Result<BvhSummary> checked = check_bvh_text(file.bytes, path);
    if (!checked) return Error{checked.error()};
    file.bvh = std::move(checked).value();
    return file;
  }
  const std::string ext = lower_extension(path);
  const std::string expected = std::string(".") + motion_format_hint(file.format);
  if ((file.format == MotionFormat::kGltf || file.format == MotionFormat::kGlb) &&
      ext != expected) {
    // Assimp resolves a glTF's buffer files from its name, so the name must say what it is.
    return Error{path + ": holds " + motion_format_name(file.format) + " but is named '" + ext +
                 "'; rename it to " + expected};
  }
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  if (Status s = check_motion_content(file.format, file.bytes, path, folder); !s) {
    return Error{s.error()};
  }
  return file;
}

}  // namespace

Result<Motion> import_motion(const std::string& path, const ImportOptions& options) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return Error{path + ": no such file"};
  if (std::filesystem::is_directory(path, ec)) return Error{path + ": is a directory, not a file"};
  if (!is_motion_file(path)) {
    const std::string ext = lower_extension(path);
    return Error{path + ": unsupported format '" +
                 (ext.empty() ? std::string("(no extension)") : ext) +
                 "' (motion files are .bvh, .fbx, .gltf or .glb)"};
  }
  Result<CheckedFile> file = read_and_check(path);
  if (!file) return Error{file.error()};
  const bool bvh = file->format == MotionFormat::kBvh;
  const BvhSummary& summary = file->bvh;

  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_NO_SKELETON_MESHES, true);
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);
  const aiScene* scene = nullptr;
  try {
    if (file->format == MotionFormat::kGltf || file->format == MotionFormat::kGlb) {
      file->bytes = std::string();  // Assimp reads it again, with the buffer files beside it
      scene = importer.ReadFile(path, 0);
    } else {
      // From the bytes checked, with the reader their content calls for.
      scene = importer.ReadFileFromMemory(file->bytes.data(), file->bytes.size(), 0,
                                          motion_format_hint(file->format));
      std::string().swap(file->bytes);  // Assimp holds what it needs
    }
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    return Error{path + ": Assimp failed: " + e.what()};
  }
  if (!scene) {
    std::string why = importer.GetErrorString();
    while (!why.empty() && (why.back() == '\n' || why.back() == ' ')) why.pop_back();
    return Error{path + ": Assimp could not read it" + (why.empty() ? "" : ": " + why)};
  }
  if (scene->mNumAnimations == 0 || !scene->mRootNode) return Error{path + ": holds no animation"};
  if (options.animation < 0 || options.animation >= static_cast<int>(scene->mNumAnimations)) {
    return Error{path + ": has " + std::to_string(scene->mNumAnimations) +
                 " animation(s); there is no animation " + std::to_string(options.animation)};
  }
  const aiAnimation* anim = scene->mAnimations[options.animation];
  if (!anim) return Error{path + ": holds no animation"};

  SceneReader reader(*scene, *anim, path);
  Result<Motion> motion = reader.read();
  if (!motion) return motion;
  if (bvh) {
    motion->root_offset_ambiguous =
        summary.root_has_position_channels && summary.root_offset.norm() > 0;
    motion->warnings.insert(motion->warnings.begin(), summary.warnings.begin(),
                            summary.warnings.end());
    if (motion->num_frames != summary.declared_frames) {
      motion->warnings.push_back(path + ": Assimp read " + std::to_string(motion->num_frames) +
                                 " frames of the " + std::to_string(summary.declared_frames) +
                                 " declared");
    }
  }
  if (Status s = motion->validate(); !s) return Error{s.error()};
  return motion;
}

}  // namespace styleirl
