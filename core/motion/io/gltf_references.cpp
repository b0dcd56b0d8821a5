// check_gltf_references of gltf_references.h.

#include "core/motion/io/gltf_references.h"

#include <cstdint>
#include <vector>

namespace styleirl {
namespace {

using nlohmann::json;

class References {
 public:
  References(const json& root, const std::string& name) : root_(root), name_(name) {}

  Status check() {
    for (const char* key : {"scenes", "nodes", "meshes", "skins", "animations", "textures",
                            "images", "materials", "accessors", "samplers", "cameras"}) {
      if (Status s = objects(root_, key, name_ + ": glTF '" + key + "'"); !s) return s;
    }
    if (Status s = index(root_, "scene", "scenes", name_ + ": glTF", false); !s) return s;
    if (Status s = each("scenes", &References::scene); !s) return s;
    if (Status s = each("nodes", &References::node); !s) return s;
    if (Status s = forest(); !s) return s;
    if (Status s = each("meshes", &References::mesh); !s) return s;
    if (Status s = each("skins", &References::skin); !s) return s;
    if (Status s = each("animations", &References::animation); !s) return s;
    if (Status s = each("textures", &References::texture); !s) return s;
    if (Status s = each("images", &References::image); !s) return s;
    return each("materials", &References::material);
  }

 private:
  using Check = Status (References::*)(const json&, const std::string&);

  // Fails unless holder[key] is absent or an array of objects.
  static Status objects(const json& holder, const char* key, const std::string& at) {
    const auto it = holder.find(key);
    if (it == holder.end()) return {};
    if (!it->is_array()) return Error{at + " is not an array"};
    for (const json& item : *it) {
      if (!item.is_object()) return Error{"an entry of " + at + " is not an object"};
    }
    return {};
  }

  Status each(const char* key, Check rule) {
    const auto it = root_.find(key);
    if (it == root_.end()) return {};
    std::string what(key);
    what.pop_back();  // "nodes" -> "node"
    if (what == "meshe") what = "mesh";
    for (size_t i = 0; i < it->size(); ++i) {
      if (Status s = (this->*rule)((*it)[i], name_ + ": " + what + " " + std::to_string(i)); !s)
        return s;
    }
    return {};
  }

  size_t count(const char* kind) const {
    const auto it = root_.find(kind);
    return it != root_.end() && it->is_array() ? it->size() : 0;
  }

  // holder[key] names an entry of root[kind] (may be absent unless required).
  Status index(const json& holder, const char* key, const char* kind, const std::string& at,
               bool required) const {
    const auto it = holder.find(key);
    if (it == holder.end()) {
      if (!required) return {};
      return Error{at + " has no " + key};
    }
    return names(*it, kind, at + "'s " + key);
  }

  Status names(const json& value, const char* kind, const std::string& at) const {
    if (!value.is_number_unsigned() || value.get<uint64_t>() >= count(kind)) {
      return Error{at + " names no entry of '" + kind + "' (it has " + std::to_string(count(kind)) +
                   ")"};
    }
    return {};
  }

  // holder[key] is an array of indices into root[kind] (absent allowed unless required, then
  // it must also be non-empty).
  Status index_list(const json& holder, const char* key, const char* kind, const std::string& at,
                    bool required) const {
    const auto it = holder.find(key);
    if (it == holder.end() || (it->is_array() && it->empty())) {
      if (!required) return {};
      return Error{at + " has no " + key};
    }
    if (!it->is_array()) return Error{at + "'s " + key + " is not an array"};
    for (const json& v : *it) {
      if (Status s = names(v, kind, at + "'s " + key); !s) return s;
    }
    return {};
  }

  // Every value of the object holder[key] names an accessor.
  Status accessor_map(const json& holder, const char* key, const std::string& at,
                      bool required) const {
    const auto it = holder.find(key);
    if (it == holder.end()) {
      if (!required) return {};
      return Error{at + " has no " + key};
    }
    if (!it->is_object()) return Error{at + "'s " + key + " is not an object"};
    for (const auto& [attribute, v] : it->items()) {
      if (Status s = names(v, "accessors", at + "'s " + key + " " + attribute.substr(0, 40)); !s)
        return s;
    }
    return {};
  }

  const json& accessor(uint64_t i) const { return root_["accessors"][i]; }

  Status scene(const json& s, const std::string& at) {
    return index_list(s, "nodes", "nodes", at, false);
  }

  Status node(const json& n, const std::string& at) {
    if (Status s = index_list(n, "children", "nodes", at, false); !s) return s;
    if (Status s = index(n, "mesh", "meshes", at, false); !s) return s;
    if (Status s = index(n, "skin", "skins", at, false); !s) return s;
    return index(n, "camera", "cameras", at, false);
  }

  // No node is the child of two nodes, and following parents from any node ends at a root.
  Status forest() {
    const size_t n = count("nodes");
    std::vector<int64_t> parent(n, -1);
    for (size_t i = 0; i < n; ++i) {
      const json& node = root_["nodes"][i];
      const auto children = node.find("children");
      if (children == node.end()) continue;
      for (const json& c : *children) {
        const uint64_t child = c.get<uint64_t>();
        if (parent[child] != -1 || child == i) {
          return Error{name_ + ": node " + std::to_string(child) +
                       " has more than one parent (the node hierarchy must be a tree)"};
        }
        parent[child] = static_cast<int64_t>(i);
      }
    }
    for (size_t i = 0; i < n; ++i) {
      int64_t at = static_cast<int64_t>(i);
      for (size_t steps = 0; at != -1; ++steps, at = parent[static_cast<size_t>(at)]) {
        if (steps > n) {
          return Error{name_ + ": node " + std::to_string(i) +
                       " is its own ancestor (the node hierarchy has a cycle)"};
        }
      }
    }
    return {};
  }

  Status mesh(const json& m, const std::string& at) {
    if (Status s = objects(m, "primitives", at + "'s primitives"); !s) return s;
    const auto primitives = m.find("primitives");
    if (primitives == m.end() || primitives->empty()) return Error{at + " has no primitives"};
    for (size_t i = 0; i < primitives->size(); ++i) {
      const json& p = (*primitives)[i];
      const std::string where = at + "'s primitive " + std::to_string(i);
      if (Status s = accessor_map(p, "attributes", where, true); !s) return s;
      if (Status s = index(p, "indices", "accessors", where, false); !s) return s;
      if (Status s = index(p, "material", "materials", where, false); !s) return s;
      if (Status s = objects(p, "targets", where + "'s targets"); !s) return s;
      const auto targets = p.find("targets");
      if (targets == p.end()) continue;
      for (const json& t : *targets) {
        for (const auto& [attribute, v] : t.items()) {
          if (Status s = names(v, "accessors", where + "'s target " + attribute.substr(0, 40)); !s)
            return s;
        }
      }
    }
    return {};
  }

  Status skin(const json& k, const std::string& at) {
    if (Status s = index_list(k, "joints", "nodes", at, true); !s) return s;
    if (Status s = index(k, "skeleton", "nodes", at, false); !s) return s;
    if (k.find("inverseBindMatrices") == k.end()) {
      return Error{at +
                   " has no inverseBindMatrices, which the glTF reader of this Assimp "
                   "cannot do without; export the skin with its inverse bind matrices"};
    }
    if (Status s = index(k, "inverseBindMatrices", "accessors", at, true); !s) return s;
    const json& a = accessor(k["inverseBindMatrices"].get<uint64_t>());
    const uint64_t matrices = a.value("count", uint64_t{0});
    if (a.value("type", std::string()) != "MAT4" || matrices < k["joints"].size()) {
      return Error{at + "'s inverseBindMatrices is not a MAT4 accessor with a matrix per joint"};
    }
    return {};
  }

  Status animation(const json& anim, const std::string& at) {
    if (Status s = objects(anim, "samplers", at + "'s samplers"); !s) return s;
    if (Status s = objects(anim, "channels", at + "'s channels"); !s) return s;
    const auto samplers = anim.find("samplers");
    const size_t sampler_count = samplers == anim.end() ? 0 : samplers->size();
    for (size_t i = 0; i < sampler_count; ++i) {
      const json& s = (*samplers)[i];
      const std::string where = at + "'s sampler " + std::to_string(i);
      if (Status r = index(s, "input", "accessors", where, true); !r) return r;
      if (Status r = index(s, "output", "accessors", where, true); !r) return r;
      if (accessor(s["input"].get<uint64_t>()).value("type", std::string()) != "SCALAR") {
        return Error{where + "'s input is not a SCALAR accessor (key times)"};
      }
    }
    const auto channels = anim.find("channels");
    if (channels == anim.end()) return {};
    for (size_t i = 0; i < channels->size(); ++i) {
      const json& c = (*channels)[i];
      const std::string where = at + "'s channel " + std::to_string(i);
      const auto sampler = c.find("sampler");
      if (sampler == c.end() || !sampler->is_number_unsigned() ||
          sampler->get<uint64_t>() >= sampler_count) {
        return Error{where + "'s sampler names none of the animation's " +
                     std::to_string(sampler_count) + " samplers"};
      }
      const auto target = c.find("target");
      if (target == c.end() || !target->is_object()) return Error{where + " has no target"};
      if (Status s = index(*target, "node", "nodes", where + "'s target", true); !s) return s;
      const auto path = target->find("path");
      if (path == target->end() || !path->is_string()) {
        return Error{where + "'s target has no path"};
      }
    }
    return {};
  }

  Status texture(const json& t, const std::string& at) {
    if (Status s = index(t, "source", "images", at, false); !s) return s;
    return index(t, "sampler", "samplers", at, false);
  }

  Status image(const json& i, const std::string& at) {
    return index(i, "bufferView", "bufferViews", at, false);
  }

  Status texture_info(const json& holder, const char* key, const std::string& at) {
    const auto it = holder.find(key);
    if (it == holder.end()) return {};
    if (!it->is_object()) return Error{at + "'s " + key + " is not an object"};
    return index(*it, "index", "textures", at + "'s " + key, true);
  }

  Status material(const json& m, const std::string& at) {
    for (const char* key : {"normalTexture", "occlusionTexture", "emissiveTexture"}) {
      if (Status s = texture_info(m, key, at); !s) return s;
    }
    const auto pbr = m.find("pbrMetallicRoughness");
    if (pbr == m.end()) return {};
    if (!pbr->is_object()) return Error{at + "'s pbrMetallicRoughness is not an object"};
    for (const char* key : {"baseColorTexture", "metallicRoughnessTexture"}) {
      if (Status s = texture_info(*pbr, key, at); !s) return s;
    }
    return {};
  }

  const json& root_;
  const std::string& name_;
};

}  // namespace

Status check_gltf_references(const json& root, const std::string& name) {
  return References(root, name).check();
}

}  // namespace styleirl
