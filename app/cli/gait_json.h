#pragma once
// Gait figures (core/motion/graph/gait_figures.h) as one JSON line, shared by `motion gait`
// and `motion starter --figures`.

#include <ostream>
#include <string>

#include "core/motion/graph/gait_figures.h"

namespace styleirl::cli {

void print_gait_figures(std::ostream& out, const std::string& file, const GaitFigures& g);

}  // namespace styleirl::cli
