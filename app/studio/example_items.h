#pragma once
// Examples as project entries: a ProjectItem of the examples section holds one example object
// of the `styleirl-scenario-examples/1` format (docs/formats.md): name, environment, start and
// clips; keys the studio does not know are kept.

#include <optional>

#include <QString>
#include <QVector>

#include "app/project/project_data.h"
#include "core/scenario/examples.h"

namespace styleirl::studio {

ProjectItem example_item(const ScenarioExample& example);
// The example an entry holds; nullopt with *error set when it is not one.
std::optional<ScenarioExample> item_example(const ProjectItem& item, QString* error = nullptr);

}  // namespace styleirl::studio
