#pragma once
// The checks a motion file's bytes pass before Assimp parses them, chosen by what the bytes
// are, never by the file's name (Assimp picks its reader by content too). Internal to
// motion_io: import_motion() is the only caller outside the tests and the fuzz target.
//
// Each check bounds what a hostile file could make Assimp do:
// - BVH text: check_bvh_text() (hierarchy depth, joint count, rows against the header).
// - glTF JSON (and a GLB's JSON chunk): nesting depth at most kMaxJsonDepth, scanned without
//   recursion; buffer and image URIs must stay inside the file's folder (data: URIs aside);
//   declared byte lengths of buffers, buffer views and accessors must fit in the bytes that
//   back them; accessors with no buffer view (filled with zeros) are bounded in total.
// - GLB: the header's total length and every chunk's length within the file's size.
// - binary FBX: the header and version, every record's end offset inside its parent, nesting
//   depth at most kMaxFbxDepth, known property types, and the arrays' declared sizes (raw
//   arrays exactly their bytes; compressed arrays bounded in total, see kFbxArrayBudget).
// - ASCII FBX: brace depth at most kMaxFbxDepth, and every "*N" array count at most the bytes
//   that follow it.
// Every failure is one line that starts with the name given.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "core/util/result.h"

namespace styleirl {

enum class MotionFormat { kBvh, kGltf, kGlb, kFbxBinary, kFbxAscii };

// "BVH text", "glTF JSON", "GLB", "binary FBX", "ASCII FBX".
const char* motion_format_name(MotionFormat format);
// The extension Assimp's reader for the format expects: "bvh", "gltf", "glb", "fbx".
const char* motion_format_hint(MotionFormat format);

inline constexpr int kMaxJsonDepth = 64;
inline constexpr int kMaxFbxDepth = 64;
// Compressed FBX arrays may expand to this many bytes, plus 16 times the file's size.
inline constexpr uint64_t kFbxArrayBudget = uint64_t{64} << 20;
// Accessors with no buffer view (zero-filled) may declare this many bytes in total, plus 16
// times the file's size.
inline constexpr uint64_t kGltfZeroAccessorBudget = uint64_t{64} << 20;

// What the bytes are, by content; fails when they are none of the formats above.
Result<MotionFormat> sniff_motion_format(std::string_view bytes, const std::string& name);

// The checks above for bytes of the given format. folder is the file's folder, against which
// glTF URIs are resolved.
Status check_motion_content(MotionFormat format, std::string_view bytes, const std::string& name,
                            const std::filesystem::path& folder);

// glb_bin_bytes for glTF JSON that is not in a GLB (its buffer 0 then needs a uri).
inline constexpr uint64_t kNoGlbBin = ~uint64_t{0};

// The pieces, for the tests.
Status check_json_depth(std::string_view text, const std::string& name, int max_depth);
Status check_gltf_json(std::string_view json, const std::string& name,
                       const std::filesystem::path& folder, uint64_t glb_bin_bytes,
                       uint64_t file_bytes);
Status check_glb(std::string_view bytes, const std::string& name,
                 const std::filesystem::path& folder);
Status check_fbx_binary(std::string_view bytes, const std::string& name);
Status check_fbx_ascii(std::string_view bytes, const std::string& name);

}  // namespace styleirl
