// normalize_motion on synthetic takes whose right answer is known: units, up axis, the root
// offset rule, the leading T-pose, facing, origin and floor.

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "core/motion/base/forward_kinematics.h"
#include "core/motion/base/joint_roles.h"
#include "core/motion/base/root_motion.h"
#include "core/motion/io/normalize.h"
#include "tests/core/motion/motion_test_util.h"

using namespace styleirl;
using styleirl::testing::make_biped;

namespace {

constexpr double kPi = std::numbers::pi;

// A biped that walks forward along +Z at 1 m/s with its arms down (not the rest pose).
Motion walking_biped(int frames = 60, double fps = 30) {
  Motion m = make_biped(frames, fps);
  const int left_arm = m.skeleton.find("LeftArm"), right_arm = m.skeleton.find("RightArm");
  const int left_leg = m.skeleton.find("LeftUpLeg"), right_leg = m.skeleton.find("RightUpLeg");
  for (int f = 0; f < frames; ++f) {
    const double t = f / fps;
    m.root_translations[f] = Eigen::Vector3d(0, 0.9, t);
    std::span<Eigen::Quaterniond> q = m.frame_rotations(f);
    q[left_arm] = Eigen::AngleAxisd(-1.3, Eigen::Vector3d::UnitZ());
    q[right_arm] = Eigen::AngleAxisd(1.3, Eigen::Vector3d::UnitZ());
    q[left_leg] = Eigen::AngleAxisd(0.3 * std::sin(2 * kPi * t), Eigen::Vector3d::UnitX());
    q[right_leg] = Eigen::AngleAxisd(-0.3 * std::sin(2 * kPi * t), Eigen::Vector3d::UnitX());
  }
  return m;
}

// Scales all lengths of a motion (as a file in other units would hold them).
Motion scaled(Motion m, double factor) {
  for (Eigen::Vector3d& o : m.skeleton.offsets) o *= factor;
  for (Eigen::Vector3d& t : m.root_translations) t *= factor;
  return m;
}

// Applies a world rotation to the whole take (as a file with other axes would hold it).
Motion rotated(Motion m, const Eigen::Quaterniond& r) {
  for (int f = 0; f < m.num_frames; ++f) {
    m.root_translations[f] = r * m.root_translations[f];
    m.frame_rotations(f)[0] = r * m.frame_rotations(f)[0];
  }
  return m;
}

double worst_gap(const Motion& a, const Motion& b) {
  const std::vector<Eigen::Vector3d> pa = world_positions(a), pb = world_positions(b);
  REQUIRE(pa.size() == pb.size());
  double worst = 0;
  for (size_t i = 0; i < pa.size(); ++i) worst = std::max(worst, (pa[i] - pb[i]).norm());
  return worst;
}

}  // namespace

TEST_CASE("units are detected from the skeleton's size", "[motion][normalize]") {
  Motion reference = walking_biped();
  REQUIRE(normalize_motion(reference).ok());
  struct Case {
    double factor;
    LengthUnit unit;
  };
  for (const Case& c :
       {Case{1, LengthUnit::kMetres}, Case{100, LengthUnit::kCentimetres},
        Case{1000, LengthUnit::kMillimetres}, Case{0.45 / 0.0254, LengthUnit::kCmu}}) {
    Motion m = scaled(walking_biped(), c.factor);
    Result<NormalizeReport> r = normalize_motion(m);
    REQUIRE(r.ok());
    INFO("factor " << c.factor);
    CHECK(r->units == c.unit);
    CHECK(r->units_detected);
    CHECK(r->metres_per_unit == Approx(1 / c.factor));
    CHECK(r->size_m == Approx(1.602).margin(0.001));  // root to head 0.67 + leg 0.932
    CHECK(worst_gap(m, reference) < 1e-9);
  }
}

TEST_CASE("stated units win over detection, and odd sizes are warned about",
          "[motion][normalize]") {
  Motion m = scaled(walking_biped(), 100);
  NormalizeOptions stated;
  stated.units = LengthUnit::kInches;
  Result<NormalizeReport> r = normalize_motion(m, stated);
  REQUIRE(r.ok());
  CHECK(r->units == LengthUnit::kInches);
  CHECK_FALSE(r->units_detected);
  CHECK(r->size_m == Approx(1.602 * 2.54).margin(0.01));

  Motion giant = scaled(walking_biped(), 4);  // 6.4 file units: no unit makes a person of it
  Result<NormalizeReport> g = normalize_motion(giant);
  REQUIRE(g.ok());
  REQUIRE_FALSE(giant.warnings.empty());
  CHECK(giant.warnings.back().find("biped: cannot tell the units") == 0);
}

TEST_CASE("the up axis is detected and turned to +Y", "[motion][normalize]") {
  Motion reference = walking_biped();
  REQUIRE(normalize_motion(reference).ok());
  struct Case {
    Eigen::Quaterniond to_file;
    const char* up;
  };
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), z = Eigen::Vector3d::UnitZ();
  for (const Case& c : {Case{Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 2, x)), "+z"},
                        Case{Eigen::Quaterniond(Eigen::AngleAxisd(-kPi / 2, x)), "-z"},
                        Case{Eigen::Quaterniond(Eigen::AngleAxisd(-kPi / 2, z)), "+x"},
                        Case{Eigen::Quaterniond(Eigen::AngleAxisd(kPi, x)), "-y"}}) {
    Motion m = rotated(walking_biped(), c.to_file);
    Result<NormalizeReport> r = normalize_motion(m);
    REQUIRE(r.ok());
    CHECK(r->up == c.up);
    CHECK(worst_gap(m, reference) < 1e-9);
  }
  // Stated instead of detected.
  Motion m = rotated(walking_biped(), Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 2, x)));
  NormalizeOptions stated;
  stated.up_axis = 2;
  Result<NormalizeReport> r = normalize_motion(m, stated);
  REQUIRE(r.ok());
  CHECK(r->up == "+z");
  CHECK(worst_gap(m, reference) < 1e-9);
}

TEST_CASE("the root offset is added only when the channels are relative to it",
          "[motion][normalize]") {
  Motion reference = walking_biped();
  REQUIRE(normalize_motion(reference).ok());
  // Variant B of cmu_iclone: OFFSET holds the hips' height, the channels small relative values.
  Motion relative = walking_biped();
  relative.skeleton.offsets[0] = Eigen::Vector3d(0, 0.9, 0);
  for (Eigen::Vector3d& t : relative.root_translations) t.y() = 0.02;
  relative.root_offset_ambiguous = true;
  Result<NormalizeReport> r = normalize_motion(relative);
  REQUIRE(r.ok());
  CHECK(r->root_offset_added);
  CHECK(relative.skeleton.offsets[0].isZero());
  CHECK(relative.warnings.back() ==
        "biped: the root's OFFSET is added to its position channels (the channels hold values "
        "relative to it)");
  CHECK(worst_gap(relative, reference) < 1e-9);  // the floor moves the 2 cm away again

  // Absolute channels with the same OFFSET: adding it would float the body 0.9 m up.
  Motion absolute = walking_biped();
  absolute.skeleton.offsets[0] = Eigen::Vector3d(0, 0.9, 0);
  absolute.root_offset_ambiguous = true;
  Result<NormalizeReport> a = normalize_motion(absolute);
  REQUIRE(a.ok());
  CHECK_FALSE(a->root_offset_added);
  CHECK(worst_gap(absolute, reference) < 1e-9);

  // The rule can be forced.
  Motion forced = walking_biped();
  forced.skeleton.offsets[0] = Eigen::Vector3d(0, 0.5, 0);
  NormalizeOptions add;
  add.root_offset = RootOffsetRule::kAdd;
  add.floor_at_zero = false;
  REQUIRE(normalize_motion(forced, add).ok());
  CHECK(forced.root_translations[0].y() == Approx(1.4));
}

TEST_CASE("a leading T-pose is dropped, and only then", "[motion][normalize]") {
  Motion with_tpose = walking_biped(60);
  for (Eigen::Quaterniond& q : with_tpose.frame_rotations(0)) q.setIdentity();  // arms out
  Motion copy = with_tpose;
  Result<NormalizeReport> r = normalize_motion(with_tpose);
  REQUIRE(r.ok());
  CHECK(r->dropped_leading_frames == 1);
  CHECK(with_tpose.num_frames == 59);

  NormalizeOptions keep;
  keep.drop_leading_tpose = false;
  REQUIRE(normalize_motion(copy, keep).ok());
  CHECK(copy.num_frames == 60);

  Motion plain = walking_biped(60);
  Result<NormalizeReport> p = normalize_motion(plain);
  REQUIRE(p.ok());
  CHECK(p->dropped_leading_frames == 0);

  // A take that holds the T-pose throughout has no jump: nothing is dropped.
  Motion still = make_biped(60);
  Result<NormalizeReport> s = normalize_motion(still);
  REQUIRE(s.ok());
  CHECK(s->dropped_leading_frames == 0);
}

TEST_CASE("the first frame is turned to face +Z over the origin, the floor at 0",
          "[motion][normalize]") {
  Motion reference = walking_biped();
  Result<NormalizeReport> ref = normalize_motion(reference);
  REQUIRE(ref.ok());
  CHECK(reference.root_translations[0].x() == Approx(0).margin(1e-12));
  CHECK(reference.root_translations[0].z() == Approx(0).margin(1e-12));
  // The same walk facing +X, standing at (3, 0.4, -2) above a floor at 0.4.
  Motion m = rotated(walking_biped(), testing::yaw(kPi / 2));
  for (Eigen::Vector3d& t : m.root_translations) t += Eigen::Vector3d(3, 0.4, -2);
  Result<NormalizeReport> r = normalize_motion(m);
  REQUIRE(r.ok());
  CHECK(r->facing_turn_rad == Approx(-kPi / 2));
  CHECK(r->floor_shift_m == Approx(ref->floor_shift_m - 0.4));
  CHECK(worst_gap(m, reference) < 1e-9);
  const JointRoles roles = find_joint_roles(m.skeleton);
  const RootMotion root = extract_root_motion(m, roles);
  CHECK(root.raw_heading[0] == Approx(0).margin(1e-12));
  CHECK(root.ground[0].norm() < 1e-12);
  // The floor is the 5th percentile of the lowest foot point: the swinging toe tip dips up to
  // 2 cm below the rest pose's, so the feet stand on 0 within that.
  const std::vector<Eigen::Vector3d> p = world_positions(m);
  CHECK(std::abs(p[roles.left_toe].y()) < 0.02);
}

TEST_CASE("a skeleton without recognizable feet is kept, with a warning", "[motion][normalize]") {
  Motion m = walking_biped();
  for (size_t j = 0; j < m.skeleton.names.size(); ++j)
    m.skeleton.names[j] = "bone" + std::to_string(j);
  Result<NormalizeReport> r = normalize_motion(m);
  REQUIRE(r.ok());
  REQUIRE(m.warnings.size() >= 1);
  CHECK(m.warnings[0] ==
        "biped: no left and right feet recognized by joint name; the up axis is assumed to be +Y "
        "and foot contacts are not found");
  CHECK(r->up == "+y");
}

TEST_CASE("joint names of real naming schemes are recognized", "[motion][normalize][roles]") {
  CHECK(name_words("CC_Base_L_ToeBase") ==
        std::vector<std::string>{"cc", "base", "l", "toe", "base"});
  CHECK(name_words("lFoot") == std::vector<std::string>{"l", "foot"});
  CHECK(name_words("LHipJoint") == std::vector<std::string>{"l", "hip", "joint"});
  CHECK(name_words("b_LeftFoot01_017") ==
        std::vector<std::string>{"b", "left", "foot", "01", "017"});
  CHECK(name_words("leg_joint_L_5") == std::vector<std::string>{"leg", "joint", "l", "5"});
  CHECK(name_words("foot.R") == std::vector<std::string>{"foot", "r"});
  const JointRoles roles = find_joint_roles(make_biped().skeleton);
  const Skeleton s = make_biped().skeleton;
  CHECK(s.names[roles.left_foot] == "LeftFoot");
  CHECK(s.names[roles.right_foot] == "RightFoot");
  CHECK(s.names[roles.left_toe] == "EndSite_LeftToeBase");
  CHECK(s.names[roles.left_leg_top] == "LeftUpLeg");
  CHECK(s.names[roles.head] == "Head");
}
