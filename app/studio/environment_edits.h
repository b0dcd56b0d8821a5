#pragma once
// Environment edits as plain functions (no widgets, any thread): which item of an environment
// an edit is about (EnvItemRef), the item's place and size as one editable value, and the
// project entry's JSON with one item changed, added or removed. An edit changes only the keys
// it is about, so the entry's other keys (a description, keys the studio does not know) stay.
// Whether the result is a valid environment is core's parser's decision (check_environment).

#include <optional>

#include <QJsonObject>
#include <QString>

#include "core/scenario/environment.h"
#include "core/util/result.h"

namespace styleirl::studio {

enum class EnvPart { none, obstacle, goal, start, tile };

struct EnvItemRef {
  EnvPart part = EnvPart::none;
  int index = -1;  // into obstacles, starts or floor.tiles; 0 for the goal
  bool valid() const { return part != EnvPart::none; }
  friend bool operator==(const EnvItemRef&, const EnvItemRef&) = default;
};

// An item's place: the box it covers (a start covers its character's disc), the obstacle's
// height, the start's heading (maps) or desired direction (navigation), the tile's fall step.
struct ItemGeometry {
  double min_x = 0, min_z = 0, max_x = 0, max_z = 0;
  double height_m = 0;
  double heading_deg = 0;
  double direction_deg = 0;
  int fall_step = 1;
  double centre_x() const { return 0.5 * (min_x + max_x); }
  double centre_z() const { return 0.5 * (min_z + max_z); }
  double width() const { return max_x - min_x; }
  double depth() const { return max_z - min_z; }
  // Keeps the size, moves the centre.
  void set_centre(double x, double z);
  // Keeps the centre, sets the size.
  void set_size(double width, double depth);
  // The box of that centre and size.
  void place(double x, double z, double width, double depth);
};

// "obstacle 'crate west'", "the goal", "start 2", "tile 'tile 0,0'".
QString describe(const Environment& env, EnvItemRef ref);
// Nothing when ref names no item of env.
std::optional<ItemGeometry> geometry_of(const Environment& env, EnvItemRef ref);
// env with the item at ref given g (a start takes g's centre).
Environment with_geometry(Environment env, EnvItemRef ref, const ItemGeometry& g);
// v rounded to the nearest multiple of step (step <= 0: v).
double snap(double v, double step);

// The entry's JSON with ref's item written from env (the item must exist in both).
QJsonObject write_item(QJsonObject json, const Environment& env, EnvItemRef ref);
QJsonObject write_bombs(QJsonObject json, const BombSchedule& bombs);
// The floor's warning steps and its tiles' fall steps.
QJsonObject write_floor(QJsonObject json, const FloorSchedule& floor);
QJsonObject remove_item(QJsonObject json, EnvItemRef ref);
// Adds an obstacle or a start at (x, z) (an obstacle of size x size metres, 1 m high, named
// "obstacle N" for the first free N), or the goal when there is none; *added gets its ref.
QJsonObject add_item(QJsonObject json, const Environment& env, EnvPart part, double x, double z,
                     double size, EnvItemRef* added);

// A new environment of a scenario kind, named name: the shape of the bundled ones (an 8 m map
// with one obstacle and a goal, the navigation directions, a 12 m bombardment corridor, a 3.6 m
// floor of nine tiles). like: an environment of the same kind whose clips, discretization,
// gamma and radius it takes (the project's motion library fits them); empty: the bundled ones'.
QJsonObject new_environment_json(ScenarioKind kind, const QString& name,
                                 const QJsonObject& like = {});

// Parses and validates the entry's JSON with core's environment parser.
Result<Environment> check_environment(const QString& name, const QJsonObject& json);

}  // namespace styleirl::studio
