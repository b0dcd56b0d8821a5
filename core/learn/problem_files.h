#pragma once
// A learning problem read from interchange files (docs/formats.md): pairs of an MDP file and a
// demonstrations file, every trajectory of a demonstrations file being an example in the MDP
// of its pair. The MDPs are owned here, so the problem's pointers stay valid as long as the
// ProblemFiles object lives (it is movable; the MDPs do not move with it).

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/learn/learning_problem.h"

namespace styleirl {

struct ProblemFiles {
  std::vector<std::unique_ptr<Mdp>> mdps;  // one per pair (a file named twice is read twice)
  std::vector<std::pair<std::string, std::string>> paths;  // (mdp, demos) per pair
  std::vector<Example> examples;                           // sources "<demos file>, trajectory <i>"
};

// Loads and validates every pair (errors name the file, trajectory and step). The examples
// still go through LearningProblem::create, which checks that the pairs share one feature set.
Result<ProblemFiles> load_problem_files(
    const std::vector<std::pair<std::string, std::string>>& mdp_and_demos);

}  // namespace styleirl
