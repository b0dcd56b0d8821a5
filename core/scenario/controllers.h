#pragma once
// Scripted controllers for the bundled styles (issue 15: the paper made its navigation examples
// by simulating hand-made controllers). Each picks, in every state, the action with the best
// hand-written score of what the action does; for maps the score's main term is the number of
// actions left to the goal along the MDP's own actions (Dijkstra from the goal; for the playful
// style a jump over an obstacle costs nothing), so the controller does not get stuck behind
// walls. They make examples; they are not the learned styles.
//
// The controllers search four (navigation) or three (map) actions ahead for the best discounted sum
// of scores, so they can turn before they walk. Styles: navigation "walk" (walk toward the desired
// direction at about 1.2 m/s), "backward" (walk there backwards), "run" (as fast as possible); map
// "normal" (around obstacles, keeping its distance), "playful" (jumps over low obstacles on its
// way), "watchful" (turns its head to the closest obstacle); bombardment and floor "relaxed"
// (walks on, avoids damage), "scared" (keeps as far from the bombs as it can),
// "procrastinating" (stands still until a bomb would catch it), searching four actions ahead.

#include <string>
#include <vector>

#include "core/mdp/trajectory.h"
#include "core/scenario/scenario_mdp.h"
#include "core/util/result.h"

namespace styleirl {

// The styles a scenario kind has controllers for.
std::vector<std::string> scripted_styles(ScenarioKind kind);

// Rolls the style's controller out from start for at most steps steps, stopping at the goal.
// Fails on a style the scenario has no controller for.
Result<Trajectory> run_scripted(const ScenarioMdp& mdp, const std::string& style, StateId start,
                                int steps);

}  // namespace styleirl
