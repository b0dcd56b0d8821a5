// Hostile motion files (issue 14): each crafted here, none stored. Every one must come back as
// one line naming the file and what is wrong, before Assimp parses it; well-formed files of
// each format still import.

#include <catch2/catch.hpp>

#include <assimp/scene.h>
#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <cstring>
#include <tuple>
#include <vector>

#include "core/motion/io/bvh_writer.h"
#include "core/motion/io/format_check.h"
#include "core/motion/io/motion_import.h"
#include "tests/core/motion/motion_test_util.h"

using namespace styleirl;
using styleirl::testing::TempDir;

namespace {

void fails_with(const std::string& path, const std::string& part) {
  Result<Motion> m = import_motion(path);
  REQUIRE_FALSE(m.ok());
  INFO(m.error());
  CHECK(m.error().rfind(path + ": ", 0) == 0);
  CHECK(m.error().find('\n') == std::string::npos);
  CHECK(m.error().find(part) != std::string::npos);
}

std::string u32(uint32_t v) {
  std::string s(4, '\0');
  std::memcpy(s.data(), &v, 4);
  return s;
}

std::string base64(const std::string& bytes) {
  static const char* kDigits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const size_t n = std::min<size_t>(3, bytes.size() - i);
    uint32_t v = 0;
    for (size_t k = 0; k < 3; ++k) {
      v = v << 8 | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    }
    out += kDigits[v >> 18 & 63];
    out += kDigits[v >> 12 & 63];
    out += n > 1 ? kDigits[v >> 6 & 63] : '=';
    out += n > 2 ? kDigits[v & 63] : '=';
  }
  return out;
}

std::string floats(std::initializer_list<float> values) {
  std::string s;
  for (const float v : values) s.append(reinterpret_cast<const char*>(&v), 4);
  return s;
}

// A two-node glTF whose root rotation has keys at `times` (four keys); buffer_uri replaces
// the data URI when given.
std::string gltf_with_keys(std::initializer_list<float> times, const std::string& buffer_uri = "") {
  const std::string data = floats(times) + floats({0, 0, 0, 1, 0, 0.1f, 0, 0.995f, 0, 0.2f, 0,
                                                   0.98f, 0, 0.3f, 0, 0.954f});
  const std::string uri =
      buffer_uri.empty() ? "data:application/octet-stream;base64," + base64(data) : buffer_uri;
  return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
    "nodes": [{"name": "Hips", "children": [1]}, {"name": "Leg", "translation": [0, -1, 0]}],
    "buffers": [{"byteLength": 80, "uri": ")" +
         uri + R"("}],
    "bufferViews": [{"buffer": 0, "byteLength": 16}, {"buffer": 0, "byteOffset": 16, "byteLength": 64}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "SCALAR"},
                  {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC4"}],
    "animations": [{"channels": [{"sampler": 0, "target": {"node": 0, "path": "rotation"}}],
                    "samplers": [{"input": 0, "output": 1}]}]})";
}

std::string gltf_buffer_bytes() {
  return floats({0, 0.5f, 1, 1.5f}) +
         floats({0, 0, 0, 1, 0, 0.1f, 0, 0.995f, 0, 0.2f, 0, 0.98f, 0, 0.3f, 0, 0.954f});
}

// BVH text whose joints nest `depth` deep (one End Site at the bottom, one frame row).
std::string deep_bvh(int depth) {
  std::string s = "HIERARCHY\nROOT j0\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n";
  for (int k = 1; k < depth; ++k) {
    s += "JOINT j" + std::to_string(k) +
         "\n{\nOFFSET 0 1 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n";
  }
  s += "End Site\n{\nOFFSET 0 1 0\n}\n";
  for (int k = 0; k < depth; ++k) s += "}\n";
  s += "MOTION\nFrames: 2\nFrame Time: 0.033333\n";
  for (int f = 0; f < 2; ++f) {
    for (int k = 0; k < depth; ++k) s += "0 0 0 ";
    s += "\n";
  }
  return s;
}

const std::string kSmall =
    "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n"
    "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "  JOINT LeftUpLeg\n  {\n    OFFSET 10 -5 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n"
    "    End Site\n    {\n      OFFSET 0 -40 0\n    }\n  }\n}\n"
    "MOTION\nFrames: 3\nFrame Time: 0.0333333\n"
    "0 90 0 0 0 0 1 2 3\n1 90 0 0 0 0 1 2 3\n2 90 0 0 0 0 1 2 3\n";

// A binary FBX 7.4 record (32-bit offsets) at byte `at` of the file.
std::string fbx_record(size_t at, const std::string& name, const std::string& props,
                       int num_props) {
  const size_t end = at + 13 + name.size() + props.size();
  return u32(static_cast<uint32_t>(end)) + u32(static_cast<uint32_t>(num_props)) +
         u32(static_cast<uint32_t>(props.size())) + static_cast<char>(name.size()) + name + props;
}

std::string fbx_header(uint32_t version = 7400) {
  return std::string("Kaydara FBX Binary  \0\x1a\0", 23) + u32(version);
}

}  // namespace

TEST_CASE("the checks follow the content, not the file name", "[motion][hostile]") {
  TempDir dir;
  // BVH text named .glb or .gltf: the BVH check runs, so a deep hierarchy never reaches Assimp.
  fails_with(dir.write("deep.glb", deep_bvh(200000)), "the hierarchy nests deeper than 128");
  fails_with(dir.write("deep.gltf", deep_bvh(10000)), "the hierarchy nests deeper than 128");
  // Well-formed BVH under another motion extension imports as BVH.
  Result<Motion> m = import_motion(dir.write("small.fbx", kSmall));
  REQUIRE(m.ok());
  CHECK(m->num_frames == 3);
  // Content that is none of the four formats is refused whatever its name.
  fails_with(
      dir.write("model.fbx", "v 0 0 0\nf 1 2 3\n"),
      "by its content this is not BVH, FBX, glTF or GLB (it starts with 'v 0 0 0?f 1 2 3?')");
  fails_with(dir.write("empty.glb", ""), "the file is empty");
  // A file named .bvh keeps the BVH check's precise message.
  fails_with(dir.write("words.bvh", "hello"), "line 1: expected 'HIERARCHY'");
  // glTF JSON must be named .gltf: Assimp finds its buffers from the name.
  fails_with(dir.write("json.glb", gltf_with_keys({0, 0.5f, 1, 1.5f})),
             "holds glTF JSON but is named '.glb'; rename it to .gltf");
}

TEST_CASE("glTF JSON: nesting, URIs and declared lengths are checked first", "[motion][hostile]") {
  TempDir dir;
  Result<Motion> ok = import_motion(dir.write("ok.gltf", gltf_with_keys({0, 0.5f, 1, 1.5f})));
  REQUIRE(ok.ok());
  CHECK(ok->num_frames == 4);
  CHECK(ok->fps == Approx(2));

  for (const int depth : {200000, 1000000}) {
    const std::string deep = R"({"asset": {"version": "2.0"}, "extras": )" +
                             std::string(depth, '[') + std::string(depth, ']') + "}";
    fails_with(dir.write("deep.gltf", deep), "the JSON nests deeper than 64 levels (at byte 104)");
  }
  fails_with(dir.write("v1.gltf", R"({"asset": {"version": "1.0"}})"),
             "glTF asset.version '1.0' is not supported");
  fails_with(dir.write("broken.gltf", R"({"asset": {"version": "2.0"}, )"),
             "the glTF JSON is not valid");

  // Buffer URIs stay in the file's folder.
  fails_with(dir.write("passwd.gltf", gltf_with_keys({0, 1, 2, 3}, "../../../etc/passwd")),
             "buffer 0's uri '../../../etc/passwd' climbs out of the glTF's folder");
  fails_with(dir.write("escaped.gltf", gltf_with_keys({0, 1, 2, 3}, "sub/%2E%2E/%2E%2E/x.bin")),
             "climbs out of the glTF's folder");
  fails_with(dir.write("absolute.gltf", gltf_with_keys({0, 1, 2, 3}, "/etc/passwd")),
             "is an absolute path");
  fails_with(dir.write("scheme.gltf", gltf_with_keys({0, 1, 2, 3}, "file:///etc/passwd")),
             "is not a relative path");
  std::filesystem::create_directories(dir.path() / "sub");
  dir.write("outside.bin", gltf_buffer_bytes());
  std::filesystem::create_symlink("../outside.bin", dir.path() / "sub" / "link.bin");
  fails_with(dir.write("sub/linked.gltf", gltf_with_keys({0, 1, 2, 3}, "link.bin")),
             "leads out of the glTF's folder through a link");
  dir.write("sub/buffer.bin", gltf_buffer_bytes());
  Result<Motion> beside =
      import_motion(dir.write("sub/beside.gltf", gltf_with_keys({}, "buffer.bin")));
  REQUIRE(beside.ok());
  CHECK(beside->num_frames == 4);
  dir.write("sub/short.bin", gltf_buffer_bytes().substr(0, 40));
  fails_with(dir.write("sub/short.gltf", gltf_with_keys({}, "short.bin")),
             "buffer 0 declares 80 bytes but holds only 40");

  // Declared lengths against the bytes behind them.
  std::string text = gltf_with_keys({0, 1, 2, 3});
  text.replace(text.find(R"("count": 4, "type": "VEC4")"), 10, R"("count": 400000000)");
  fails_with(dir.write("count.gltf", text),
             "accessor 1 needs 6400000000 bytes of bufferView 1, which has 64");
  text = gltf_with_keys({0, 1, 2, 3});
  text.replace(text.find(R"("byteLength": 64)"), 16, R"("byteLength": 64000)");
  fails_with(dir.write("view.gltf", text), "bufferView 1 runs past the end of buffer 0");
  text = gltf_with_keys({0, 1, 2, 3});
  text.replace(text.find(R"("bufferView": 1, )"), 16, R"("count": 100000000000, )");
  text.replace(text.find(R"("count": 4, "type": "VEC4")"), 11, "");
  fails_with(dir.write("zeros.gltf", text), "accessors without a bufferView to more than 64 MiB");
  text = gltf_with_keys({0, 1, 2, 3});
  text.replace(text.find(R"("count": 4, "type": "VEC4")"), 26,
               R"("count": 4, "type": "VEC4", "sparse": {"count": 3, "indices": {"bufferView": 0,
               "componentType": 5125}, "values": {"bufferView": 0, "byteOffset": 8}})");
  fails_with(dir.write("sparse.gltf", text),
             "accessor 1's sparse values needs 56 bytes of bufferView 0, which has 16");
}

TEST_CASE("glTF JSON: references between objects are checked first", "[motion][hostile]") {
  TempDir dir;
  // Each edit of the good two-node file names something that is not there.
  const std::vector<std::tuple<std::string, std::string, std::string>> edits = {
      {R"("scene": 0)", R"("scene": 3)", "glTF's scene names no entry of 'scenes' (it has 1)"},
      {R"("children": [1])", R"("children": [7])",
       "node 0's children names no entry of 'nodes' (it has 2)"},
      {R"("children": [1])", R"("children": [0])", "node 0 has more than one parent"},
      {R"("sampler": 0)", R"("sampler": 2)",
       "animation 0's channel 0's sampler names none of the animation's 1 samplers"},
      {R"({"node": 0, )", R"({"node": -1, )",
       "animation 0's channel 0's target's node names no entry of 'nodes'"},
      {R"("output": 1)", R"("output": 9)",
       "animation 0's sampler 0's output names no entry of 'accessors' (it has 2)"},
      {R"({"input": 0, )", R"({"input": 1, )",
       "animation 0's sampler 0's input is not a SCALAR accessor"},
      {R"({"name": "Leg", )", R"({"name": "Leg", "children": [0], )", "node 0 is its own ancestor"},
      {R"("scenes": [)", R"("skins": [{"joints": [0, 1]}], "scenes": [)",
       "skin 0 has no inverseBindMatrices"},
      {R"("scenes": [)", R"("skins": [{"joints": [0, 1], "inverseBindMatrices": 0}], "scenes": [)",
       "skin 0's inverseBindMatrices is not a MAT4 accessor with a matrix per joint"},
      {R"("scenes": [)",
       R"("meshes": [{"primitives": [{"attributes": {"POSITION": 5}}]}], "scenes": [)",
       "mesh 0's primitive 0's attributes POSITION names no entry of 'accessors'"},
      {R"("scenes": [)",
       R"("materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}], "scenes": [)",
       "material 0's baseColorTexture's index names no entry of 'textures' (it has 0)"},
  };
  int n = 0;
  for (const auto& [from, to, message] : edits) {
    std::string text = gltf_with_keys({0, 1, 2, 3});
    REQUIRE(text.find(from) != std::string::npos);
    text.replace(text.find(from), from.size(), to);
    fails_with(dir.write("ref" + std::to_string(n++) + ".gltf", text), message);
  }
}

TEST_CASE("GLB: the header's and chunks' lengths are checked against the file's size",
          "[motion][hostile]") {
  TempDir dir;
  std::string claims = "glTF" + u32(2) + u32(0xFFFFFFFFu);
  claims.resize(4096, '\0');
  fails_with(dir.write("claims.glb", claims),
             "the GLB header declares 4294967295 bytes but the file holds only 4096");
  const std::string json = R"({"asset": {"version": "2.0"}})";
  const std::string glb_chunk = u32(static_cast<uint32_t>(json.size())) + u32(0x4E4F534Au) + json;
  std::string chunk_claims = "glTF" + u32(2) + u32(0) + u32(1u << 30) + u32(0x4E4F534Au) + json;
  std::memcpy(chunk_claims.data() + 8, u32(static_cast<uint32_t>(chunk_claims.size())).data(), 4);
  fails_with(dir.write("chunk.glb", chunk_claims),
             "the GLB's JSON chunk declares 1073741824 bytes");
  std::string bin_claims = "glTF" + u32(2) + u32(0) + glb_chunk + u32(1u << 20) + u32(0x004E4942u);
  std::memcpy(bin_claims.data() + 8, u32(static_cast<uint32_t>(bin_claims.size())).data(), 4);
  fails_with(dir.write("bin.glb", bin_claims), "declares 1048576 bytes but only 0 follow");
  const std::string deep = R"({"asset": {"version": "2.0"}, "extras": )" +
                           std::string(100000, '[') + std::string(100000, ']') + "}";
  std::string deep_glb =
      "glTF" + u32(2) + u32(0) + u32(static_cast<uint32_t>(deep.size())) + u32(0x4E4F534Au) + deep;
  std::memcpy(deep_glb.data() + 8, u32(static_cast<uint32_t>(deep_glb.size())).data(), 4);
  fails_with(dir.write("deep.glb", deep_glb), "the JSON nests deeper than 64 levels");
  fails_with(dir.write("v1.glb", "glTF" + u32(1) + u32(20) + u32(0) + u32(0)),
             "GLB version 1 is not supported");
  fails_with(dir.write("short.glb", "glTF\x02\0\0\0garbage"), "a GLB needs a 12-byte header");
}

TEST_CASE("binary and ASCII FBX: records, nesting and array sizes are checked first",
          "[motion][hostile]") {
  const std::string name = "x.fbx";
  auto fails = [&](const Status& s, const std::string& part) {
    REQUIRE_FALSE(s.ok());
    INFO(s.error());
    CHECK(s.error().rfind(name + ": ", 0) == 0);
    CHECK(s.error().find(part) != std::string::npos);
  };
  const std::string header = fbx_header();
  const std::string null_record(13, '\0');
  // A one-record file that is well-formed: an I property, then the closing null record.
  const std::string good = header + fbx_record(27, "Ver", "I" + u32(1000), 1) + null_record;
  CHECK(check_fbx_binary(good, name).ok());
  fails(check_fbx_binary(fbx_header(1234) + null_record, name),
        "binary FBX version 1234 is not one this importer reads (6100 to 7999)");
  fails(check_fbx_binary(header.substr(0, 20), name), "the binary FBX header is cut short");
  std::string far = header + u32(1u << 31) + u32(0) + u32(0) + '\0' + null_record;
  fails(check_fbx_binary(far, name),
        "record at byte 27: the record's end offset 2147483648 lies outside the file");
  fails(check_fbx_binary(header + fbx_record(27, "X", "Q", 1) + null_record, name),
        "unknown property type byte 81");
  const std::string huge_array = "d" + u32(1u << 30) + u32(1) + u32(4) + "zzzz";
  fails(check_fbx_binary(header + fbx_record(27, "A", huge_array, 1) + null_record, name),
        "the arrays expand to more than 64 MiB");
  const std::string raw_lie = "d" + u32(1000) + u32(0) + u32(4) + "zzzz";
  fails(check_fbx_binary(header + fbx_record(27, "A", raw_lie, 1) + null_record, name),
        "a raw array of 1000 values stores 4 bytes, not 8000");
  // 100 records, each the only child of the one before: record k starts at 27 + 14 k; the
  // deepest ends after its header, each other one after its child and its null record.
  std::string nested = header;
  const size_t depth = 100;
  for (size_t k = 0; k < depth; ++k) {
    const size_t end = 27 + 14 * depth + 13 * (depth - 1 - k);
    nested += u32(static_cast<uint32_t>(end)) + u32(0) + u32(0) + '\1' + "N";
  }
  for (size_t k = 0; k + 1 < depth; ++k) nested += null_record;
  nested += null_record;
  fails(check_fbx_binary(nested, name), "records nest deeper than 64 levels");

  fails(check_fbx_ascii("; FBX 7.4.0 project file\n" + std::string(200, '{'), name),
        "line 2: the FBX nests deeper than 64 levels");
  fails(check_fbx_ascii("; FBX 7.4.0 project file\nVertices: *4000000000 {\n a: 1\n}\n", name),
        "line 2: an array declares 4000000000 values, more than the bytes left in the file");
  CHECK(check_fbx_ascii("; FBX\nA: \"{{{{ ; not a comment\" {\n  *3 { a: 1,2,3 }\n}\n", name).ok());

  // End to end: the import refuses them with the same line.
  TempDir dir;
  fails_with(dir.write("huge.fbx", header + fbx_record(27, "A", huge_array, 1) + null_record),
             "the arrays expand to more than");
  fails_with(dir.write("deep.fbx", "; FBX 7.4.0 project file\n" + std::string(100000, '{')),
             "the FBX nests deeper than 64 levels");
}

TEST_CASE("FBX and GLB that Assimp writes pass the checks", "[motion][hostile]") {
  Motion source = testing::make_biped(12, 30);
  TempDir dir;
  const std::string bvh = dir.file("walk.bvh");
  REQUIRE(save_bvh(source, bvh).ok());
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(bvh, 0);
  REQUIRE(scene);
  Assimp::Exporter exporter;
  for (const auto& [format, file] :
       std::vector<std::pair<std::string, std::string>>{{"fbx", "walk.fbx"},
                                                        {"fbxa", "walk_ascii.fbx"},
                                                        {"glb2", "walk.glb"},
                                                        {"gltf2", "walk.gltf"}}) {
    INFO(format);
    REQUIRE(exporter.Export(scene, format, dir.file(file)) == aiReturn_SUCCESS);
    if (format == "fbx") {
      // Assimp 5.2 cannot read back its own binary FBX; the check must still pass it.
      const Status checked = check_fbx_binary(testing::read_file(dir.file(file)), file);
      INFO((checked.ok() ? std::string() : checked.error()));
      CHECK(checked.ok());
      continue;
    }
    Result<Motion> m = import_motion(dir.file(file));
    INFO((m.ok() ? std::string() : m.error()));
    CHECK(m.ok());
  }
}

TEST_CASE("frames are capped by joints x frames, and the message says so", "[motion][hostile]") {
  TempDir dir;
  // 976 bytes of glTF whose keys are 1 ms apart but span 5,000 s: 5 M frames of 2 joints.
  fails_with(dir.write("sparse.gltf", gltf_with_keys({0, 0.001f, 0.002f, 5000})),
             "frames of 2 joints, more than the 8388608 joint-frames (joints x frames)");
  // BVH declaring more joint-frames than the cap (its rows are never read).
  const std::string many =
      kSmall.substr(0, kSmall.find("Frames:")) + "Frames: 3000000\nFrame Time: 0.01\n";
  fails_with(dir.write("many.bvh", many),
             "declares 3000000 frames of 3 joints (end sites included), more than the 8388608");
}

TEST_CASE("a long take is sampled in time linear in its frames", "[motion][hostile]") {
  // 300,000 frames of one joint (6.6 MB): keys_on_frames once per track, not once per frame.
  std::string text =
      "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition "
      "Zrotation Xrotation Yrotation\nEnd Site\n{\nOFFSET 0 1 0\n}\n}\nMOTION\nFrames: 300000\n"
      "Frame Time: 0.008333\n";
  for (int f = 0; f < 300000; ++f) text += std::to_string(f % 100) + " 1 2 0 0 0\n";
  TempDir dir;
  Result<Motion> m = import_motion(dir.write("long.bvh", text));
  REQUIRE(m.ok());
  CHECK(m->num_frames == 300000);
  CHECK(m->root_translations[299999].x() == Approx(99));
  CHECK(m->root_translations[12345].x() == Approx(45));
}
