#pragma once
// Building a ScenarioMdp from an Environment and a ClipLibrary (Lee & Popovic 2010, Sections
// 4.1 and 5). What every builder does (docs/scenarios.md has the details per scenario):
// 1. The clip subset: the environment's selection, then the largest strongly connected
//    component of the motion graph restricted to it, so every clip can follow and be followed.
// 2. Landings: for each clip and heading slot, the grid cell and slot its end is warped onto
//    (clip_warp.h): of the nearest cells and slots, the in-bounds one needing the least warp;
//    a pair with none is dropped and counted.
// 3. States reached from the starts, breadth first; an action that collides with an obstacle,
//    leaves the map or has no landing is not offered (counted by cause).
// 4. Pruning, iteratively: a state with no action left is removed, with the actions into it;
//    then what the starts no longer reach. Counts go to BuildReport.
// 5. The Mdp, states in key order, every action's features computed here once.

#include <atomic>
#include <memory>
#include <vector>

#include "core/motion/playback/clip_warp.h"
#include "core/scenario/clip_library.h"
#include "core/scenario/environment.h"
#include "core/scenario/scenario_mdp.h"
#include "core/util/result.h"

namespace styleirl {

struct BuildOptions {
  WarpBounds warp;
  // Widen warp's rotation bound to half a heading slot and its translation bound to half a
  // cell's diagonal where they are smaller, so every clip keeps an in-bounds landing at every
  // heading (with 8 slots a clip may need up to +-22.5 degrees). false: the bounds as given,
  // and what they cannot land is dropped and counted.
  bool widen_to_grid = true;
  // Checked between phases and every few thousand states; a set flag ends the build with the
  // error "cancelled".
  const std::atomic<bool>* cancel = nullptr;
};

// The environment must be valid (Environment::validate; load_environment validates). Fails,
// naming the item, when the clip selection names an unknown take or tag, has no strongly
// connected component, a start names a clip outside the subset, or a start has no way on.
Result<std::shared_ptr<const ScenarioMdp>> build_scenario(
    const Environment& env, std::shared_ptr<const ClipLibrary> library,
    const BuildOptions& options = {});

// Step 1 alone: the library indices of the subset, ascending; `selected` gets the selection's
// size before the component is taken.
Result<std::vector<int>> select_clips(const Environment& env, const ClipLibrary& library,
                                      int* selected = nullptr);

}  // namespace styleirl
