#include "core/motion/io/format_check.h"

#include "core/motion/io/bvh_check.h"

namespace styleirl {

namespace {

std::string_view skip_space_and_bom(std::string_view s) {
  if (s.substr(0, 3) == "\xEF\xBB\xBF") s.remove_prefix(3);
  while (!s.empty() && (s[0] == ' ' || s[0] == '\t' || s[0] == '\r' || s[0] == '\n')) {
    s.remove_prefix(1);
  }
  return s;
}

// The first bytes, printable, for "it starts with ..." messages.
std::string opening(std::string_view bytes) {
  std::string s(bytes.substr(0, 16));
  for (char& c : s) {
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
  }
  return s;
}

}  // namespace

const char* motion_format_name(MotionFormat format) {
  switch (format) {
    case MotionFormat::kBvh:
      return "BVH text";
    case MotionFormat::kGltf:
      return "glTF JSON";
    case MotionFormat::kGlb:
      return "GLB";
    case MotionFormat::kFbxBinary:
      return "binary FBX";
    case MotionFormat::kFbxAscii:
      return "ASCII FBX";
  }
  return "?";
}

const char* motion_format_hint(MotionFormat format) {
  switch (format) {
    case MotionFormat::kBvh:
      return "bvh";
    case MotionFormat::kGltf:
      return "gltf";
    case MotionFormat::kGlb:
      return "glb";
    case MotionFormat::kFbxBinary:
    case MotionFormat::kFbxAscii:
      return "fbx";
  }
  return "";
}

Result<MotionFormat> sniff_motion_format(std::string_view bytes, const std::string& name) {
  if (bytes.substr(0, 4) == "glTF") return MotionFormat::kGlb;
  if (bytes.substr(0, 18) == "Kaydara FBX Binary") return MotionFormat::kFbxBinary;
  const std::string_view text = skip_space_and_bom(bytes);
  if (text.substr(0, 9) == "HIERARCHY") return MotionFormat::kBvh;
  if (text.substr(0, 1) == "{") return MotionFormat::kGltf;
  const std::string_view head = bytes.substr(0, 4096);
  if (text.substr(0, 5) == "; FBX" || head.find("FBXHeaderExtension") != std::string_view::npos) {
    return MotionFormat::kFbxAscii;
  }
  if (bytes.empty()) return Error{name + ": the file is empty"};
  return Error{name + ": by its content this is not BVH, FBX, glTF or GLB (it starts with '" +
               opening(bytes) + "')"};
}

Status check_motion_content(MotionFormat format, std::string_view bytes, const std::string& name,
                            const std::filesystem::path& folder) {
  switch (format) {
    case MotionFormat::kBvh: {
      Result<BvhSummary> s = check_bvh_text(bytes, name);
      if (!s) return Error{s.error()};
      return {};
    }
    case MotionFormat::kGltf:
      return check_gltf_json(bytes, name, folder, kNoGlbBin, bytes.size());
    case MotionFormat::kGlb:
      return check_glb(bytes, name, folder);
    case MotionFormat::kFbxBinary:
      return check_fbx_binary(bytes, name);
    case MotionFormat::kFbxAscii:
      return check_fbx_ascii(bytes, name);
  }
  return Error{name + ": unknown format"};
}

}  // namespace styleirl
