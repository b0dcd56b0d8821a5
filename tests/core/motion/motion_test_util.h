#pragma once
// Shared by the motion tests: where the real motion-capture data is (and how its tests say
// they are skipped when it is absent), a small synthetic skeleton, and a temporary directory.

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/motion/base/clip.h"
#include "tests/core/mdp/temp_dir.h"

namespace styleirl::testing {

// ../shared/data/mocap next to the checkout (see its SOURCES.md).
inline const std::string kMocapDir = STYLEIRL_MOCAP_DIR;

inline bool have_mocap() { return std::filesystem::is_directory(kMocapDir + "/cmu_daz"); }

inline std::string mocap(const std::string& relative) { return kMocapDir + "/" + relative; }

// Ends the current test with a visible warning when the real data is absent.
#define STYLEIRL_REQUIRE_MOCAP()                                                                 \
  do {                                                                                           \
    if (!::styleirl::testing::have_mocap()) {                                                    \
      WARN("SKIPPED: the real motion-capture data is not at " + ::styleirl::testing::kMocapDir); \
      return;                                                                                    \
    }                                                                                            \
  } while (false)

// A small biped (hips, two legs with toes, spine, head, two arms; end sites named as
// Assimp names BVH end sites) standing in the rest pose, metres, +Y up, facing +Z, with `frames`
// frames at `fps` that all hold the rest pose with the root at (0, 0.9, 0).
inline Motion make_biped(int frames = 10, double fps = 30) {
  Motion m;
  m.source = "biped";
  Skeleton& s = m.skeleton;
  const int hips = s.add_joint("Hips", -1, {0, 0, 0});
  for (const double side : {1.0, -1.0}) {
    const std::string p = side > 0 ? "Left" : "Right";
    const int up = s.add_joint(p + "UpLeg", hips, {0.1 * side, -0.05, 0});
    const int leg = s.add_joint(p + "Leg", up, {0, -0.42, 0});
    const int foot = s.add_joint(p + "Foot", leg, {0, -0.4, 0});
    const int toe = s.add_joint(p + "ToeBase", foot, {0, -0.03, 0.12});
    s.add_joint("EndSite_" + p + "ToeBase", toe, {0, 0, 0.05}, Eigen::Quaterniond::Identity(),
                true);
  }
  const int spine = s.add_joint("Spine", hips, {0, 0.12, 0});
  const int chest = s.add_joint("Chest", spine, {0, 0.25, 0});
  const int neck = s.add_joint("Neck", chest, {0, 0.2, 0});
  const int head = s.add_joint("Head", neck, {0, 0.1, 0});
  s.add_joint("EndSite_Head", head, {0, 0.18, 0}, Eigen::Quaterniond::Identity(), true);
  for (const double side : {1.0, -1.0}) {
    const std::string p = side > 0 ? "Left" : "Right";
    const int arm = s.add_joint(p + "Arm", chest, {0.18 * side, 0.15, 0});
    const int fore = s.add_joint(p + "ForeArm", arm, {0.28 * side, 0, 0});
    const int hand = s.add_joint(p + "Hand", fore, {0.25 * side, 0, 0});
    s.add_joint("EndSite_" + p + "Hand", hand, {0.08 * side, 0, 0}, Eigen::Quaterniond::Identity(),
                true);
  }
  m.fps = fps;
  m.num_frames = frames;
  m.rotations.assign(static_cast<size_t>(frames) * s.num_joints(), Eigen::Quaterniond::Identity());
  m.root_translations.assign(frames, Eigen::Vector3d(0, 0.9, 0));
  return m;
}

// Rotation about +Y by theta radians (a heading).
inline Eigen::Quaterniond yaw(double theta) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()));
}

}  // namespace styleirl::testing
