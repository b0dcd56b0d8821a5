#pragma once
// The project's environment, example and style entries (ProjectItem JSON objects) read as
// core/scenario's types, on any thread. The entries keep the shapes of the files they come from
// (docs/formats.md, `styleirl-project/1`): an environment is a `styleirl-environment/1` object,
// an example a `styleirl-scenario-examples/1` example with its "style", a style a
// `styleirl-style/1` object. Every reader validates through core's parsers and fails with one
// message naming the entry.

#include <string>
#include <vector>

#include <QJsonObject>
#include <QString>

#include "app/project/project_data.h"
#include "app/studio/environment_shapes.h"
#include "core/scenario/environment.h"
#include "core/scenario/examples.h"
#include "core/scenario/scenario_mdp.h"
#include "core/util/result.h"

namespace styleirl::studio {

// A style: reward weights over named features (Lee & Popovic 2010, Eq. 5: R = w . Phi).
struct StyleEntry {
  std::string name;
  std::string scenario;  // scenario_kind_name(): "map", "navigation", "bombardment", "floor"
  std::vector<std::string> features;
  std::vector<double> weights;  // one per feature, finite, not all zero
};

// The environment entry through parse_environment (warnings get its unknown keys).
Result<Environment> environment_of(const ProjectItem& item,
                                   std::vector<std::string>* warnings = nullptr);
// An example entry; *style gets its "style" (empty when it has none).
Result<ScenarioExample> example_of(const ProjectItem& item, QString* style = nullptr);
Result<StyleEntry> style_of(const ProjectItem& item);

// The style's weights in the order of mdp's features, or why they do not fit: the same set of
// feature names is needed (the order may differ).
Result<std::vector<double>> weights_for(const StyleEntry& style,
                                        const std::vector<FeatureInfo>& features);

// What the viewport draws of an environment: its obstacles and goal.
EnvironmentShapes shapes_of(const Environment& env);

}  // namespace styleirl::studio
