// Two-bone IK: reachable targets are met exactly with the knee on the pole's side and the
// foot's world rotation kept; unreachable ones are clamped without NaN; leg chains are found.

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "core/motion/base/forward_kinematics.h"
#include "core/motion/base/joint_roles.h"
#include "core/motion/base/two_bone_ik.h"
#include "tests/core/motion/motion_test_util.h"

using namespace styleirl;

namespace {

bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }

// The biped with its left knee bent a little forward, and its pose.
struct Posed {
  Motion m = testing::make_biped(1);
  JointRoles roles;
  LegChain chain;
  std::vector<Eigen::Vector3d> pos;
  std::vector<Eigen::Quaterniond> rot;

  Posed() {
    roles = find_joint_roles(m.skeleton);
    chain = leg_chain(m.skeleton, roles.left_foot, roles.left_leg_top);
    const Eigen::Quaterniond bend(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()));
    m.frame_rotations(0)[chain.hip] = bend.conjugate();  // thigh forward (knee toward +Z)
    m.frame_rotations(0)[chain.knee] = bend * bend;      // shin back
    pose();
  }
  void pose() {
    pos.resize(m.num_joints());
    rot.resize(m.num_joints());
    frame_pose(m, 0, pos, rot);
  }
};

}  // namespace

TEST_CASE("solve_two_bone meets reachable targets and clamps the rest", "[motion][ik]") {
  const Eigen::Vector3d hip(0.1, 0.9, 0);
  const double l1 = 0.42, l2 = 0.4;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d dir = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    const double r = 0.05 + 0.75 * (u(rng) + 1) / 2;  // 0.05 .. 0.8 m: all within reach
    const Eigen::Vector3d target = hip + r * dir;
    const TwoBoneSolution s = solve_two_bone(hip, target, l1, l2, Eigen::Vector3d::UnitZ());
    CHECK(s.reached);
    CHECK((s.end - target).norm() < 1e-12);
    CHECK((s.knee - hip).norm() == Approx(l1).epsilon(1e-12));
    CHECK((s.end - s.knee).norm() == Approx(l2).epsilon(1e-12));
  }
  // Too far, at the hip, and with a pole along the line: clamped, finite.
  const TwoBoneSolution far =
      solve_two_bone(hip, hip + Eigen::Vector3d(0, -5, 0), l1, l2, {0, 1, 0});
  CHECK_FALSE(far.reached);
  CHECK((far.end - hip).norm() == Approx(kMaxReachFraction * (l1 + l2)));
  CHECK((far.end - hip).normalized().isApprox(Eigen::Vector3d(0, -1, 0)));
  CHECK(finite(far.knee));
  const TwoBoneSolution at_hip = solve_two_bone(hip, hip, l1, l2, Eigen::Vector3d::UnitZ());
  CHECK_FALSE(at_hip.reached);
  CHECK(finite(at_hip.knee));
  CHECK(finite(at_hip.end));
  CHECK((at_hip.end - hip).norm() == Approx(std::abs(l1 - l2) + 1e-6));
}

TEST_CASE("leg IK moves the ankle to reachable targets exactly, keeping the foot's rotation",
          "[motion][ik]") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.15, 0.15), up(-0.02, 0.15);
  for (int i = 0; i < 100; ++i) {
    Posed p;
    const Eigen::Vector3d start = p.pos[p.chain.ankle];
    const Eigen::Quaterniond foot_rotation = p.rot[p.chain.ankle];
    const Eigen::Vector3d knee_before = p.pos[p.chain.knee];
    const std::vector<Eigen::Vector3d> others = p.pos;
    const Eigen::Vector3d target = start + Eigen::Vector3d(u(rng), up(rng), u(rng));
    REQUIRE((target - p.pos[p.chain.hip]).norm() < kMaxReachFraction * 0.82);  // reachable
    REQUIRE(apply_leg_ik(p.m.skeleton, p.chain, p.m.frame_rotations(0), p.pos, p.rot, target,
                         Eigen::Vector3d::UnitZ()));
    p.pose();
    CHECK((p.pos[p.chain.ankle] - target).norm() < 1e-9);
    CHECK(p.rot[p.chain.ankle].angularDistance(foot_rotation) < 1e-9);
    // The knee still points forward (+Z) of the hip-ankle line.
    const Eigen::Vector3d line = (p.pos[p.chain.ankle] - p.pos[p.chain.hip]).normalized();
    const Eigen::Vector3d off = (p.pos[p.chain.knee] - p.pos[p.chain.hip]);
    CHECK((off - off.dot(line) * line).z() > 0);
    CHECK((p.pos[p.chain.knee] - knee_before).norm() < 0.5);
    // The other leg and the trunk did not move.
    for (int j = 0; j < p.m.num_joints(); ++j) {
      bool in_leg = false;
      for (int a = j; a >= 0; a = p.m.skeleton.parents[a]) in_leg = in_leg || a == p.chain.hip;
      if (!in_leg) CHECK((p.pos[j] - others[j]).norm() < 1e-12);
    }
  }
}

TEST_CASE("leg IK clamps unreachable targets without NaN, even from a straight leg",
          "[motion][ik]") {
  for (int which = 0; which < 3; ++which) {
    for (const bool straight : {false, true}) {
      Posed p;
      if (straight) {
        p.m.frame_rotations(0)[p.chain.hip].setIdentity();
        p.m.frame_rotations(0)[p.chain.knee].setIdentity();
        p.pose();
      }
      // Far below, far to the side and ahead, and on the hip itself.
      const Eigen::Vector3d target = which == 0   ? p.pos[p.chain.ankle] + Eigen::Vector3d(0, -3, 0)
                                     : which == 1 ? p.pos[p.chain.ankle] + Eigen::Vector3d(2, 0, 1)
                                                  : p.pos[p.chain.hip];
      CHECK_FALSE(apply_leg_ik(p.m.skeleton, p.chain, p.m.frame_rotations(0), p.pos, p.rot, target,
                               Eigen::Vector3d::UnitZ()));
      p.pose();
      for (const Eigen::Vector3d& q : p.pos) REQUIRE(finite(q));
      for (const Eigen::Quaterniond& q : p.m.frame_rotations(0)) {
        REQUIRE(q.coeffs().allFinite());
        CHECK(q.norm() == Approx(1).epsilon(1e-12));
      }
      // As near as the leg goes, on the line to the target.
      const Eigen::Vector3d hip = p.pos[p.chain.hip];
      const Eigen::Vector3d got = p.pos[p.chain.ankle] - hip;
      if (which < 2) {
        CHECK(got.normalized().dot((target - hip).normalized()) > 1 - 1e-9);
        CHECK(got.norm() == Approx(kMaxReachFraction * 0.82));
      } else {
        CHECK(got.norm() == Approx(0.02 + 1e-6));  // folded as far as it goes
      }
    }
  }
}

TEST_CASE("leg chains run from the leg's top through the knee to the foot", "[motion][ik]") {
  const Motion m = testing::make_biped(1);
  const JointRoles r = find_joint_roles(m.skeleton);
  const LegChain c = leg_chain(m.skeleton, r.left_foot, r.left_leg_top);
  CHECK(c.hip == m.skeleton.find("LeftUpLeg"));
  CHECK(c.knee == m.skeleton.find("LeftLeg"));
  CHECK(c.ankle == m.skeleton.find("LeftFoot"));
  // The wrong leg's top, the knee as the top, the root as the foot: no chain.
  CHECK(leg_chain(m.skeleton, r.left_foot, r.right_leg_top).ankle == -1);
  CHECK(leg_chain(m.skeleton, r.left_foot, m.skeleton.find("LeftLeg")).ankle == -1);
  CHECK(leg_chain(m.skeleton, 0, r.left_leg_top).ankle == -1);
  CHECK(leg_chain(m.skeleton, -1, r.left_leg_top).ankle == -1);
}
