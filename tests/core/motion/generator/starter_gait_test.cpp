// The starter library's gait measured as an animator would (gait_figures.h), against the real
// walks. Reference figures, measured with `styleirl motion gait` (the same code) on the shared
// CMU takes, which a clean checkout does not have:
//   cmu_daz/16_15: stance knee 21.6-37.5 deg, at contact 22.8, loading peak 33.9, mid-stance
//     27.0; pelvis drop 0.025 m; ankle swing clearance 0.154 m; heel strike +23.0 deg, toe-off
//     -30.3 deg; knee at most 375 deg/s; ankles pass 7.4 cm apart; arm-leg correlation -0.89.
//   cmu_mb/02_01: stance knee 10.2-31.1 deg, at contact 19.1, loading peak 30.9, mid-stance
//     16.2; pelvis drop 0.010 m; ankle swing clearance 0.115 m; heel strike +17.2 deg, toe-off
//     -39.8 deg; knee at most 401 deg/s; ankles pass 7.6 cm apart; arm-leg correlation -0.91.

#include <catch2/catch.hpp>

#include <cmath>

#include "core/motion/generator/starter_library.h"
#include "core/motion/graph/gait_figures.h"

using namespace styleirl;

namespace {

GaitSpec spec(const std::string& name) {
  for (const GaitSpec& g : starter_clip_specs()) {
    if (g.name == name) return g;
  }
  FAIL("no starter clip " << name);
  return {};
}

// A steady gait measured over three of its cycles (one clip holds too few whole stances).
GaitFigures figures(const std::string& name) {
  GaitSpec g = spec(name);
  if (g.kind == GaitKind::kCycle && !g.bell) g.cycles *= 3;
  const Motion m = make_gait_clip(g, kStarterFps);
  return measure_gait(m, analyze_take(m));
}

}  // namespace

TEST_CASE("starter walks bend the knee in stance like the real walks", "[motion][starter][gait]") {
  for (const char* name : {"walk", "walk_slow", "walk_brisk", "walk_fast", "walk_turn_left_90",
                           "walk_turn_right_90", "watchful_walk_left", "walk_speed_up"}) {
    INFO(name);
    const GaitFigures g = figures(name);
    REQUIRE(g.stances >= 4);
    // Stance knee between about 5 and 35 deg (real: 10-31 and 22-38).
    CHECK(g.stance_knee_low_deg >= 3);
    CHECK(g.stance_knee_high_deg <= 37.5);
    // The real curve's shape: flexion after heel strike, extension through mid-stance.
    CHECK(g.knee_loading_peak_deg > g.knee_at_contact_deg + 3);
    CHECK(g.knee_midstance_deg < g.knee_loading_peak_deg - 3);
    // The pelvis within 5 cm of standing height (real: 1.0 and 2.5 cm below).
    CHECK(g.pelvis_drop_m < 0.05);
    CHECK(g.pelvis_drop_m > -0.01);
    // Heel strike, roll and toe-off (real: +17 and +23 deg; -30 and -40 deg).
    CHECK(g.heel_strike_pitch_deg > 8);
    CHECK(g.toe_off_pitch_deg < -12);
    // Ankle clearance in swing within the real range (0.115-0.154 m).
    CHECK(g.swing_clearance_m > 0.10);
    CHECK(g.swing_clearance_m < 0.16);
    CHECK(g.max_knee_speed_dps < 900);
    CHECK(g.max_hip_speed_dps < 900);
    CHECK(g.arm_leg_correlation < -0.7);  // real: -0.89 and -0.91
  }
}

TEST_CASE("no starter clip passes a leg through the other", "[motion][starter][gait]") {
  for (const GaitSpec& s : starter_clip_specs()) {
    INFO(s.name);
    const GaitFigures g = figures(s.name);
    CHECK(g.min_passing_gap_m >= 0.02);
  }
}

TEST_CASE("starter turns, steps and backward walks move their joints smoothly",
          "[motion][starter][gait]") {
  for (const GaitSpec& s : starter_clip_specs()) {
    if (s.kind == GaitKind::kJump || s.run) continue;
    INFO(s.name);
    const GaitFigures g = figures(s.name);
    CHECK(g.max_knee_speed_dps < 900);
    CHECK(g.max_hip_speed_dps < 900);
  }
  // Walking backward the arms still counter-swing the legs.
  CHECK(figures("walk_backward").arm_leg_correlation < -0.5);
}

TEST_CASE("starter left and right moves are mirror images", "[motion][starter][gait]") {
  for (const auto& [left, right] : {std::pair{"sidestep_left", "sidestep_right"},
                                    std::pair{"turn_in_place_left_90", "turn_in_place_right_90"}}) {
    INFO(left);
    const Motion l = make_gait_clip(spec(left)), r = make_gait_clip(spec(right));
    REQUIRE(l.num_frames == r.num_frames);
    const int f = l.num_frames / 2;
    CHECK(l.root_translations[f].x() == Approx(-r.root_translations[f].x()).margin(1e-9));
    CHECK(l.root_translations[f].z() == Approx(r.root_translations[f].z()).margin(1e-9));
  }
}

TEST_CASE("starter jumps land on flexed knees with legs that differ", "[motion][starter][gait]") {
  for (const char* name : {"jump_forward", "jump_over_obstacle"}) {
    INFO(name);
    const GaitFigures g = figures(name);
    REQUIRE(g.landings == 1);
    CHECK(g.landing_knee_deg > 30);
    CHECK(g.max_leg_difference_deg > 3);
  }
}
