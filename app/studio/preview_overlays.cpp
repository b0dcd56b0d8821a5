#include "app/studio/preview_overlays.h"

#include <QCoreApplication>

namespace styleirl::studio {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("PreviewOverlays", text); }

std::vector<Eigen::Vector2f> ground_points(const std::vector<WorldPose>& poses) {
  std::vector<Eigen::Vector2f> out;
  for (const WorldPose& p : poses) {
    out.emplace_back(static_cast<float>(p.x), static_cast<float>(p.z));
  }
  return out;
}

}  // namespace

void add_preview_overlays(const PreviewResult& preview, const OverlayToggles& toggles,
                          render::SceneBuilder& builder) {
  if (!preview.mdp) return;
  if (toggles.value_map && !preview.cell_values.empty()) {
    const float cell = static_cast<float>(preview.mdp->environment().grid.cell_m);
    (void)builder.add_heat_map(preview.cell_values, preview.value_nx, preview.value_nz, cell,
                               Eigen::Vector2f::Zero());
  }
  // Navigation has no place on the floor: its poses are relative to the desired direction.
  if (preview.mdp->kind() != ScenarioKind::kMap) return;
  if (toggles.example_paths) {
    for (const std::vector<WorldPose>& e : preview.example_paths) {
      (void)builder.add_path(ground_points(e), render::kExamplePathColor, 0.06f);
    }
  }
  if (toggles.controller_path) {
    (void)builder.add_path(preview.root_path, render::kControllerPathColor, 0.08f);
  }
}

QString preview_state_text(const PreviewResult& preview, int k) {
  if (!preview.mdp || k < 0 || k >= static_cast<int>(preview.steps.size())) return {};
  const PreviewStep& step = preview.steps[static_cast<size_t>(k)];
  const Discretization& grid = preview.mdp->environment().grid;
  if (preview.mdp->kind() == ScenarioKind::kNavigation) {
    return tr("state: after %1, desired direction %2°")
        .arg(QString::fromStdString(preview.mdp->clip(step.state.clip).name))
        .arg(step.state.scenario * 360.0 / grid.direction_slots, 0, 'f', 0);
  }
  if (step.state.clip < 0) return tr("state: in the goal");
  return tr("state: after %1, MDP cell (%2, %3), heading %4°%5; playing %6")
      .arg(QString::fromStdString(preview.mdp->clip(step.state.clip).name))
      .arg(step.state.cell_x)
      .arg(step.state.cell_z)
      .arg(step.state.heading * 360.0 / grid.heading_slots, 0, 'f', 1)
      .arg(step.state.scenario == 1 ? tr(" (in the goal)") : QString())
      .arg(step.clip);
}

}  // namespace styleirl::studio
