#pragma once
// The bundled example problem (assets/examples/): a grid world and the designer's demonstration
// of a "reach the goal, keep your feet dry" style. The demonstration is the optimal behaviour for
// the weights below, recorded from the start cell; `styleirl example` regenerates the files and a
// test checks the committed ones are what it makes.

#include <string>
#include <vector>

#include "core/mdp/grid_world.h"
#include "core/mdp/trajectory.h"

namespace styleirl::cli {

inline constexpr double kExampleGamma = 0.9;
// Weights for (move, water, goal): moving costs a little, water a lot, the goal pays.
inline const std::vector<double> kExampleWeights = {-0.05, -4.0, 1.0};
inline constexpr int kExampleSteps = 80;

struct GridWorldExample {
  GridWorld world;
  Demonstrations demos;
};

// Reads DIR/gridworld.map and builds the world and its demonstration.
Result<GridWorldExample> make_grid_world_example(const std::string& assets_dir);

// The default assets folder: $STYLEIRL_ASSETS if set, else the source tree's assets/.
std::string default_assets_dir();

}  // namespace styleirl::cli
