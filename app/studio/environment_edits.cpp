#include "app/studio/environment_edits.h"

#include <algorithm>
#include <cmath>

#include <QCoreApplication>
#include <QJsonArray>

#include "app/studio/scenario_items.h"

namespace styleirl::studio {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("EnvironmentEdits", text); }

// Values as a designer would type them: no 3.4000000000000004 in the file.
double tidy(double v) { return std::round(v * 1e6) / 1e6; }

QJsonArray pair(double a, double b) { return QJsonArray{tidy(a), tidy(b)}; }

void write_box(QJsonObject& o, double x0, double z0, double x1, double z1) {
  o.insert(QLatin1String("min"), pair(x0, z0));
  o.insert(QLatin1String("max"), pair(x1, z1));
}

// Writes one element of an array-valued key through f, creating the array or element as needed.
template <typename F>
void write_element(QJsonObject& json, const QString& key, int index, F f) {
  QJsonArray list = json.value(key).toArray();
  while (list.size() <= index) list.append(QJsonObject{});
  QJsonObject o = list[index].toObject();
  f(o);
  list[index] = o;
  json.insert(key, list);
}

double start_half_size(const Environment& env) { return std::max(0.2, env.character_radius_m); }

}  // namespace

void ItemGeometry::set_centre(double x, double z) { place(x, z, width(), depth()); }

void ItemGeometry::set_size(double w, double d) { place(centre_x(), centre_z(), w, d); }

void ItemGeometry::place(double x, double z, double w, double d) {
  min_x = x - 0.5 * w;
  max_x = x + 0.5 * w;
  min_z = z - 0.5 * d;
  max_z = z + 0.5 * d;
}

QString describe(const Environment& env, EnvItemRef ref) {
  const size_t i = static_cast<size_t>(std::max(0, ref.index));
  switch (ref.part) {
    case EnvPart::obstacle:
      if (i < env.obstacles.size())
        return tr("obstacle '%1'").arg(QString::fromStdString(env.obstacles[i].name));
      break;
    case EnvPart::goal:
      return tr("the goal");
    case EnvPart::start:
      return tr("start %1").arg(ref.index + 1);
    case EnvPart::tile:
      if (i < env.floor.tiles.size())
        return tr("tile '%1'").arg(QString::fromStdString(env.floor.tiles[i].name));
      break;
    case EnvPart::none:
      break;
  }
  return tr("nothing");
}

std::optional<ItemGeometry> geometry_of(const Environment& env, EnvItemRef ref) {
  ItemGeometry g;
  if (ref.index < 0) return std::nullopt;
  const size_t i = static_cast<size_t>(ref.index);
  switch (ref.part) {
    case EnvPart::obstacle: {
      if (i >= env.obstacles.size()) return std::nullopt;
      const Obstacle& o = env.obstacles[i];
      g.min_x = o.min_x, g.min_z = o.min_z, g.max_x = o.max_x, g.max_z = o.max_z;
      g.height_m = o.height_m;
      return g;
    }
    case EnvPart::goal:
      if (!env.goal) return std::nullopt;
      g.min_x = env.goal->min_x, g.min_z = env.goal->min_z;
      g.max_x = env.goal->max_x, g.max_z = env.goal->max_z;
      return g;
    case EnvPart::start: {
      if (i >= env.starts.size()) return std::nullopt;
      const StartPose& s = env.starts[i];
      const double h = start_half_size(env);
      g.min_x = s.x - h, g.max_x = s.x + h, g.min_z = s.z - h, g.max_z = s.z + h;
      g.heading_deg = s.heading_deg;
      g.direction_deg = s.direction_deg;
      return g;
    }
    case EnvPart::tile: {
      if (i >= env.floor.tiles.size()) return std::nullopt;
      const FallingTile& t = env.floor.tiles[i];
      g.min_x = t.min_x, g.min_z = t.min_z, g.max_x = t.max_x, g.max_z = t.max_z;
      g.fall_step = t.fall_step;
      return g;
    }
    case EnvPart::none:
      break;
  }
  return std::nullopt;
}

Environment with_geometry(Environment env, EnvItemRef ref, const ItemGeometry& g) {
  if (!geometry_of(env, ref)) return env;
  const size_t i = static_cast<size_t>(ref.index);
  switch (ref.part) {
    case EnvPart::obstacle: {
      Obstacle& o = env.obstacles[i];
      o.min_x = g.min_x, o.min_z = g.min_z, o.max_x = g.max_x, o.max_z = g.max_z;
      o.height_m = g.height_m;
      break;
    }
    case EnvPart::goal:
      *env.goal = Region{g.min_x, g.min_z, g.max_x, g.max_z};
      break;
    case EnvPart::start: {
      StartPose& s = env.starts[i];
      s.x = g.centre_x(), s.z = g.centre_z();
      s.heading_deg = g.heading_deg;
      s.direction_deg = g.direction_deg;
      break;
    }
    case EnvPart::tile: {
      FallingTile& t = env.floor.tiles[i];
      t.min_x = g.min_x, t.min_z = g.min_z, t.max_x = g.max_x, t.max_z = g.max_z;
      t.fall_step = g.fall_step;
      break;
    }
    case EnvPart::none:
      break;
  }
  return env;
}

double snap(double v, double step) { return step > 0 ? std::round(v / step) * step : v; }

QJsonObject write_item(QJsonObject json, const Environment& env, EnvItemRef ref) {
  if (!geometry_of(env, ref)) return json;
  const int i = ref.index;
  switch (ref.part) {
    case EnvPart::obstacle:
      write_element(json, QStringLiteral("obstacles"), i, [&](QJsonObject& o) {
        const Obstacle& ob = env.obstacles[static_cast<size_t>(i)];
        write_box(o, ob.min_x, ob.min_z, ob.max_x, ob.max_z);
        o.insert(QLatin1String("height_m"), tidy(ob.height_m));
        o.insert(QLatin1String("name"), QString::fromStdString(ob.name));
      });
      break;
    case EnvPart::goal: {
      QJsonObject o = json.value(QLatin1String("goal")).toObject();
      write_box(o, env.goal->min_x, env.goal->min_z, env.goal->max_x, env.goal->max_z);
      json.insert(QLatin1String("goal"), o);
      break;
    }
    case EnvPart::start:
      write_element(json, QStringLiteral("starts"), i, [&](QJsonObject& o) {
        const StartPose& s = env.starts[static_cast<size_t>(i)];
        if (!s.clip.empty()) o.insert(QLatin1String("clip"), QString::fromStdString(s.clip));
        if (env.kind == ScenarioKind::kNavigation) {
          o.insert(QLatin1String("direction_deg"), tidy(s.direction_deg));
        } else {
          o.insert(QLatin1String("x"), tidy(s.x));
          o.insert(QLatin1String("z"), tidy(s.z));
          o.insert(QLatin1String("heading_deg"), tidy(s.heading_deg));
        }
      });
      break;
    case EnvPart::tile:
      return write_floor(json, env.floor);
    case EnvPart::none:
      break;
  }
  return json;
}

QJsonObject write_bombs(QJsonObject json, const BombSchedule& b) {
  QJsonObject o = json.value(QLatin1String("bombs")).toObject();
  o.insert(QLatin1String("period_steps"), b.period_steps);
  o.insert(QLatin1String("fuse_steps"), b.fuse_steps);
  o.insert(QLatin1String("blast_radius_m"), tidy(b.blast_radius_m));
  o.insert(QLatin1String("cell_m"), tidy(b.cell_m));
  o.insert(QLatin1String("drop"), b.drop == BombSchedule::Drop::kAhead ? QStringLiteral("ahead")
                                                                       : QStringLiteral("above"));
  o.insert(QLatin1String("ahead_m"), tidy(b.ahead_m));
  json.insert(QLatin1String("bombs"), o);
  return json;
}

QJsonObject write_floor(QJsonObject json, const FloorSchedule& floor) {
  QJsonObject o = json.value(QLatin1String("floor")).toObject();
  o.insert(QLatin1String("warning_steps"), floor.warning_steps);
  QJsonArray tiles = o.value(QLatin1String("tiles")).toArray();
  while (tiles.size() > static_cast<qsizetype>(floor.tiles.size())) tiles.removeLast();
  for (size_t i = 0; i < floor.tiles.size(); ++i) {
    const FallingTile& t = floor.tiles[i];
    const qsizetype k = static_cast<qsizetype>(i);
    QJsonObject e = k < tiles.size() ? tiles[k].toObject() : QJsonObject{};
    write_box(e, t.min_x, t.min_z, t.max_x, t.max_z);
    e.insert(QLatin1String("name"), QString::fromStdString(t.name));
    e.insert(QLatin1String("fall_step"), t.fall_step);
    if (k < tiles.size()) {
      tiles[k] = e;
    } else {
      tiles.append(e);
    }
  }
  o.insert(QLatin1String("tiles"), tiles);
  json.insert(QLatin1String("floor"), o);
  return json;
}

QJsonObject remove_item(QJsonObject json, EnvItemRef ref) {
  auto remove_from = [&](QJsonObject& o, const QString& key) {
    QJsonArray list = o.value(key).toArray();
    if (ref.index >= 0 && ref.index < list.size()) list.removeAt(ref.index);
    o.insert(key, list);
  };
  switch (ref.part) {
    case EnvPart::obstacle:
      remove_from(json, QStringLiteral("obstacles"));
      break;
    case EnvPart::goal:
      json.remove(QLatin1String("goal"));
      break;
    case EnvPart::start:
      remove_from(json, QStringLiteral("starts"));
      break;
    case EnvPart::tile: {
      QJsonObject floor = json.value(QLatin1String("floor")).toObject();
      remove_from(floor, QStringLiteral("tiles"));
      json.insert(QLatin1String("floor"), floor);
      break;
    }
    case EnvPart::none:
      break;
  }
  return json;
}

QJsonObject add_item(QJsonObject json, const Environment& env, EnvPart part, double x, double z,
                     double size, EnvItemRef* added) {
  Environment after = env;
  EnvItemRef ref{part, 0};
  const double h = 0.5 * size;
  if (part == EnvPart::obstacle) {
    int n = static_cast<int>(env.obstacles.size()) + 1;
    auto used = [&](const std::string& name) {
      return std::any_of(env.obstacles.begin(), env.obstacles.end(),
                         [&](const Obstacle& o) { return o.name == name; });
    };
    while (used("obstacle " + std::to_string(n))) ++n;
    after.obstacles.push_back({"obstacle " + std::to_string(n), x - h, z - h, x + h, z + h, 1.0});
    ref.index = static_cast<int>(env.obstacles.size());
  } else if (part == EnvPart::start) {
    StartPose s = env.starts.empty() ? StartPose{} : env.starts.front();
    s.x = x, s.z = z;
    after.starts.push_back(s);
    ref.index = static_cast<int>(env.starts.size());
  } else if (part == EnvPart::goal && !env.goal) {
    after.goal = Region{x - h, z - h, x + h, z + h};
  } else {
    ref = {};
  }
  if (added) *added = ref;
  return ref.valid() ? write_item(std::move(json), after, ref) : json;
}

Result<Environment> check_environment(const QString& name, const QJsonObject& json) {
  return environment_of(ProjectItem{name, json});
}

}  // namespace styleirl::studio
