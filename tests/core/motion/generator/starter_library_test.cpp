// The bundled starter library: the committed assets/motions/*.bvh are exactly what the
// generator writes, the set covers what the scenarios need, the gaits are plausible (feet
// plant and lift, arms counter-swing, the body bobs) and tagged as what they are, and the
// library forms one connected motion graph.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <set>

#include "core/motion/base/forward_kinematics.h"
#include "core/motion/generator/starter_library.h"
#include "core/motion/graph/motion_library.h"
#include "core/motion/io/bvh_writer.h"
#include "tests/core/motion/motion_test_util.h"

using namespace styleirl;

namespace {

const std::string kAssets = STYLEIRL_SOURCE_DIR "/assets/motions";
constexpr double kDeg = 180 / std::numbers::pi;

std::map<std::string, GaitSpec> specs_by_name() {
  std::map<std::string, GaitSpec> out;
  for (const GaitSpec& g : starter_clip_specs()) out[g.name] = g;
  return out;
}

// The committed clip, imported and normalized like any file.
struct Loaded {
  Motion motion;
  TakeAnalysis analysis;
};

Loaded load(const std::string& name) {
  Result<Motion> m = load_motion(kAssets + "/" + name + ".bvh");
  REQUIRE(m.ok());
  Loaded l{std::move(m).value(), {}};
  l.analysis = analyze_take(l.motion);
  return l;
}

ClipTags whole(const Loaded& l) {
  return tag_clip(l.motion, l.analysis, {0, 0, l.motion.num_frames - 1});
}

}  // namespace

TEST_CASE("the committed starter library is what the generator writes", "[motion][starter]") {
  const std::vector<GaitSpec> specs = starter_clip_specs();
  std::set<std::string> expected;
  for (const GaitSpec& g : specs) {
    INFO(g.name << ": regenerate with `build/bin/styleirl motion starter`");
    REQUIRE(expected.insert(g.name + ".bvh").second);  // unique names
    const std::string committed = testing::read_file(kAssets + "/" + g.name + ".bvh");
    REQUIRE_FALSE(committed.empty());
    CHECK(committed == write_bvh(make_gait_clip(g, kStarterFps)));
  }
  std::set<std::string> present;
  for (const auto& e : std::filesystem::directory_iterator(kAssets)) {
    if (e.path().extension() == ".bvh") present.insert(e.path().filename().string());
  }
  CHECK(present == expected);
}

TEST_CASE("the starter library covers the locomotion the scenarios need", "[motion][starter]") {
  const std::map<std::string, GaitSpec> specs = specs_by_name();
  CHECK(specs.size() >= 40);
  for (const char* name : {"stand_idle",
                           "walk_start",
                           "walk_stop",
                           "walk_slow",
                           "walk",
                           "walk_fast",
                           "walk_backward",
                           "sidestep_left",
                           "sidestep_right",
                           "turn_in_place_left_45",
                           "turn_in_place_right_45",
                           "turn_in_place_left_90",
                           "turn_in_place_right_90",
                           "turn_in_place_left_180",
                           "turn_in_place_right_180",
                           "walk_turn_left_45",
                           "walk_turn_right_45",
                           "walk_turn_left_90",
                           "walk_turn_right_90",
                           "walk_turn_left_180",
                           "walk_turn_right_180",
                           "run",
                           "jump_forward",
                           "jump_over_obstacle",
                           "sneak",
                           "watchful_walk_left",
                           "watchful_walk_right",
                           "playful_walk"}) {
    INFO(name);
    CHECK(specs.count(name) == 1);
  }
}

TEST_CASE("starter gaits plant their feet, lift them, swing the arms and bob",
          "[motion][starter]") {
  for (const char* name : {"walk", "walk_slow", "walk_fast", "run", "sneak", "playful_walk",
                           "watchful_walk_left", "walk_turn_left_90"}) {
    INFO(name);
    const Loaded l = load(name);
    const Motion& m = l.motion;
    const TakeAnalysis& a = l.analysis;
    REQUIRE(a.roles.has_feet());
    const std::vector<Eigen::Vector3d> p = world_positions(m);
    const size_t J = static_cast<size_t>(m.num_joints());
    const int hand[2] = {m.skeleton.find("LeftHand"), m.skeleton.find("RightHand")};
    const int foot[2] = {a.roles.left_foot, a.roles.right_foot};
    const GaitSpec spec = specs_by_name().at(name);
    double lift = 0, arm_leg = 0;
    for (int side = 0; side < 2; ++side) {
      int still = 0;  // frames in which the foot does not move at all
      for (int f = 0; f + 1 < m.num_frames; ++f) {
        still += (p[(f + 1) * J + foot[side]] - p[f * J + foot[side]]).norm() < 1e-3 ? 1 : 0;
        lift = std::max(lift, p[f * J + foot[side]].y() - p[foot[side]].y());
        // Forward offsets from the pelvis, in the facing frame: the hand moves against the
        // same side's foot.
        const double theta = a.root.raw_heading[f];
        const Eigen::Vector3d fwd(std::sin(theta), 0, std::cos(theta));
        arm_leg += (p[f * J + hand[side]] - p[f * J]).dot(fwd) *
                   (p[f * J + foot[side]] - p[f * J]).dot(fwd);
      }
      // Planted feet stay put through their stance (the stance fraction of the frames).
      CHECK(still >= static_cast<int>(0.8 * spec.duty * (m.num_frames - 1)) - 1);
      // The contact detector finds them planted too.
      const std::vector<uint8_t>& contact = side == 0 ? a.contacts.left : a.contacts.right;
      CHECK(std::count(contact.begin(), contact.end(), 1) >= still);
    }
    CHECK(lift > 0.04);  // swing feet leave the ground
    CHECK(arm_leg < 0);  // arms counter-swing the legs
    double low = 1e9, high = -1e9;
    for (const double h : a.pelvis_height) {
      low = std::min(low, h);
      high = std::max(high, h);
    }
    CHECK(high - low > 0.01);  // the body bobs
    CHECK(high - low < 0.2);
  }
}

TEST_CASE("starter clips are tagged as what they are", "[motion][starter]") {
  struct Case {
    const char* name;
    const char* label;
    double dtheta_deg;
  };
  for (const Case& c :
       {Case{"stand_idle", "stand", 0}, Case{"walk", "walk", 0}, Case{"walk_fast", "walk", 0},
        Case{"run", "run", 0}, Case{"run_fast", "run", 0}, Case{"walk_backward", "backward", 0},
        Case{"sidestep_left", "sidestep", 0}, Case{"sidestep_right", "sidestep", 0},
        Case{"jump_forward", "jump", 0}, Case{"jump_over_obstacle", "jump", 0},
        Case{"turn_in_place_left_90", "turn", 90}, Case{"turn_in_place_right_180", "turn", -180},
        Case{"walk_turn_left_90", "walk", 90}, Case{"walk_turn_right_45", "walk", -45}}) {
    INFO(c.name);
    const Loaded l = load(c.name);
    const ClipTags t = whole(l);
    CHECK(t.label() == c.label);
    CHECK(t.dtheta * kDeg == Approx(c.dtheta_deg).margin(6));
  }
  // Sidesteps go to their side; the backward walk backward.
  CHECK(whole(load("sidestep_left")).dx > 0.2);
  CHECK(whole(load("sidestep_right")).dx < -0.2);
  CHECK(whole(load("walk_backward")).dz < -0.5);
  // The watchful walk keeps the head turned; the sneak is crouched; the jump clears the floor.
  CHECK(whole(load("watchful_walk_left")).head_yaw_to_body_deg == Approx(50).margin(5));
  CHECK(whole(load("watchful_walk_right")).head_yaw_to_body_deg == Approx(-50).margin(5));
  CHECK(std::abs(whole(load("walk")).head_yaw_to_body_deg) < 5);
  const Loaded sneak = load("sneak"), walk = load("walk"), stand = load("stand_idle");
  CHECK(sneak.analysis.pelvis_height[0] < stand.analysis.pelvis_height[0] - 0.12);
  CHECK(sneak.analysis.pelvis_height[0] < walk.analysis.pelvis_height[0] - 0.03);
  CHECK(whole(load("jump_over_obstacle")).pelvis_rise_m > 0.3);
}

TEST_CASE("the starter library forms one connected motion graph", "[motion][starter][graph]") {
  Result<std::vector<std::string>> files = collect_motion_files({kAssets});
  REQUIRE(files.ok());
  const MotionLibrary lib = build_library(*files);
  REQUIRE(lib.errors.empty());
  CHECK(lib.num_skeleton_groups == 1);
  Result<MotionGraph> g = build_motion_graph(lib.poses);
  REQUIRE(g.ok());
  const int n = g->num_clips();
  CHECK(g->largest_component_size() >= n * 95 / 100);
  // Every kind of clip is reachable from every other within the largest component.
  std::set<std::string> labels;
  for (int i = 0; i < n; ++i) {
    if (g->component(i) == 0) labels.insert(lib.clips[i].tags.label());
  }
  for (const char* label : {"stand", "walk", "run", "jump", "sidestep", "backward", "turn"}) {
    INFO(label);
    CHECK(labels.count(label) == 1);
  }
}
