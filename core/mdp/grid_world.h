#pragma once
// A small grid-world MDP built from a text map: the bundled example problem (assets/examples/)
// and a readable fixture for tests. Not a motion-graph scenario; those live elsewhere.
//
// Map characters: '.' ground, '~' water, 'G' goal, 'S' start (ground), '#' wall (no state).
// Every non-wall cell is a state, numbered row by row. Actions, in this order, skipping moves into
// walls or off the map: stay, north, east, south, west. Features of an action (named below):
//   move  1 for a move, 0 for staying
//   water 1 when the action ends in water
//   goal  1 when the action ends on the goal

#include <string>
#include <vector>

#include "core/mdp/mdp.h"
#include "core/util/result.h"

namespace styleirl {

struct GridWorld {
  int width = 0;
  int height = 0;
  std::vector<std::string> rows;
  std::vector<int> state_of_cell;  // -1 for walls; cell = row * width + column
  std::vector<int> cell_of_state;
  Mdp mdp;
};

inline const std::vector<std::string> kGridWorldFeatures = {"move", "water", "goal"};

// Builds the grid world; the start states are the 'S' cells. Errors name the row and column.
Result<GridWorld> make_grid_world(const std::vector<std::string>& rows, double gamma);

// Reads a map file: one row per line; blank lines and lines starting with ';' are skipped.
Result<std::vector<std::string>> read_grid_map(const std::string& path);

// The direction character of action a in state s: 'o' stay, '^' north, '>' east, 'v' south,
// '<' west.
char grid_action_symbol(const GridWorld& world, StateId s, int action);

}  // namespace styleirl
