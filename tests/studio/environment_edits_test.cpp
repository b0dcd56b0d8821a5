// Environment editing without a display: items' geometry, the entry's JSON with one item
// changed (other keys kept), added or removed, each checked by core's parser; new environments
// of every scenario kind; and picking items with a ray from the camera, the same in logical and
// device pixels.

#include <catch2/catch.hpp>

#include <QJsonArray>

#include "app/studio/environment_edits.h"
#include "app/studio/environment_picking.h"
#include "app/studio/scenario_items.h"
#include "core/scenario/environment_json.h"
#include "tests/studio/environment_test_util.h"

using namespace styleirl;
using namespace styleirl::studio;
using styleirl::studio::testing::screen_of;
using styleirl::studio::testing::top_camera;

namespace {

QJsonObject crates_json() {
  QJsonObject o = new_environment_json(ScenarioKind::kMap, QStringLiteral("m"));
  QJsonObject tall{{"name", "pillar"},
                   {"min", QJsonArray{6.0, 1.6}},
                   {"max", QJsonArray{6.6, 2.2}},
                   {"height_m", 2.0},
                   {"note", "kept"}};
  QJsonArray obstacles = o.value("obstacles").toArray();
  obstacles.append(tall);
  o.insert("obstacles", obstacles);
  o.insert("description", "a designer's words");
  return o;
}

Environment parsed(const QJsonObject& json) {
  Result<Environment> env = check_environment(QStringLiteral("m"), json);
  INFO((env ? std::string() : env.error()));
  REQUIRE(env);
  return *env;
}

}  // namespace

TEST_CASE("a new environment of every scenario kind is valid and of that kind") {
  for (ScenarioKind k : {ScenarioKind::kMap, ScenarioKind::kNavigation, ScenarioKind::kBombardment,
                         ScenarioKind::kFloor}) {
    const Environment env = parsed(new_environment_json(k, QStringLiteral("m")));
    CHECK(env.kind == k);
    CHECK(env.name == "m");
    CHECK_FALSE(env.starts.empty());
  }
  CHECK(parsed(new_environment_json(ScenarioKind::kFloor, "f")).floor.tiles.size() == 8);
  // Clips and discretization come from the project's environment of the same kind.
  QJsonObject like = new_environment_json(ScenarioKind::kMap, QStringLiteral("x"));
  like.insert("clips", QJsonObject{{"takes", QJsonArray{"walk"}}});
  like.insert("discretization", QJsonObject{{"cell_m", 0.25}, {"heading_slots", 8}});
  const Environment env = parsed(new_environment_json(ScenarioKind::kMap, "m", like));
  CHECK(env.clips.takes == std::vector<std::string>{"walk"});
  CHECK(env.grid.cell_m == 0.25);
}

TEST_CASE("an item's geometry moves and resizes about its centre") {
  ItemGeometry g{1, 2, 3, 6};
  CHECK(g.centre_x() == 2);
  CHECK(g.centre_z() == 4);
  g.set_centre(5, 5);
  CHECK((g.min_x == 4 && g.max_x == 6 && g.min_z == 3 && g.max_z == 7));
  g.set_size(1, 1);
  CHECK((g.min_x == 4.5 && g.max_x == 5.5 && g.min_z == 4.5 && g.max_z == 5.5));
  CHECK(snap(0.31, 0.2) == Approx(0.4));
  CHECK(snap(0.29, 0.2) == Approx(0.2));
  CHECK(snap(0.29, 0) == 0.29);
}

TEST_CASE("writing an item changes its keys only") {
  const QJsonObject json = crates_json();
  Environment env = parsed(json);
  const EnvItemRef pillar{EnvPart::obstacle, 1};
  ItemGeometry g = *geometry_of(env, pillar);
  g.set_centre(6.3, 3.0);
  g.height_m = 1.5;
  const QJsonObject after = write_item(json, with_geometry(env, pillar, g), pillar);
  const QJsonObject o = after.value("obstacles").toArray()[1].toObject();
  CHECK(o.value("note").toString() == "kept");
  CHECK(o.value("min").toArray()[1].toDouble() == Approx(2.7));
  CHECK(o.value("height_m").toDouble() == 1.5);
  CHECK(after.value("description").toString() == "a designer's words");
  CHECK(after.value("obstacles").toArray()[0] == json.value("obstacles").toArray()[0]);
  const Environment back = parsed(after);
  CHECK(back.obstacles[1].max_z == Approx(3.3));
  // A start takes the geometry's centre and heading.
  const EnvItemRef start{EnvPart::start, 0};
  ItemGeometry s = *geometry_of(env, start);
  s.set_centre(2.0, 1.5);
  s.heading_deg = 90;
  const Environment moved = parsed(write_item(json, with_geometry(env, start, s), start));
  CHECK(
      (moved.starts[0].x == 2.0 && moved.starts[0].z == 1.5 && moved.starts[0].heading_deg == 90));
  CHECK(moved.starts[0].clip == env.starts[0].clip);
}

TEST_CASE("core refuses an edit that makes the environment invalid, naming the item") {
  const QJsonObject json = crates_json();
  const Environment env = parsed(json);
  const EnvItemRef pillar{EnvPart::obstacle, 1};
  ItemGeometry g = *geometry_of(env, pillar);
  g.set_centre(4.0, 3.8);  // onto obstacle 1
  Result<Environment> overlap =
      check_environment("m", write_item(json, with_geometry(env, pillar, g), pillar));
  REQUIRE_FALSE(overlap);
  CHECK(overlap.error().find("pillar") != std::string::npos);
  g.set_centre(9.5, 1.0);  // off the map
  CHECK_FALSE(check_environment("m", write_item(json, with_geometry(env, pillar, g), pillar)));
  // A map needs its goal and a start.
  CHECK_FALSE(check_environment("m", remove_item(json, {EnvPart::goal, 0})));
  CHECK_FALSE(check_environment("m", remove_item(json, {EnvPart::start, 0})));
}

TEST_CASE("items are added and removed") {
  const QJsonObject json = crates_json();
  const Environment env = parsed(json);
  EnvItemRef added;
  const Environment more = parsed(add_item(json, env, EnvPart::obstacle, 1.0, 6.0, 0.6, &added));
  CHECK(added == EnvItemRef{EnvPart::obstacle, 2});
  REQUIRE(more.obstacles.size() == 3);
  CHECK(more.obstacles[2].name == "obstacle 3");
  CHECK(more.obstacles[2].min_x == Approx(0.7));
  const Environment starts = parsed(add_item(json, env, EnvPart::start, 1.0, 1.0, 0.6, &added));
  CHECK(added == EnvItemRef{EnvPart::start, 1});
  CHECK((starts.starts.size() == 2 && starts.starts[1].x == 1.0));
  add_item(json, env, EnvPart::goal, 1, 1, 1, &added);
  CHECK_FALSE(added.valid());  // it has one
  const Environment fewer = parsed(remove_item(json, {EnvPart::obstacle, 0}));
  REQUIRE(fewer.obstacles.size() == 1);
  CHECK(fewer.obstacles[0].name == "pillar");
}

TEST_CASE("the bomb sequence and the floor schedule are written and checked") {
  const QJsonObject corridor = new_environment_json(ScenarioKind::kBombardment, "c");
  BombSchedule b = parsed(corridor).bombs;
  b.period_steps = 4;
  b.fuse_steps = 7;
  b.drop = BombSchedule::Drop::kAhead;
  const Environment after = parsed(write_bombs(corridor, b));
  CHECK((after.bombs.period_steps == 4 && after.bombs.fuse_steps == 7));
  CHECK(after.bombs.drop == BombSchedule::Drop::kAhead);
  b.fuse_steps = 9;  // more than twice the period: more than two live bombs
  CHECK_FALSE(check_environment("c", write_bombs(corridor, b)));
  const QJsonObject floor = new_environment_json(ScenarioKind::kFloor, "f");
  FloorSchedule f = parsed(floor).floor;
  f.warning_steps = 3;
  f.tiles[2].fall_step = 40;
  const Environment fl = parsed(write_floor(floor, f));
  CHECK((fl.floor.warning_steps == 3 && fl.floor.tiles[2].fall_step == 40));
  f.tiles[2].fall_step = kMaxFallStep + 1;
  CHECK_FALSE(check_environment("f", write_floor(floor, f)));
}

TEST_CASE("picking finds the item under the cursor, in logical and device pixels alike") {
  const Environment env = parsed(crates_json());
  const render::OrbitCamera camera = top_camera(8, 8);
  const float w = 800, h = 500;
  auto pick_at = [&](const Eigen::Vector3f& p, float dpr) {
    const QPointF s = screen_of(camera, p, w, h);
    return pick_environment(
        env, camera.ray_through(float(s.x()) * dpr, float(s.y()) * dpr, w * dpr, h * dpr));
  };
  for (float dpr : {1.0f, 1.5f, 2.0f}) {
    INFO("device pixel ratio " << dpr);
    auto pillar = pick_at({6.3f, 2.0f, 1.9f}, dpr);  // its top
    REQUIRE(pillar);
    CHECK(pillar->ref == EnvItemRef{EnvPart::obstacle, 1});
    CHECK(pillar->point.y() == Approx(2.0f).margin(1e-3));
    auto goal = pick_at({4.0f, 0.0f, 7.3f}, dpr);
    REQUIRE(goal);
    CHECK(goal->ref == EnvItemRef{EnvPart::goal, 0});
    auto start = pick_at({4.0f, 0.0f, 1.0f}, dpr);
    REQUIRE(start);
    CHECK(start->ref == EnvItemRef{EnvPart::start, 0});
    CHECK_FALSE(pick_at({1.0f, 0.0f, 1.0f}, dpr));  // bare ground
  }
  // The ray meets planes where the camera looks; never behind it.
  const render::Ray down{{1, 5, 2}, {0, -1, 0}};
  REQUIRE(ray_plane(down, 0.5f));
  CHECK(ray_plane(down, 0.5f)->isApprox(Eigen::Vector2f(1, 2)));
  CHECK_FALSE(ray_plane(down, 6.0f));
  CHECK_FALSE(ray_plane({{0, 1, 0}, {1, 0, 0}}, 0.0f));
}
