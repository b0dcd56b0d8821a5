#pragma once
// Internal to core/scenario: the features the bombardment (Section 5.3, K = 7) and the falling
// floor share, so a style learned in a corridor runs on a floor unchanged. A floor's tile about
// to fall plays a bomb's part: its distance fills a bomb slot, and standing on a fallen or
// falling tile is damage. docs/scenarios.md has the table.

#include <algorithm>
#include <cmath>
#include <span>
#include <string>
#include <vector>

#include "core/scenario/clip_library.h"
#include "core/scenario/scenario_mdp.h"

namespace styleirl {

inline constexpr uint8_t kHazardDamage = 2;  // SpaceEdge::flags: the step ends in damage

// The two hazard slots: distances in the order added (soonest first); at most two kept.
struct HazardSlots {
  double d[2] = {0, 0};
  int n = 0;
  void add(double distance) {
    if (n < 2) d[n++] = distance;
  }
};

// Standing still: a clip tagged stand, or a turn on the spot (tagged turn, neither walk nor
// run). Walking: tagged walk, run, backward or sidestep.
inline bool hazard_standing(const ClipTags& t) {
  return t.stand || (t.turn && !t.walk && !t.run && !t.jump);
}
inline bool hazard_walking(const ClipTags& t) {
  return !hazard_standing(t) && !t.jump && (t.walk || t.run || t.backward || t.sidestep);
}

// what: "bomb" (the corridor) or "tile" (the floor), for the formulas' wording.
inline std::vector<FeatureInfo> hazard_feature_info(const std::string& what) {
  const std::string slot = what == "bomb" ? "the live bomb" : "the tile falling";
  return {
      {"damaged", 0, 1,
       what == "bomb" ? "1 when a bomb explodes within the blast radius of the landing"
                      : "1 when the landing is on a tile at or after its fall step"},
      {"standing", 0, 1, "1 for a clip tagged stand, or a turn on the spot"},
      {"walking", 0, 1, "1 for a clip tagged walk, run, backward or sidestep (not standing)"},
      {"jumping", 0, 1, "1 for a clip tagged jump"},
      {"hazard_0", 0, 1, "exp(-d) to " + slot + " soonest, 0 when there is none"},
      {"hazard_1", 0, 1, "exp(-d) to " + slot + " next soonest, 0 when there is none"},
      {"turn", -1, 1, "cos of the clip's change of heading (its landing's slots)"},
  };
}

inline void hazard_features(const LibraryClipInfo& clip, int turn_slots, int slots, bool damage,
                            const HazardSlots& hazards, std::span<float> phi) {
  std::fill(phi.begin(), phi.end(), 0.0f);
  phi[0] = damage ? 1.0f : 0.0f;
  phi[1] = hazard_standing(clip.tags) ? 1.0f : 0.0f;
  phi[2] = hazard_walking(clip.tags) ? 1.0f : 0.0f;
  phi[3] = clip.tags.jump ? 1.0f : 0.0f;
  for (int k = 0; k < hazards.n; ++k) phi[4 + k] = static_cast<float>(std::exp(-hazards.d[k]));
  phi[6] = static_cast<float>(std::cos(turn_slots * 2 * M_PI / slots));
}

}  // namespace styleirl
