// glTF JSON and GLB checks of format_check.h.

#include <cstring>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/motion/io/format_check.h"
#include "core/motion/io/gltf_references.h"

namespace styleirl {

namespace fs = std::filesystem;
using nlohmann::json;

Status check_json_depth(std::string_view text, const std::string& name, int max_depth) {
  int depth = 0;
  bool in_string = false;
  bool escaped = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_depth) {
        return Error{name + ": the JSON nests deeper than " + std::to_string(max_depth) +
                     " levels (at byte " + std::to_string(i + 1) + ")"};
      }
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return {};
}

namespace {

constexpr uint64_t kNone = ~uint64_t{0};  // an index the JSON leaves out

uint32_t read_u32(std::string_view bytes, size_t at) {
  uint32_t v = 0;
  std::memcpy(&v, bytes.data() + at, 4);  // glTF is little-endian, as every host we build for
  return v;
}

// The JSON value at key as a byte count or index: a non-negative integer below 2^53.
Result<uint64_t> size_value(const json& object, const char* key, uint64_t fallback,
                            const std::string& where) {
  const auto it = object.find(key);
  if (it == object.end()) return fallback;
  if (it->is_number_unsigned()) {
    const uint64_t v = it->get<uint64_t>();
    if (v < (uint64_t{1} << 53)) return v;
  } else if (it->is_number_integer() && it->get<int64_t>() >= 0) {
    return static_cast<uint64_t>(it->get<int64_t>());
  }
  return Error{where + "'s " + key + " must be a whole number from 0 to 2^53, got " +
               it->dump().substr(0, 40)};
}

std::string percent_decoded(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size() && std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
      out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

// A URI that is not a data: URI must name a file inside folder (after following links).
Status check_relative_uri(const std::string& uri, const std::string& where,
                          const fs::path& folder) {
  const std::string refused = where + "'s uri '" + uri.substr(0, 80) + "' ";
  for (const std::string& form : {uri, percent_decoded(uri)}) {
    if (form.find(':') != std::string::npos || form.find('\\') != std::string::npos) {
      return Error{refused + "is not a relative path (only files beside the glTF are read)"};
    }
    const fs::path p(form);
    if (p.is_absolute() || p.has_root_path()) {
      return Error{refused + "is an absolute path (only files beside the glTF are read)"};
    }
    for (const fs::path& part : p.lexically_normal()) {
      if (part == "..") return Error{refused + "climbs out of the glTF's folder"};
    }
  }
  std::error_code ec;
  const fs::path base = fs::weakly_canonical(folder.empty() ? fs::path(".") : folder, ec);
  const fs::path target = fs::weakly_canonical(base / uri, ec);
  if (ec) return Error{refused + "cannot be resolved: " + ec.message()};
  const auto [b, t] = std::mismatch(base.begin(), base.end(), target.begin(), target.end());
  if (b != base.end()) return Error{refused + "leads out of the glTF's folder through a link"};
  return {};
}

// The number of bytes a data: URI holds (base64 or plain).
uint64_t data_uri_bytes(const std::string& uri) {
  const size_t comma = uri.find(',');
  if (comma == std::string::npos) return 0;
  const uint64_t payload = uri.size() - comma - 1;
  return uri.rfind(";base64", comma) != std::string::npos ? payload / 4 * 3 + 3 : payload;
}

class GltfChecker {
 public:
  GltfChecker(const std::string& name, const fs::path& folder, uint64_t glb_bin, uint64_t file)
      : name_(name), folder_(folder), glb_bin_(glb_bin), file_bytes_(file) {}

  Status check(const json& root) {
    if (!root.is_object()) return Error{name_ + ": the glTF JSON is not an object"};
    const auto asset = root.find("asset");
    const std::string version = asset != root.end() && asset->is_object() &&
                                        asset->contains("version") &&
                                        (*asset)["version"].is_string()
                                    ? (*asset)["version"].get<std::string>()
                                    : std::string();
    if (version.rfind("2.", 0) != 0) {
      return Error{name_ + ": glTF asset.version '" + version.substr(0, 20) +
                   "' is not supported (only glTF 2.0 is read)"};
    }
    if (Status s = buffers(root); !s) return s;
    if (Status s = views(root); !s) return s;
    if (Status s = accessors(root); !s) return s;
    if (Status s = images(root); !s) return s;
    return check_gltf_references(root, name_);
  }

 private:
  // The array at key (absent: empty); fails when it is not an array of objects.
  Result<std::vector<const json*>> list(const json& root, const char* key) {
    std::vector<const json*> out;
    const auto it = root.find(key);
    if (it == root.end()) return out;
    if (!it->is_array()) return Error{name_ + ": glTF '" + key + "' is not an array"};
    for (const json& item : *it) {
      if (!item.is_object())
        return Error{name_ + ": an entry of glTF '" + key + "' is not an object"};
      out.push_back(&item);
    }
    return out;
  }

  std::string where(const char* what, size_t i) const {
    return name_ + ": " + what + " " + std::to_string(i);
  }

  Status buffers(const json& root) {
    Result<std::vector<const json*>> list_ = list(root, "buffers");
    if (!list_) return Error{list_.error()};
    for (size_t i = 0; i < list_->size(); ++i) {
      const json& b = *(*list_)[i];
      const std::string at = where("buffer", i);
      Result<uint64_t> length = size_value(b, "byteLength", 0, at);
      if (!length) return Error{length.error()};
      uint64_t holds = 0;
      const auto uri = b.find("uri");
      if (uri == b.end()) {
        if (i != 0 || glb_bin_ == kNoGlbBin) return Error{at + " has no uri"};
        holds = glb_bin_;
      } else if (!uri->is_string()) {
        return Error{at + "'s uri is not a string"};
      } else if (uri->get<std::string>().rfind("data:", 0) == 0) {
        holds = data_uri_bytes(uri->get<std::string>());
      } else {
        if (Status s = check_relative_uri(*uri, at, folder_); !s) return s;
        std::error_code ec;
        const fs::path file = folder_ / uri->get<std::string>();
        holds = fs::is_regular_file(file, ec) ? fs::file_size(file, ec) : 0;
        if (ec || !fs::is_regular_file(file, ec)) {
          return Error{at + "'s file '" + uri->get<std::string>().substr(0, 80) + "' is missing"};
        }
      }
      if (*length > holds) {
        return Error{at + " declares " + std::to_string(*length) + " bytes but holds only " +
                     std::to_string(holds)};
      }
      buffer_bytes_.push_back(*length);
    }
    return {};
  }

  Status views(const json& root) {
    Result<std::vector<const json*>> list_ = list(root, "bufferViews");
    if (!list_) return Error{list_.error()};
    for (size_t i = 0; i < list_->size(); ++i) {
      const json& v = *(*list_)[i];
      const std::string at = where("bufferView", i);
      Result<uint64_t> buffer = size_value(v, "buffer", kNone, at);
      Result<uint64_t> offset = size_value(v, "byteOffset", 0, at);
      Result<uint64_t> length = size_value(v, "byteLength", 0, at);
      Result<uint64_t> stride = size_value(v, "byteStride", 0, at);
      for (const Result<uint64_t>* r : {&buffer, &offset, &length, &stride}) {
        if (!*r) return Error{r->error()};
      }
      if (*buffer >= buffer_bytes_.size()) return Error{at + " names no buffer"};
      if (*offset + *length > buffer_bytes_[*buffer]) {
        return Error{at + " runs past the end of buffer " + std::to_string(*buffer) + " (" +
                     std::to_string(*offset) + " + " + std::to_string(*length) + " > " +
                     std::to_string(buffer_bytes_[*buffer]) + " bytes)"};
      }
      if (*stride > 255) return Error{at + "'s byteStride is more than 255"};
      views_.push_back({*length, *stride});
    }
    return {};
  }

  Status accessors(const json& root) {
    Result<std::vector<const json*>> list_ = list(root, "accessors");
    if (!list_) return Error{list_.error()};
    uint64_t zero_bytes = 0;
    const uint64_t zero_budget = kGltfZeroAccessorBudget + 16 * file_bytes_;
    for (size_t i = 0; i < list_->size(); ++i) {
      const json& a = *(*list_)[i];
      const std::string at = where("accessor", i);
      Result<uint64_t> element = element_bytes(a, at);
      if (!element) return Error{element.error()};
      Result<uint64_t> count = size_value(a, "count", 0, at);
      Result<uint64_t> offset = size_value(a, "byteOffset", 0, at);
      Result<uint64_t> view = size_value(a, "bufferView", kNone, at);
      for (const Result<uint64_t>* r : {&count, &offset, &view}) {
        if (!*r) return Error{r->error()};
      }
      if (*view == kNone) {
        zero_bytes += *count * *element;
        if (zero_bytes > zero_budget) {
          return Error{at + " brings the accessors without a bufferView to more than " +
                       std::to_string(zero_budget >> 20) + " MiB"};
        }
      } else if (Status s = fits(at, *view, *offset, *count, *element); !s) {
        return s;
      }
      if (Status s = sparse(a, at, *count, *element); !s) return s;
    }
    return {};
  }

  // A sparse accessor's indices and values must fit in their views.
  Status sparse(const json& a, const std::string& at, uint64_t count, uint64_t element) {
    const auto sp = a.find("sparse");
    if (sp == a.end()) return {};
    if (!sp->is_object()) return Error{at + "'s sparse is not an object"};
    Result<uint64_t> n = size_value(*sp, "count", 0, at + "'s sparse");
    if (!n) return Error{n.error()};
    if (*n > count) return Error{at + "'s sparse count is more than its count"};
    for (const char* part : {"indices", "values"}) {
      const auto it = sp->find(part);
      if (it == sp->end() || !it->is_object()) {
        return Error{at + "'s sparse " + part + " is missing"};
      }
      const std::string where = at + "'s sparse " + part;
      Result<uint64_t> view = size_value(*it, "bufferView", kNone, where);
      Result<uint64_t> offset = size_value(*it, "byteOffset", 0, where);
      if (!view) return Error{view.error()};
      if (!offset) return Error{offset.error()};
      uint64_t size = element;
      if (part[0] == 'i') {
        const auto c = it->find("componentType");
        const int64_t type = c != it->end() && c->is_number_integer() ? c->get<int64_t>() : 0;
        size = type == 5121 ? 1 : type == 5123 ? 2 : type == 5125 ? 4 : 0;
        if (size == 0) return Error{where + " has no known componentType"};
      }
      if (*view == kNone) return Error{where + " names no bufferView"};
      if (Status s = fits(where, *view, *offset, *n, size); !s) return s;
    }
    return {};
  }

  Status fits(const std::string& at, uint64_t view, uint64_t offset, uint64_t count,
              uint64_t element) {
    if (view >= views_.size()) return Error{at + " names no bufferView"};
    if (count == 0) return {};
    const uint64_t stride = views_[view].stride ? views_[view].stride : element;
    const uint64_t needed = offset + stride * (count - 1) + element;
    if (needed > views_[view].length) {
      return Error{at + " needs " + std::to_string(needed) + " bytes of bufferView " +
                   std::to_string(view) + ", which has " + std::to_string(views_[view].length)};
    }
    return {};
  }

  Result<uint64_t> element_bytes(const json& a, const std::string& at) {
    const auto type = a.find("type");
    const auto component = a.find("componentType");
    static const std::vector<std::pair<std::string, uint64_t>> kTypes = {
        {"SCALAR", 1}, {"VEC2", 2}, {"VEC3", 3}, {"VEC4", 4},
        {"MAT2", 4},   {"MAT3", 9}, {"MAT4", 16}};
    uint64_t components = 0;
    for (const auto& [t, n] : kTypes) {
      if (type != a.end() && *type == t) components = n;
    }
    if (components == 0) return Error{at + " has no known type (SCALAR, VEC2 ... MAT4)"};
    uint64_t bytes = 0;
    if (component != a.end() && component->is_number_integer()) {
      const int64_t c = component->get<int64_t>();
      bytes = c == 5120 || c == 5121   ? 1
              : c == 5122 || c == 5123 ? 2
              : c == 5125 || c == 5126 ? 4
                                       : 0;
    }
    if (bytes == 0) return Error{at + " has no known componentType"};
    return components * bytes;
  }

  Status images(const json& root) {
    Result<std::vector<const json*>> list_ = list(root, "images");
    if (!list_) return Error{list_.error()};
    for (size_t i = 0; i < list_->size(); ++i) {
      const auto uri = (*list_)[i]->find("uri");
      if (uri == (*list_)[i]->end() || !uri->is_string()) continue;
      if (uri->get<std::string>().rfind("data:", 0) == 0) continue;
      if (Status s = check_relative_uri(*uri, where("image", i), folder_); !s) return s;
    }
    return {};
  }

  struct View {
    uint64_t length, stride;
  };
  const std::string& name_;
  const fs::path& folder_;
  uint64_t glb_bin_;
  uint64_t file_bytes_;
  std::vector<uint64_t> buffer_bytes_;
  std::vector<View> views_;
};

}  // namespace

Status check_gltf_json(std::string_view text, const std::string& name, const fs::path& folder,
                       uint64_t glb_bin_bytes, uint64_t file_bytes) {
  if (Status s = check_json_depth(text, name, kMaxJsonDepth); !s) return s;
  json root;
  try {
    root = json::parse(text.begin(), text.end());
  } catch (const json::exception& e) {
    std::string what = e.what();
    const size_t bracket = what.find("] ");
    if (bracket != std::string::npos) what = what.substr(bracket + 2);
    return Error{name + ": the glTF JSON is not valid: " + what.substr(0, 160)};
  }
  return GltfChecker(name, folder, glb_bin_bytes, file_bytes).check(root);
}

Status check_glb(std::string_view bytes, const std::string& name, const fs::path& folder) {
  if (bytes.size() < 20) {
    return Error{name + ": a GLB needs a 12-byte header and a chunk header, the file has " +
                 std::to_string(bytes.size()) + " bytes"};
  }
  const uint32_t version = read_u32(bytes, 4);
  const uint32_t length = read_u32(bytes, 8);
  if (version != 2) {
    return Error{name + ": GLB version " + std::to_string(version) +
                 " is not supported (only glTF 2.0 is read)"};
  }
  if (length > bytes.size()) {
    return Error{name + ": the GLB header declares " + std::to_string(length) +
                 " bytes but the file holds only " + std::to_string(bytes.size())};
  }
  if (length < 20)
    return Error{name + ": the GLB header declares only " + std::to_string(length) + " bytes"};
  const std::string_view glb = bytes.substr(0, length);
  const uint64_t json_length = read_u32(glb, 12);
  if (read_u32(glb, 16) != 0x4E4F534Au) return Error{name + ": the GLB's first chunk is not JSON"};
  if (20 + json_length > glb.size()) {
    return Error{name + ": the GLB's JSON chunk declares " + std::to_string(json_length) +
                 " bytes but only " + std::to_string(glb.size() - 20) + " follow"};
  }
  uint64_t bin = kNoGlbBin;
  for (uint64_t pos = 20 + json_length; pos + 8 <= glb.size();) {
    const uint64_t chunk = read_u32(glb, pos);
    if (pos + 8 + chunk > glb.size()) {
      return Error{name + ": a GLB chunk at byte " + std::to_string(pos) + " declares " +
                   std::to_string(chunk) + " bytes but only " +
                   std::to_string(glb.size() - pos - 8) + " follow"};
    }
    if (read_u32(glb, pos + 4) == 0x004E4942u && bin == kNoGlbBin) bin = chunk;
    pos += 8 + chunk;
  }
  return check_gltf_json(glb.substr(20, json_length), name, folder, bin, bytes.size());
}

}  // namespace styleirl
