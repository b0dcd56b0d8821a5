#pragma once
// Environment: the editable description of one scenario (Lee & Popovic 2010, Section 5), as a
// designer writes it in a `styleirl-environment/1` file (docs/formats.md): the scenario kind,
// the map's size, obstacles with heights, the goal region, start poses, gamma, and the
// discretization and clip subset the MDP is built with (build_scenario.h).
//
// Coordinates are the motion's ground plane: x and z in metres, the map covering
// [0, size_x] x [0, size_z]. Headings follow root_motion.h: 0 faces +Z, positive turns toward
// +X. validate() checks everything the builder relies on and names the item at fault.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/util/result.h"

namespace styleirl {

enum class ScenarioKind {
  kNavigation,   // 5.1: follow a desired direction; no position in the state
  kMap,          // 5.2: reach a goal (absorbing) around or over obstacles
  kBombardment,  // 5.3: a corridor (along z) where bombs fall and explode
  kFloor,        // transfer target: a floor whose tiles fall away on a schedule
};
// "navigation", "map", "bombardment", "floor"
const char* scenario_kind_name(ScenarioKind kind);
std::optional<ScenarioKind> parse_scenario_kind(const std::string& name);

// An axis-aligned box on the ground. Obstacles no higher than Environment::jump_clearance_m
// can be jumped over by a clip tagged jump; taller ones block every clip.
struct Obstacle {
  std::string name;  // for messages; defaults to "obstacle N"
  double min_x = 0, min_z = 0, max_x = 0, max_z = 0;
  double height_m = 1;
};

struct Region {
  double min_x = 0, min_z = 0, max_x = 0, max_z = 0;
  bool contains(double x, double z) const {
    return x >= min_x && x <= max_x && z >= min_z && z <= max_z;
  }
};

// Where an episode starts: the clip just played (its name, see clip_library.h; empty: the
// first clip of the subset tagged stand, else its first clip), and the pose. Maps use x, z
// and heading_deg; navigation uses direction_deg, the desired direction relative to the
// character's facing (positive to its left).
struct StartPose {
  std::string clip;
  double x = 0, z = 0, heading_deg = 0;
  double direction_deg = 0;
  friend bool operator==(const StartPose&, const StartPose&) = default;
};

// Bombardment and floor: the scenario's own state where an example starts (examples cut from a
// long run start mid-way). phase: bombardment the steps since the last drop, floor the time
// step; bombs_z: the live bombs' positions along the corridor (metres), [0] the older, [1] the
// newer, nullopt for an empty slot. Without a phase (every environment start) an episode starts
// at phase 0 with one bomb just dropped (bombardment) or at time step 0 (floor).
struct HazardStart {
  std::optional<int> phase;
  std::array<std::optional<double>, 2> bombs_z{};
  friend bool operator==(const HazardStart&, const HazardStart&) = default;
};

// Which clips of the motion library the MDP uses: a clip is in when its take (file stem) is
// listed in takes, or it carries one of tags (clip_tags.h: stand, walk, run, jump, sidestep,
// backward, turn), and it carries none of exclude_tags. Empty takes and tags select every clip.
// The builder then keeps the largest strongly connected component of the selection.
struct ClipSelection {
  std::vector<std::string> takes;
  std::vector<std::string> tags;
  std::vector<std::string> exclude_tags;
};

// Bombardment (Section 5.3): every period_steps steps a bomb is dropped, and it explodes
// fuse_steps steps later (period < fuse <= 2 period, so at most two are live); a step is one
// clip, so bomb timing follows clip length. A bomb lies on the corridor's centre line at a
// position quantized to cell_m along it, dropped above the character (kAbove) or ahead_m ahead
// of it in the direction it faces along the corridor (kAhead). Landing within blast_radius_m
// of a bomb as it explodes is damage.
struct BombSchedule {
  enum class Drop { kAbove, kAhead };
  int period_steps = 3;
  int fuse_steps = 6;
  double blast_radius_m = 1.0;
  double cell_m = 0.6;
  Drop drop = Drop::kAbove;
  double ahead_m = 1.2;
};

// Falling floor: each tile (an axis-aligned box of the floor) falls at step fall_step (counted
// from the episode's start) and stays fallen. A tile falling within warning_steps plays a
// bomb's part in the features; standing on a tile at or after its fall step is damage.
struct FallingTile {
  std::string name;  // for messages; defaults to "tile N"
  double min_x = 0, min_z = 0, max_x = 0, max_z = 0;
  int fall_step = 1;
};
struct FloorSchedule {
  std::vector<FallingTile> tiles;
  int warning_steps = 6;
};

struct Discretization {
  double cell_m = 0.2;       // map: grid cell size
  int heading_slots = 16;    // map: heading slots over a full turn
  int direction_slots = 60;  // navigation: desired-direction slots over a full turn
};

struct Environment {
  std::string name;  // shown in reports; defaults to the file's stem
  ScenarioKind kind = ScenarioKind::kMap;
  double size_x = 8, size_z = 8;  // metres (map)
  std::vector<Obstacle> obstacles;
  std::optional<Region> goal;  // map: required
  std::vector<StartPose> starts;
  double gamma = 0.95;
  Discretization grid;
  ClipSelection clips;
  double character_radius_m = 0.25;  // clearance the root path keeps from obstacles
  double jump_clearance_m = 0.5;     // obstacles this low can be jumped over
  BombSchedule bombs;                // bombardment
  FloorSchedule floor;               // floor

  // Checks ranges and geometry: sizes and slots in range, obstacles inside the map, not
  // overlapping and not degenerate, the goal inside the map and clear of obstacles, every
  // start inside the map and clear of obstacles by the character's radius, at least one
  // start. Bombardment: the schedule's numbers in range; floor: tiles inside the floor, not
  // overlapping, fall steps 1 to kMaxFallStep. The message names the item ("obstacle 'crate'",
  // "start 2", "tile 'east'") and the problem.
  Status validate() const;
};

// The largest map grid the builder accepts, in cells per side.
inline constexpr int kMaxCellsPerSide = 1000;
// The latest fall step a floor tile may have (the floor's state holds the time step).
inline constexpr int kMaxFallStep = 200;
// The most bomb positions along a corridor (bombs.cell_m cells).
inline constexpr int kMaxBombCells = 250;

}  // namespace styleirl
