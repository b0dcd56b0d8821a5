#pragma once
// Shared by the export commands: --project FILE read through app/project, --style NAME and
// --environment NAME found in it, the environment built on the project's motion library, and
// the style solved there with its tie-breaking priority. Errors name the option or the item.

#include <memory>
#include <string>

#include "app/cli/options.h"
#include "app/project/project_contents.h"
#include "core/export/style_weights.h"
#include "core/scenario/scenario_mdp.h"
#include "core/solve/optimal_policy.h"

namespace styleirl::cli {

struct ProjectInputs {
  std::string path;
  studio::ProjectData data;
  studio::ProjectContents contents;
  std::shared_ptr<const ClipLibrary> clips;
  studio::ProjectStyle style;
};

// --project and --style (both required).
Result<ProjectInputs> read_project_inputs(const Options& o);

// The environment named by --environment, or, without it, the first the style was learned in
// that the project has, else the project's first of the style's scenario; built.
Result<std::shared_ptr<const ScenarioMdp>> style_environment(const ProjectInputs& in,
                                                             const Options& o);

// The style's weights held against mdp's features, and its priority as solver indices.
Result<SolveParams> style_solve_params(const studio::ProjectStyle& style, const ScenarioMdp& mdp);

// The style's weights export (core/export/style_weights.h), features and gamma from mdp.
Result<StyleWeights> style_weights(const ProjectInputs& in, const ScenarioMdp& mdp);

}  // namespace styleirl::cli
