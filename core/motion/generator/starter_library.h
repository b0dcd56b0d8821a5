#pragma once
// The bundled starter library: a locomotion set on the starter humanoid (procedural_gait.h),
// rich enough for the scenarios and several styles, so a fresh checkout runs without anyone's
// motion capture. assets/motions/ holds the clips as BVH; `styleirl motion starter` writes
// them again, byte for byte (a test checks the committed files against it).
//
// Every clip starts and ends either in the stand pose or at the left foot's touch-down of a
// steady gait, so the motion graph links them: stand -> start -> walk (-> turns, faster and
// slower walks) -> stop -> stand, and stand -> jumps, sidesteps, backward steps, turns in
// place -> stand; runs, sneaks and playful walks have their own starts and stops.

#include <string>
#include <vector>

#include "core/motion/generator/procedural_gait.h"
#include "core/util/result.h"

namespace styleirl {

inline constexpr double kStarterFps = 30;

// The clips, in a fixed order, each with a unique name (the file is NAME.bvh).
std::vector<GaitSpec> starter_clip_specs();

// Writes every clip to dir/NAME.bvh (dir must exist); the paths written go to `written`.
Status write_starter_library(const std::string& dir, std::vector<std::string>* written = nullptr);

}  // namespace styleirl
