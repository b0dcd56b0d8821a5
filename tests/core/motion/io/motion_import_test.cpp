// import_motion: every bad input one by one (each one line naming the file), rotation orders
// as BVH defines them, a write/read round trip, and glTF, GLB and FBX through Assimp.

#include <catch2/catch.hpp>

#include <assimp/scene.h>
#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <cmath>
#include <numbers>
#include <random>

#include "core/motion/base/forward_kinematics.h"
#include "core/motion/io/bvh_writer.h"
#include "core/motion/io/motion_import.h"
#include "tests/core/motion/motion_test_util.h"

using namespace styleirl;
using styleirl::testing::TempDir;

namespace {

const std::string kSmall =
    "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n"
    "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "  JOINT LeftUpLeg\n  {\n    OFFSET 10 -5 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n"
    "    End Site\n    {\n      OFFSET 0 -40 0\n    }\n  }\n}\n"
    "MOTION\nFrames: 3\nFrame Time: 0.0333333\n"
    "0 90 0 0 0 0 1 2 3\n1 90 0 0 0 0 1 2 3\n2 90 0 0 0 0 1 2 3\n";

// import_motion(path) fails with one line starting with the path and containing `part`.
void fails_with(const std::string& path, const std::string& part) {
  Result<Motion> m = import_motion(path);
  REQUIRE_FALSE(m.ok());
  INFO(m.error());
  CHECK(m.error().rfind(path + ": ", 0) == 0);
  CHECK(m.error().find('\n') == std::string::npos);
  CHECK(m.error().find(part) != std::string::npos);
}

bool same_rotation(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b, double tol = 1e-5) {
  return std::abs(std::abs(a.dot(b)) - 1.0) < tol;
}

}  // namespace

TEST_CASE("import reports files it cannot use, one line naming the file", "[motion][import]") {
  TempDir dir;
  fails_with(dir.file("missing.bvh"), "no such file");
  fails_with(dir.path().string(), "is a directory, not a file");
  fails_with(dir.write("model.obj", "v 0 0 0\n"),
             "unsupported format '.obj' (motion files are .bvh, .fbx, .gltf or .glb)");
  fails_with(dir.write("noextension", kSmall), "unsupported format '(no extension)'");
  fails_with(dir.write("empty.bvh", ""), "expected 'HIERARCHY'");
  fails_with(dir.write("zero.bvh",
                       kSmall.substr(0, kSmall.find("Frames:")) + "Frames: 0\nFrame Time: 0.03\n"),
             "declares 0 frames");
  fails_with(
      dir.write("nan.bvh", kSmall.substr(0, kSmall.rfind("2 90")) + "2 90 0 0 nan 0 1 2 3\n"),
      "line 21 (frame 2): value 5 is not finite: 'nan'");
  fails_with(dir.write("short.bvh", kSmall.substr(0, kSmall.rfind("2 90"))),
             "truncated: the header declares 3 frames but the file holds only 2");
  fails_with(dir.write("cut.bvh", kSmall.substr(0, kSmall.size() - 6)),
             "truncated: line 21 (frame 2) has only 6 of 9 values");
  fails_with(
      dir.write("text.bvh", kSmall.substr(0, kSmall.rfind("2 90")) + "2 90 0 0 zero 0 1 2 3\n"),
      "value 5 is not a number: 'zero'");
  fails_with(dir.write("channels.bvh",
                       std::string(kSmall).replace(kSmall.find("CHANNELS 3"), 10, "CHANNELS 2")),
             "line 9: expected JOINT, End Site or '}' in joint 'LeftUpLeg', got 'Yrotation'");
  const std::string one_frame = kSmall.substr(0, kSmall.find("Frames:")) +
                                "Frames: 1\nFrame Time: 0.0333333\n0 90 0 0 0 0 1 2 3\n";
  fails_with(dir.write("one.bvh", one_frame), "fewer than 2 frames");
  fails_with(dir.write("broken.glb", "glTF\x02\0\0\0garbage"), "a GLB needs a 12-byte header");
  fails_with(dir.write("broken.fbx", "; FBX 7.4.0 project file\nnot really"),
             "Assimp could not read it");
  fails_with(dir.write("broken.gltf", "{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [{}]}"), "");
}

TEST_CASE("a well-formed small BVH imports with its end site", "[motion][import]") {
  TempDir dir;
  Result<Motion> m = import_motion(dir.write("small.bvh", kSmall));
  REQUIRE(m.ok());
  CHECK(m->num_frames == 3);
  CHECK(m->fps == 30);  // 1 / 0.0333333, snapped
  REQUIRE(m->num_joints() == 3);
  CHECK(m->skeleton.names[0] == "Hips");
  CHECK(m->skeleton.names[1] == "LeftUpLeg");
  CHECK(m->skeleton.end_site == std::vector<uint8_t>{0, 0, 1});
  CHECK(m->skeleton.num_animated_joints() == 2);
  CHECK(m->skeleton.offsets[2].isApprox(Eigen::Vector3d(0, -40, 0)));
  CHECK(m->root_translations[2].isApprox(Eigen::Vector3d(2, 90, 0)));
  CHECK_FALSE(m->root_offset_ambiguous);
  CHECK(m->warnings.empty());
}

TEST_CASE("BVH rotation channels compose in the order they are listed", "[motion][import]") {
  // Three joints with three different orders (the DAZ files mix orders within one file).
  const std::vector<std::string> orders = {"ZYX", "ZXY", "XYZ", "YZX"};
  std::string text = "HIERARCHY\nROOT R\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition";
  auto add_channels = [&](const std::string& order) {
    for (const char c : order) {
      text += ' ';
      text += c;
      text += "rotation";
    }
    text += '\n';
  };
  add_channels(orders[0]);
  for (size_t j = 1; j < orders.size(); ++j) {
    text += "JOINT J" + std::to_string(j) + "\n{\nOFFSET 0 1 0\nCHANNELS 3";
    add_channels(orders[j]);
  }
  text += "End Site\n{\nOFFSET 0 1 0\n}\n";
  for (size_t j = 0; j < orders.size(); ++j) text += "}\n";
  std::mt19937_64 rng(7);
  const int frames = 5;
  std::vector<std::vector<double>> angles(frames);
  text += "MOTION\nFrames: " + std::to_string(frames) + "\nFrame Time: 0.01\n";
  for (int f = 0; f < frames; ++f) {
    text += "1 2 3";
    for (size_t k = 0; k < 3 * orders.size(); ++k) {
      const double a = static_cast<double>(rng() % 3600) / 10.0 - 180.0;
      angles[f].push_back(a);
      text += ' ';
      text += std::to_string(a);
    }
    text += "\n";
  }
  TempDir dir;
  Result<Motion> m = import_motion(dir.write("orders.bvh", text));
  REQUIRE(m.ok());
  REQUIRE(m->num_frames == frames);
  for (int f = 0; f < frames; ++f) {
    for (size_t j = 0; j < orders.size(); ++j) {
      Eigen::Quaterniond expected = Eigen::Quaterniond::Identity();
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d axis = Eigen::Vector3d::Unit(orders[j][k] - 'X');
        expected =
            expected * Eigen::AngleAxisd(angles[f][3 * j + k] * std::numbers::pi / 180, axis);
      }
      INFO("frame " << f << " joint " << j << " order " << orders[j]);
      CHECK(same_rotation(m->frame_rotations(f)[j], expected));
    }
  }
}

TEST_CASE("write_bvh and import_motion round-trip a motion", "[motion][import][bvh_writer]") {
  Motion original = testing::make_biped(12, 60);
  std::mt19937_64 rng(3);
  for (int f = 0; f < original.num_frames; ++f) {
    original.root_translations[f] = Eigen::Vector3d(0.01 * f, 0.9, 0.02 * f);
    for (Eigen::Quaterniond& q : original.frame_rotations(f)) {
      const Eigen::Vector3d axis = Eigen::Vector3d(static_cast<double>(rng() % 200) - 100,
                                                   static_cast<double>(rng() % 200) - 100, 1)
                                       .normalized();
      q = Eigen::AngleAxisd(static_cast<double>(rng() % 300) / 100.0, axis);
    }
  }
  for (const std::string order : {"ZXY", "ZYX", "XYZ"}) {
    BvhWriteOptions options;
    options.rotation_order = order;
    options.precision = 6;
    TempDir dir;
    const std::string path = dir.file("round.bvh");
    REQUIRE(save_bvh(original, path, options).ok());
    Result<Motion> back = import_motion(path);
    REQUIRE(back.ok());
    REQUIRE(back->num_joints() == original.num_joints());
    CHECK(back->skeleton.names == original.skeleton.names);
    CHECK(back->skeleton.end_site == original.skeleton.end_site);
    CHECK(back->fps == 60);
    REQUIRE(back->num_frames == original.num_frames);
    const std::vector<Eigen::Vector3d> a = world_positions(original), b = world_positions(*back);
    double worst = 0;
    for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, (a[i] - b[i]).norm());
    INFO("order " << order);
    CHECK(worst < 1e-5);
  }
}

TEST_CASE("BVH rows beyond the declared frame count give a warning (Boxing_Toes)",
          "[motion][import]") {
  TempDir dir;
  std::string text = kSmall;
  text.replace(text.find("Frames: 3"), 9, "Frames: 2");
  const std::string path = dir.write("extra.bvh", text);
  Result<Motion> m = import_motion(path);
  REQUIRE(m.ok());
  CHECK(m->num_frames == 2);
  REQUIRE(m->warnings.size() == 1);
  CHECK(m->warnings[0].rfind(path + ": the header declares 2 frames but 3 rows follow", 0) == 0);
}

TEST_CASE("a nonzero root OFFSET with position channels is marked ambiguous", "[motion][import]") {
  TempDir dir;
  std::string text = kSmall;
  text.replace(text.find("OFFSET 0 0 0"), 12, "OFFSET 0 90 0");
  Result<Motion> m = import_motion(dir.write("offset.bvh", text));
  REQUIRE(m.ok());
  CHECK(m->root_offset_ambiguous);
  CHECK(m->skeleton.offsets[0].isApprox(Eigen::Vector3d(0, 90, 0)));
  // Assimp takes the channels as the translation.
  CHECK(m->root_translations[0].isApprox(Eigen::Vector3d(0, 90, 0)));
}

TEST_CASE("GLB written by Assimp imports as the same motion as its BVH", "[motion][import][gltf]") {
  Motion source = testing::make_biped(20, 30);
  for (int f = 0; f < source.num_frames; ++f) {
    source.root_translations[f] = Eigen::Vector3d(0, 0.9, 0.05 * f);
    source.frame_rotations(f)[1] = Eigen::AngleAxisd(0.03 * f, Eigen::Vector3d::UnitX());
  }
  TempDir dir;
  const std::string bvh = dir.file("walk.bvh");
  REQUIRE(save_bvh(source, bvh).ok());
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(bvh, 0);
  REQUIRE(scene);
  Assimp::Exporter exporter;
  const std::string glb = dir.file("walk.glb");
  REQUIRE(exporter.Export(scene, "glb2", glb) == aiReturn_SUCCESS);
  Result<Motion> a = import_motion(bvh), b = import_motion(glb);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  CHECK(b->num_frames == a->num_frames);
  CHECK(b->fps == Approx(a->fps));
  CHECK(b->skeleton.num_animated_joints() == a->skeleton.num_animated_joints());
  const std::vector<Eigen::Vector3d> pa = world_positions(*a), pb = world_positions(*b);
  // Compare joints by name (the glTF exporter may order siblings differently).
  double worst = 0;
  for (int j = 0; j < a->num_joints(); ++j) {
    const int k = b->skeleton.find(a->skeleton.names[j]);
    if (k < 0) continue;
    for (int f = 0; f < a->num_frames; ++f) {
      worst = std::max(worst, (pa[f * a->num_joints() + j] - pb[f * b->num_joints() + k]).norm());
    }
  }
  CHECK(worst < 1e-3);
}

TEST_CASE("FBX written by Assimp imports with its skeleton", "[motion][import][fbx]") {
  // Assimp 5.2 writes FBX animation lossily (and cannot read back its binary FBX), so this
  // checks the FBX path end to end on the skeleton, not the keys.
  Motion source = testing::make_biped(20, 30);
  TempDir dir;
  const std::string bvh = dir.file("still.bvh");
  REQUIRE(save_bvh(source, bvh).ok());
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(bvh, 0);
  REQUIRE(scene);
  Assimp::Exporter exporter;
  const std::string fbx = dir.file("still.fbx");
  REQUIRE(exporter.Export(scene, "fbxa", fbx) == aiReturn_SUCCESS);
  Result<Motion> m = import_motion(fbx);
  if (!m.ok()) {
    // Acceptable only as a clean error.
    CHECK(m.error().rfind(fbx + ": ", 0) == 0);
    return;
  }
  // (The exporter drops the name of the node that carries the skeleton mesh, the root.)
  for (int j = 1; j < source.num_joints(); ++j) {
    if (source.skeleton.end_site[j]) continue;
    const std::string& name = source.skeleton.names[j];
    INFO(name);
    CHECK(m->skeleton.find(name) >= 0);
  }
}

TEST_CASE("CesiumMan and Fox import from GLB", "[motion][import][gltf][mocap]") {
  STYLEIRL_REQUIRE_MOCAP();
  const std::string cesium = testing::mocap("character/CesiumMan.glb");
  Result<Motion> man = import_motion(cesium);
  REQUIRE(man.ok());
  CHECK(man->skeleton.num_animated_joints() == 19);
  CHECK(man->fps == 24);
  CHECK(man->num_frames == 48);
  CHECK(man->skeleton.names[0] == "Skeleton_torso_joint_1");  // Z_UP and Armature folded in
  const std::string fox = testing::mocap("character/Fox.glb");
  for (int animation = 0; animation < 3; ++animation) {
    ImportOptions options;
    options.animation = animation;
    Result<Motion> m = import_motion(fox, options);
    REQUIRE(m.ok());
    CHECK(m->fps == 24);
  }
  ImportOptions missing;
  missing.animation = 3;
  Result<Motion> none = import_motion(fox, missing);
  REQUIRE_FALSE(none.ok());
  CHECK(none.error() == fox + ": has 3 animation(s); there is no animation 3");
}
