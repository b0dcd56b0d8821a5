// Mirroring takes left for right (core/motion/mirror.h): the defining property (every joint of
// the mirror is where its partner was, reflected), involution, the starter library's left and
// right clips, real skeletons' naming schemes, and the pairing errors.

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "core/motion/base/forward_kinematics.h"
#include "core/motion/base/joint_roles.h"
#include "core/motion/base/mirror.h"
#include "core/motion/base/root_motion.h"
#include "core/motion/graph/motion_library.h"
#include "core/motion/io/motion_import.h"
#include "core/motion/io/normalize.h"
#include "tests/core/motion/motion_test_util.h"

using namespace styleirl;

namespace {

Eigen::Vector3d reflected(const Eigen::Vector3d& v) { return {-v.x(), v.y(), v.z()}; }

// The largest distance, over frames and joints, between the mirror's joint j and the
// original's partner of j, reflected.
double mirror_error(const Motion& original, const Motion& mirrored, const std::vector<int>& p) {
  const std::vector<Eigen::Vector3d> a = world_positions(original);
  const std::vector<Eigen::Vector3d> b = world_positions(mirrored);
  const int n = original.num_joints();
  double worst = 0.0;
  for (int f = 0; f < original.num_frames; ++f) {
    for (int j = 0; j < n; ++j) {
      const size_t at = static_cast<size_t>(f) * n;
      worst = std::max(worst, (b[at + j] - reflected(a[at + p[j]])).norm());
    }
  }
  return worst;
}

// The biped of motion_test_util.h, every joint turned at random in every frame, root moving.
Motion random_biped() {
  Motion m = testing::make_biped(12);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (Eigen::Quaterniond& q : m.rotations) {
    q = Eigen::Quaterniond(
        Eigen::AngleAxisd(0.6 * u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized()));
  }
  for (int f = 0; f < m.num_frames; ++f) m.root_translations[f] = {0.3 * u(rng), 0.9, 0.05 * f};
  return m;
}

Motion starter(const std::string& name) {
  Result<Motion> m =
      import_motion(std::string(STYLEIRL_SOURCE_DIR) + "/assets/motions/" + name + ".bvh");
  REQUIRE(m.ok());
  REQUIRE(normalize_motion(*m).ok());
  return std::move(*m);
}

Displacement whole_clip(const Motion& m) {
  const RootMotion root = extract_root_motion(m, find_joint_roles(m.skeleton));
  return displacement(root, 0, m.num_frames - 1);
}

}  // namespace

TEST_CASE("every joint of the mirror is where its partner was, reflected", "[motion][mirror]") {
  const Motion m = random_biped();
  Result<std::vector<int>> p = mirror_partners(m.skeleton, m.source);
  REQUIRE(p.ok());
  const Skeleton& s = m.skeleton;
  CHECK(s.names[(*p)[s.find("LeftFoot")]] == "RightFoot");
  CHECK(s.names[(*p)[s.find("EndSite_RightHand")]] == "EndSite_LeftHand");
  CHECK((*p)[s.find("Head")] == s.find("Head"));
  Result<Motion> mirrored = mirror_motion(m);
  REQUIRE(mirrored.ok());
  CHECK(mirrored->source == "biped (mirrored)");
  CHECK(mirror_error(m, *mirrored, *p) < 1e-12);
  // The biped is symmetric, so its mirror has the same skeleton (it links into one graph).
  for (int j = 0; j < s.num_joints(); ++j) {
    CHECK((mirrored->skeleton.offsets[j] - s.offsets[j]).norm() < 1e-15);
  }
  // And the rotations did change: the mirror is not the take itself.
  CHECK(mirror_error(m, m, *p) > 0.05);
}

TEST_CASE("end sites named without a side pair through their parents", "[motion][mirror]") {
  Motion m = random_biped();
  for (int j = 0; j < m.num_joints(); ++j) {
    if (m.skeleton.end_site[j]) m.skeleton.names[j] = "End Site " + std::to_string(j);
  }
  Result<std::vector<int>> p = mirror_partners(m.skeleton, m.source);
  REQUIRE(p.ok());
  const Skeleton& s = m.skeleton;
  const int left_toe = s.find("LeftToeBase"), right_toe = s.find("RightToeBase");
  for (int j = 0; j < s.num_joints(); ++j) {
    if (s.parents[j] == left_toe) CHECK(s.parents[(*p)[j]] == right_toe);
    if (s.parents[j] == s.find("Head")) CHECK((*p)[j] == j);
  }
  Result<Motion> mirrored = mirror_motion(m);
  REQUIRE(mirrored.ok());
  CHECK(mirror_error(m, *mirrored, *p) < 1e-12);
}

TEST_CASE("mirroring twice gives the take back", "[motion][mirror]") {
  const Motion m = random_biped();
  Result<Motion> once = mirror_motion(m);
  REQUIRE(once.ok());
  Result<Motion> twice = mirror_motion(*once);
  REQUIRE(twice.ok());
  for (size_t i = 0; i < m.rotations.size(); ++i) {
    CHECK(twice->rotations[i].coeffs().isApprox(m.rotations[i].coeffs(), 1e-15));
  }
  for (int f = 0; f < m.num_frames; ++f) {
    CHECK((twice->root_translations[f] - m.root_translations[f]).norm() < 1e-15);
  }
}

TEST_CASE("a mirrored left clip of the starter library moves like its right twin",
          "[motion][mirror]") {
  for (const auto& [left, right] : std::vector<std::pair<std::string, std::string>>{
           {"sidestep_left", "sidestep_right"},
           {"walk_turn_left_90", "walk_turn_right_90"},
           {"turn_in_place_left_45", "turn_in_place_right_45"}}) {
    INFO(left);
    const Motion l = starter(left);
    Result<Motion> mirrored = mirror_motion(l);
    REQUIRE(mirrored.ok());
    const Displacement own = whole_clip(l), mine = whole_clip(*mirrored),
                       twin = whole_clip(starter(right));
    CHECK(mine.dx == Approx(-own.dx).margin(1e-9));
    CHECK(mine.dz == Approx(own.dz).margin(1e-9));
    CHECK(mine.dtheta == Approx(-own.dtheta).margin(1e-9));
    // The generator's right clip is its own; the mirror of the left one goes where it goes.
    CHECK(mine.dx == Approx(twin.dx).margin(0.05));
    CHECK(mine.dtheta == Approx(twin.dtheta).margin(0.05));
  }
}

TEST_CASE("skeletons that cannot be mirrored are named, not guessed", "[motion][mirror]") {
  Motion m = testing::make_biped(3);
  Motion no_partner = m;
  no_partner.skeleton.names[no_partner.skeleton.find("RightFoot")] = "RightPaw";
  Result<Motion> r = mirror_motion(no_partner);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error() ==
        "biped: cannot mirror: joint 'LeftFoot' has a side but no joint of the other side");

  Motion one_sided = m;  // a left arm under the chest, its right twin renamed away
  one_sided.skeleton.names[one_sided.skeleton.find("RightArm")] = "Wing";
  r = mirror_motion(one_sided);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error() ==
        "biped: cannot mirror: joint 'LeftArm' has a side but no joint of the other side");

  Motion crossed = m;
  // RightForeArm hangs from the left arm, as LeftForeArm does: their parents are no pair.
  crossed.skeleton.parents[crossed.skeleton.find("RightForeArm")] =
      crossed.skeleton.find("LeftArm");
  r = mirror_motion(crossed);
  REQUIRE_FALSE(r.ok());
  CHECK_THAT(r.error(), Catch::Contains("biped: cannot mirror: joint 'LeftForeArm' pairs with "
                                        "'RightForeArm', but their parents are not a pair"));
}

TEST_CASE("real skeletons pair by their own naming schemes", "[motion][mirror][mocap]") {
  STYLEIRL_REQUIRE_MOCAP();
  int mirrored_takes = 0;
  for (const char* dir : {"cmu_daz", "cmu_max", "cmu_mb", "cmu_iclone"}) {
    Result<std::vector<std::string>> files = collect_motion_files({testing::mocap(dir)});
    REQUIRE(files.ok());
    for (const std::string& file : *files) {
      INFO(file);
      Result<Motion> m = import_motion(file);
      REQUIRE(m.ok());
      REQUIRE(normalize_motion(*m).ok());
      m->keep_frames(0, std::min(m->num_frames - 1, 120));
      Result<std::vector<int>> p = mirror_partners(m->skeleton, m->source);
      INFO((p.ok() ? std::string() : p.error()));
      REQUIRE(p.ok());
      Result<Motion> mirrored = mirror_motion(*m);
      REQUIRE(mirrored.ok());
      CHECK(mirror_error(*m, *mirrored, *p) < 1e-9);
      // Each foot pairs with the other.
      const JointRoles roles = find_joint_roles(m->skeleton);
      CHECK((*p)[roles.left_foot] == roles.right_foot);
      ++mirrored_takes;
    }
  }
  CHECK(mirrored_takes >= 20);
}

TEST_CASE("the starter library mirrored doubles its clips, in one connected graph",
          "[motion][mirror][library]") {
  Result<std::vector<std::string>> files =
      collect_motion_files({std::string(STYLEIRL_SOURCE_DIR) + "/assets/motions"});
  REQUIRE(files.ok());
  LibraryOptions options;
  const MotionLibrary plain = build_library(*files, options);
  options.mirror = true;
  const MotionLibrary both = build_library(*files, options);
  REQUIRE(plain.errors.empty());
  REQUIRE(both.errors.empty());
  CHECK(both.takes.size() == 2 * plain.takes.size());
  CHECK(both.clips.size() == 2 * plain.clips.size());
  CHECK(both.num_skeleton_groups == 1);  // the mirror of a symmetric skeleton is itself
  CHECK(both.takes[1].source == both.takes[0].source + " (mirrored)");
  for (const LibraryTake& t : both.takes) CHECK(t.warnings.empty());
  // Mirrored left sidesteps are tagged as sidesteps too: twice as many of each tag.
  auto count = [](const MotionLibrary& lib, auto tag) {
    return std::count_if(lib.clips.begin(), lib.clips.end(), tag);
  };
  auto sidestep = [](const LibraryClip& c) { return c.tags.sidestep; };
  auto turn = [](const LibraryClip& c) { return c.tags.turn; };
  CHECK(count(both, sidestep) == 2 * count(plain, sidestep));
  CHECK(count(both, turn) == 2 * count(plain, turn));
  Result<MotionGraph> g_plain = build_motion_graph(plain.poses);
  Result<MotionGraph> g_both = build_motion_graph(both.poses);
  REQUIRE(g_plain.ok());
  REQUIRE(g_both.ok());
  // Every mirrored clip links in, and the mirrors connect clips that had no way out before.
  CHECK(g_both->largest_component_size() >= 2 * g_plain->largest_component_size());
  CHECK(g_both->num_edges() > 2 * g_plain->num_edges());
}
