#pragma once
// What the viewport adds to its scene for a preview (each toggled in the View menu): the paths
// of the examples recorded in the environment and the controller's path on the floor, the
// value function as a heat map over the map's cells, and the text of the state the character
// is in. Plain functions of a PreviewResult, testable without a display.

#include <QString>

#include "app/studio/scenario_worker.h"
#include "render/scene_builder.h"

namespace styleirl::studio {

struct OverlayToggles {
  bool example_paths = true;
  bool controller_path = true;
  bool value_map = false;
};

void add_preview_overlays(const PreviewResult& preview, const OverlayToggles& toggles,
                          render::SceneBuilder& builder);

// "state: clip walk:0, cell (20, 5), heading 45°" for the state before path clip k (map), or
// the desired direction (navigation); empty when k is not a clip of the preview.
QString preview_state_text(const PreviewResult& preview, int k);

}  // namespace styleirl::studio
