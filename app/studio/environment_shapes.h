#pragma once
// What the viewport can draw of an environment before core/scenario gives environments their
// types: its obstacles (boxes with a height) and its goal region, read from the project's
// environment object when it has them (docs/formats.md). Anything else is ignored here.

#include <QJsonObject>
#include <QVector>

#include "render/scene_builder.h"

namespace styleirl::studio {

struct ShapeRect {
  float min_x = 0, min_z = 0, max_x = 0, max_z = 0;
  float height = 0;  // obstacles only
};

struct EnvironmentShapes {
  QVector<ShapeRect> obstacles;
  bool has_goal = false;
  ShapeRect goal;
};

// Entries that are malformed are skipped, each with a line in *problems.
EnvironmentShapes environment_shapes(const QJsonObject& environment, QStringList* problems);
// Adds the shapes to a scene (obstacles by index as item, the goal as item -1).
void add_shapes(const EnvironmentShapes& shapes, render::SceneBuilder& builder);

}  // namespace styleirl::studio
