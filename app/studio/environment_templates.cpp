// new_environment_json (environment_edits.h): the starting point of a new environment of each
// scenario kind, in the shape of the bundled environments (assets/environments).

#include <QJsonArray>

#include "app/studio/environment_edits.h"
#include "core/scenario/environment_json.h"

namespace styleirl::studio {

namespace {

QJsonArray strings(std::initializer_list<const char*> list) {
  QJsonArray a;
  for (const char* s : list) a.append(QString::fromLatin1(s));
  return a;
}

QJsonObject box(double x0, double z0, double x1, double z1) {
  return QJsonObject{{QStringLiteral("min"), QJsonArray{x0, z0}},
                     {QStringLiteral("max"), QJsonArray{x1, z1}}};
}

QJsonObject start(double x, double z, double heading) {
  return QJsonObject{{QStringLiteral("clip"), QStringLiteral("stand_idle:0")},
                     {QStringLiteral("x"), x},
                     {QStringLiteral("z"), z},
                     {QStringLiteral("heading_deg"), heading}};
}

// The clips the bundled map and hazard environments use (the demo's motion library).
QJsonObject map_clips() {
  return QJsonObject{
      {QStringLiteral("takes"),
       strings({"stand_idle", "walk_start", "walk", "walk_stop", "walk_turn_left_45",
                "walk_turn_right_45", "jump_over_obstacle", "sidestep_left", "sidestep_right"})}};
}
QJsonObject hazard_clips() {
  return QJsonObject{
      {QStringLiteral("takes"),
       strings({"stand_idle", "walk_start", "walk", "walk_stop", "walk_turn_left_45",
                "walk_turn_right_45", "turn_in_place_left_90", "turn_in_place_right_90",
                "jump_forward", "walk_backward", "sidestep_left", "sidestep_right"})}};
}

void add_map(QJsonObject& o) {
  o.insert(QLatin1String("size_m"), QJsonArray{8, 8});
  o.insert(QLatin1String("discretization"),
           QJsonObject{{QStringLiteral("cell_m"), 0.2}, {QStringLiteral("heading_slots"), 16}});
  o.insert(QLatin1String("clips"), map_clips());
  QJsonObject crate = box(3.2, 3.6, 4.8, 4.0);
  crate.insert(QLatin1String("name"), QStringLiteral("obstacle 1"));
  crate.insert(QLatin1String("height_m"), 0.4);
  o.insert(QLatin1String("obstacles"), QJsonArray{crate});
  o.insert(QLatin1String("goal"), box(3.4, 6.8, 4.6, 7.8));
  o.insert(QLatin1String("starts"), QJsonArray{start(4.0, 1.0, 0)});
}

void add_navigation(QJsonObject& o) {
  o.insert(QLatin1String("gamma"), 0.9);
  o.insert(QLatin1String("discretization"), QJsonObject{{QStringLiteral("direction_slots"), 60}});
  o.insert(
      QLatin1String("clips"),
      QJsonObject{{QStringLiteral("takes"),
                   strings({"stand_idle", "walk_start", "walk", "walk_stop", "walk_turn_left_45",
                            "walk_turn_right_45", "walk_turn_left_90", "walk_turn_right_90",
                            "turn_in_place_left_90", "turn_in_place_right_90", "walk_backward"})}});
  QJsonArray starts;
  for (double d : {0.0, 90.0, 180.0, -90.0}) {
    starts.append(QJsonObject{{QStringLiteral("clip"), QStringLiteral("stand_idle:0")},
                              {QStringLiteral("direction_deg"), d}});
  }
  o.insert(QLatin1String("starts"), starts);
}

void add_hazard_common(QJsonObject& o) {
  o.insert(QLatin1String("discretization"),
           QJsonObject{{QStringLiteral("cell_m"), 0.2}, {QStringLiteral("heading_slots"), 8}});
  o.insert(QLatin1String("clips"), hazard_clips());
  o.insert(QLatin1String("character_radius_m"), 0.2);
}

void add_bombardment(QJsonObject& o) {
  o.insert(QLatin1String("size_m"), QJsonArray{1.6, 12});
  add_hazard_common(o);
  o.insert(QLatin1String("bombs"), QJsonObject{{QStringLiteral("period_steps"), 3},
                                               {QStringLiteral("fuse_steps"), 6},
                                               {QStringLiteral("blast_radius_m"), 1.0},
                                               {QStringLiteral("cell_m"), 0.4},
                                               {QStringLiteral("drop"), QStringLiteral("above")}});
  o.insert(QLatin1String("starts"), QJsonArray{start(0.8, 6.0, 0)});
}

void add_floor(QJsonObject& o) {
  o.insert(QLatin1String("size_m"), QJsonArray{3.6, 3.6});
  add_hazard_common(o);
  // Nine 1.2 m tiles; the outer ring falls one every three steps from step 4, the centre stays.
  const int ring[8][2] = {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}};
  QJsonArray tiles;
  for (int k = 0; k < 8; ++k) {
    const int i = ring[k][0], j = ring[k][1];
    QJsonObject t = box(1.2 * i, 1.2 * j, 1.2 * (i + 1), 1.2 * (j + 1));
    t.insert(QLatin1String("name"), QStringLiteral("tile %1,%2").arg(i).arg(j));
    t.insert(QLatin1String("fall_step"), 4 + 3 * k);
    tiles.append(t);
  }
  o.insert(QLatin1String("floor"),
           QJsonObject{{QStringLiteral("warning_steps"), 6}, {QStringLiteral("tiles"), tiles}});
  o.insert(QLatin1String("starts"), QJsonArray{start(1.8, 1.8, 0)});
}

}  // namespace

QJsonObject new_environment_json(ScenarioKind kind, const QString& name, const QJsonObject& like) {
  QJsonObject o{{QStringLiteral("format"), QString::fromLatin1(kEnvironmentFormat)},
                {QStringLiteral("name"), name},
                {QStringLiteral("scenario"), QString::fromLatin1(scenario_kind_name(kind))},
                {QStringLiteral("gamma"), 0.95}};
  switch (kind) {
    case ScenarioKind::kMap:
      add_map(o);
      break;
    case ScenarioKind::kNavigation:
      add_navigation(o);
      break;
    case ScenarioKind::kBombardment:
      add_bombardment(o);
      break;
    case ScenarioKind::kFloor:
      add_floor(o);
      break;
  }
  // What fits the project's motion library comes from its environment of the same kind.
  for (const char* key : {"clips", "discretization", "gamma", "character_radius_m"}) {
    const QString k = QString::fromLatin1(key);
    if (like.contains(k)) o.insert(k, like.value(k));
  }
  if (like.contains(QLatin1String("starts"))) {
    // The start clip too: the first start's clip of the like environment.
    const QString clip = like.value(QLatin1String("starts"))
                             .toArray()
                             .at(0)
                             .toObject()
                             .value(QLatin1String("clip"))
                             .toString();
    QJsonArray starts = o.value(QLatin1String("starts")).toArray();
    for (qsizetype i = 0; i < starts.size() && !clip.isEmpty(); ++i) {
      QJsonObject s = starts[i].toObject();
      s.insert(QLatin1String("clip"), clip);
      starts[i] = s;
    }
    o.insert(QLatin1String("starts"), starts);
  }
  return o;
}

}  // namespace styleirl::studio
