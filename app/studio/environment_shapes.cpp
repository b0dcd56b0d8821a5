#include "app/studio/environment_shapes.h"

#include <QCoreApplication>
#include <QJsonArray>

namespace styleirl::studio {

namespace {

bool read_point(const QJsonValue& v, float& x, float& z) {
  const QJsonArray a = v.toArray();
  if (!v.isArray() || a.size() != 2 || !a[0].isDouble() || !a[1].isDouble()) return false;
  x = static_cast<float>(a[0].toDouble());
  z = static_cast<float>(a[1].toDouble());
  return true;
}

bool read_rect(const QJsonObject& o, ShapeRect& r) {
  return read_point(o.value(QLatin1String("min")), r.min_x, r.min_z) &&
         read_point(o.value(QLatin1String("max")), r.max_x, r.max_z) && r.min_x < r.max_x &&
         r.min_z < r.max_z;
}

}  // namespace

EnvironmentShapes environment_shapes(const QJsonObject& env, QStringList* problems) {
  EnvironmentShapes out;
  const QString name = env.value(QLatin1String("name")).toString();
  const QJsonArray obstacles = env.value(QLatin1String("obstacles")).toArray();
  for (qsizetype i = 0; i < obstacles.size(); ++i) {
    ShapeRect r;
    const QJsonObject o = obstacles[i].toObject();
    r.height = static_cast<float>(o.value(QLatin1String("height")).toDouble(0.5));
    if (!read_rect(o, r) || !(r.height > 0)) {
      if (problems) {
        *problems << QCoreApplication::translate("EnvironmentShapes",
                                                 "environment %1: obstacle %2 is not drawn: it "
                                                 "needs \"min\" below \"max\" and a height above 0")
                         .arg(name)
                         .arg(i);
      }
      continue;
    }
    out.obstacles.push_back(r);
  }
  const QJsonValue goal = env.value(QLatin1String("goal"));
  if (goal.isObject()) {
    out.has_goal = read_rect(goal.toObject(), out.goal);
    if (!out.has_goal && problems) {
      *problems << QCoreApplication::translate("EnvironmentShapes",
                                               "environment %1: its goal is not drawn: it needs "
                                               "\"min\" below \"max\"")
                       .arg(name);
    }
  }
  return out;
}

void add_shapes(const EnvironmentShapes& shapes, render::SceneBuilder& builder) {
  for (qsizetype i = 0; i < shapes.obstacles.size(); ++i) {
    const ShapeRect& r = shapes.obstacles[i];
    (void)builder.add_obstacle({r.min_x, 0, r.min_z}, {r.max_x, r.height, r.max_z},
                               static_cast<int>(i));
  }
  if (shapes.has_goal) {
    const ShapeRect& g = shapes.goal;
    (void)builder.add_goal({g.min_x, g.min_z}, {g.max_x, g.max_z}, -1);
  }
}

}  // namespace styleirl::studio
