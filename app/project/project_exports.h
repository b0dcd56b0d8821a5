#pragma once
// What a project's style becomes for a game or an animator's tools, for the CLI's `export`
// commands and the studio alike (docs/formats.md): its weights (styleirl-style-weights/1), its
// controller in an environment (styleirl-controller/1) and its previewed motion (BVH, glTF,
// GLB). prepare_export finds the style and the environment, loads the project's motion library
// and builds the environment's MDP; the exports then solve and write. Long work: call them off
// the UI thread. Errors are one line naming the item or the file.

#include <memory>
#include <string>

#include "app/project/project_contents.h"
#include "core/export/controller_file.h"
#include "core/export/style_weights.h"
#include "core/scenario/scenario_mdp.h"
#include "core/solve/optimal_policy.h"

namespace styleirl::studio {

struct ExportSource {
  ProjectContents contents;
  std::shared_ptr<const ClipLibrary> clips;
  ProjectStyle style;
  std::shared_ptr<const ScenarioMdp> mdp;
};

// environment empty: the first the style was learned in that the project has, else the
// project's first environment of the style's scenario.
// load: how the motion library's files are imported (load_project_clips).
Result<ExportSource> prepare_export(const ProjectData& data, const std::string& style,
                                    const std::string& environment,
                                    const decltype(LibraryOptions::load)& load = {});

// The style's weights held against mdp's features, and its priority as solver indices.
Result<SolveParams> style_solve_params(const ProjectStyle& style, const ScenarioMdp& mdp);

// The style's weights export, features and gamma from the source's MDP.
Result<StyleWeights> style_weights(const ExportSource& source);

Result<StyleWeights> export_weights(const ExportSource& source, const std::string& path);
Result<Controller> export_controller(const ExportSource& source, const std::string& path);

// The style's controller rolled out from start (an index into the environment's starts) for at
// most steps clips, baked (ClipPath), written as BVH (.bvh) or glTF (.gltf, .glb).
struct MotionExport {
  int clips = 0, frames = 0;
  double seconds = 0;
};
Result<MotionExport> export_motion(const ExportSource& source, int start, int steps,
                                   const std::string& path);

}  // namespace styleirl::studio
