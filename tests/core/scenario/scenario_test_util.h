#pragma once
// Shared by the scenario tests: the bundled starter library (loaded once per process) and
// small environments that build in well under a second.

#include <memory>
#include <string>

#include "core/scenario/build_scenario.h"
#include "core/scenario/clip_library.h"
#include "core/scenario/environment.h"

namespace styleirl::testing {

inline std::shared_ptr<const ClipLibrary> starter_clips() {
  static const std::shared_ptr<const ClipLibrary> lib = [] {
    Result<ClipLibrary> l =
        ClipLibrary::load({std::string(STYLEIRL_SOURCE_DIR) + "/assets/motions"});
    return l ? std::make_shared<const ClipLibrary>(std::move(*l)) : nullptr;
  }();
  return lib;
}

inline ClipSelection map_clips() {
  return {.takes = {"stand_idle", "walk_start", "walk", "walk_stop", "walk_turn_left_45",
                    "walk_turn_right_45", "jump_over_obstacle", "sidestep_left", "sidestep_right",
                    "watchful_walk_left"},
          .tags = {},
          .exclude_tags = {}};
}

// A 3.2 m square: a low crate across the middle, a tall pillar, the goal at the far side.
inline Environment small_map() {
  Environment env;
  env.name = "small_map";
  env.kind = ScenarioKind::kMap;
  env.size_x = 3.2;
  env.size_z = 3.2;
  env.obstacles = {{"crate", 0.8, 1.5, 2.4, 1.7, 0.4}, {"pillar", 2.6, 0.4, 3.0, 0.8, 2.0}};
  env.goal = Region{1.2, 2.6, 2.0, 3.2};
  env.starts = {{"stand_idle:0", 1.6, 0.5, 0, 0}, {"stand_idle:0", 0.5, 0.5, 45, 0}};
  env.clips = map_clips();
  return env;
}

inline Environment small_navigation() {
  Environment env;
  env.name = "small_navigation";
  env.kind = ScenarioKind::kNavigation;
  env.gamma = 0.9;
  env.clips.takes = {
      "stand_idle",         "walk_start",    "walk",      "walk_stop", "walk_turn_left_45",
      "walk_turn_right_45", "walk_backward", "run_start", "run",       "run_stop"};
  env.starts = {{"stand_idle:0", 0, 0, 0, 0}, {"stand_idle:0", 0, 0, 0, 180}};
  return env;
}

inline ClipSelection corridor_clips() {
  return {.takes = {"stand_idle", "walk_start", "walk", "walk_stop", "walk_turn_left_45",
                    "walk_turn_right_45", "turn_in_place_left_90", "turn_in_place_right_90",
                    "jump_forward", "walk_backward", "sidestep_left", "sidestep_right"},
          .tags = {},
          .exclude_tags = {}};
}

// A short corridor (1.6 x 4 m, no example was recorded in one this long): bombs dropped right
// above the character every three steps, exploding after six.
inline Environment small_corridor() {
  Environment env;
  env.name = "small_corridor";
  env.kind = ScenarioKind::kBombardment;
  env.size_x = 1.6;
  env.size_z = 4;
  env.grid.heading_slots = 8;
  env.character_radius_m = 0.2;
  env.bombs.cell_m = 0.4;
  env.starts = {{"stand_idle:0", 0.8, 2.1, 0, 0}, {"stand_idle:0", 0.8, 1.3, 180, 0}};
  env.clips = corridor_clips();
  return env;
}

// A 2.4 m square floor of four 1.2 m tiles: three fall at steps 4, 7 and 10, one stays.
inline Environment small_floor() {
  Environment env;
  env.name = "small_floor";
  env.kind = ScenarioKind::kFloor;
  env.size_x = 2.4;
  env.size_z = 2.4;
  env.grid.heading_slots = 8;
  env.character_radius_m = 0.2;
  env.floor.tiles = {{"south west", 0, 0, 1.2, 1.2, 4},
                     {"south east", 1.2, 0, 2.4, 1.2, 7},
                     {"north east", 1.2, 1.2, 2.4, 2.4, 10}};
  env.starts = {{"stand_idle:0", 0.6, 0.6, 0, 0}, {"stand_idle:0", 1.8, 1.8, 180, 0}};
  env.clips = corridor_clips();
  return env;
}

}  // namespace styleirl::testing
