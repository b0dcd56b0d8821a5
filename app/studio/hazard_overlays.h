#pragma once
// The scenario's own state as the viewport draws it at a moment of a take (issue 17,
// "Viewport"): the bombardment's bombs with their countdowns, dropping from the sky when they
// are dropped and exploding when their fuse ends, and the falling floor's tiles, warned and
// then falling away. Timed by the playback clock: path clip k plays from state states[k], and
// what changed at its start (a bomb dropped or exploded, a tile fell) is animated over its first
// moments. Plain functions, testable without a display.

#include <vector>

#include <QString>

#include "core/motion/playback/clip_path.h"
#include "core/scenario/scenario_mdp.h"
#include "render/scene_builder.h"

namespace styleirl::studio {

// The hazards at time t (seconds) of path, whose clip k starts in states[k] (a trajectory's
// states; the path's clips beyond states.size() show the last one). Nothing for the map and
// navigation scenarios.
void add_hazards(const ScenarioMdp& mdp, const std::vector<StateId>& states, const ClipPath& path,
                 double t, render::SceneBuilder& builder);

// One line for the state overlay: "bombs: 1 step to the blast at z 4.2 m, 4 steps at z 6.6 m"
// or "time step 5 · tiles: 3 of 12 fallen, next in 2 steps (tile 'east')"; empty for the other
// scenarios.
QString hazard_state_text(const ScenarioMdp& mdp, StateId s);

// How long a drop, a blast and a tile's fall are animated from the start of their clip.
inline constexpr double kDropSeconds = 0.45, kBlastSeconds = 0.8, kFallSeconds = 0.9;

}  // namespace styleirl::studio
