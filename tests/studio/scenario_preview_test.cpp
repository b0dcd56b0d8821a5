// The studio's scenario preview without a display: the project's entries read as core's types,
// the scenario worker (build, solve warm, roll out, bake, replay examples; errors as one
// message; superseded requests skipped; the MDP cache), and the committed demo project being
// what assets/ makes today.

#include <catch2/catch.hpp>

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSet>
#include <QThread>

#include "app/project/project_file.h"
#include "app/studio/demo_project.h"
#include "app/studio/scenario_items.h"
#include "app/studio/scenario_worker.h"
#include "app/studio/studio_paths.h"
#include "core/scenario/examples.h"

using namespace styleirl;
using namespace styleirl::studio;

namespace {

const ProjectData& demo() {
  static const ProjectData d = [] {
    const DemoProject p = make_demo_project(assets_dir());
    REQUIRE(p.ok);
    return p.data;
  }();
  return d;
}

const ProjectItem& item(const QVector<ProjectItem>& items, const QString& name) {
  for (const ProjectItem& i : items) {
    if (i.name == name) return i;
  }
  FAIL("no entry " << name.toStdString());
  return items.front();
}

ClipLibraryPtr library() {
  static const ClipLibraryPtr lib = [] {
    Result<ClipLibrary> l = ClipLibrary::load({(assets_dir() + "/motions").toStdString()});
    REQUIRE(l);
    return std::make_shared<const ClipLibrary>(std::move(*l));
  }();
  return lib;
}

// A small map (3.6 m, 0.3 m cells) from the demo's open map: quick to build and solve.
ProjectItem small_map() {
  ProjectItem env = item(demo().environments, QStringLiteral("map_open_6m"));
  QJsonObject o = env.json;
  o.insert("name", "small");
  o.insert("size_m", QJsonArray{3.6, 3.6});
  o.insert("discretization", QJsonObject{{"cell_m", 0.3}, {"heading_slots", 8}});
  o.insert("obstacles",
           QJsonArray{QJsonObject{
               {"min", QJsonArray{1.2, 1.5}}, {"max", QJsonArray{2.4, 1.8}}, {"height_m", 0.4}}});
  o.insert("goal", QJsonObject{{"min", QJsonArray{2.4, 2.7}}, {"max", QJsonArray{3.3, 3.3}}});
  o.insert("starts",
           QJsonArray{
               QJsonObject{{"clip", "stand_idle:0"}, {"x", 1.0}, {"z", 0.6}, {"heading_deg", 0}},
               QJsonObject{{"clip", "stand_idle:0"}, {"x", 3.0}, {"z", 0.6}, {"heading_deg", 0}}});
  return {QStringLiteral("small"), o};
}

PreviewRequest request_for(const ProjectItem& env, const QString& style, int generation) {
  PreviewRequest r;
  r.generation = generation;
  r.environment = env;
  r.library = library();
  Result<StyleEntry> s = style_of(item(demo().styles, style));
  REQUIRE(s);
  r.styles = {*s};
  r.coefficients = {1.0};
  r.label = style + " in " + env.name;
  return r;
}

struct Run {
  std::shared_ptr<PreviewCancel> cancel = std::make_shared<PreviewCancel>();
  MdpCachePtr cache = std::make_shared<MdpCache>(3);  // each run its own, not the studio's
  ScenarioWorker worker{cancel, cache};
  std::vector<PreviewResultPtr> results;
  Run() {
    QObject::connect(&worker, &ScenarioWorker::previewed,
                     [this](const PreviewResultPtr& r) { results.push_back(r); });
  }
  PreviewResultPtr go(const PreviewRequest& r) {
    cancel->latest.store(r.generation);
    const size_t before = results.size();
    worker.preview(r);
    return results.size() > before ? results.back() : nullptr;
  }
};

}  // namespace

TEST_CASE("the committed demo project is what assets/ makes (styleirl-studio --write-demo)",
          "[studio]") {
  QFile f(demo_project_path());
  REQUIRE(f.open(QIODevice::ReadOnly));
  const QByteArray made = project_json(demo(), QFileInfo(demo_project_path()).absolutePath());
  INFO("stale: run  build/bin/styleirl-studio --write-demo assets/projects/demo.styleirl");
  CHECK(f.readAll() == made);
}

TEST_CASE("the demo project holds every shipped environment, style and example, each readable",
          "[studio]") {
  const ProjectData& d = demo();
  CHECK(d.environments.size() == 13);
  CHECK(d.environments.front().name == QStringLiteral("map_crates"));
  QSet<QString> environments;
  for (const ProjectItem& e : d.environments) {
    Result<Environment> env = environment_of(e);
    REQUIRE(env);
    environments.insert(e.name);
  }
  CHECK(d.styles.size() == 9);
  QSet<QString> styles;
  for (const ProjectItem& s : d.styles) {
    Result<StyleEntry> style = style_of(s);
    REQUIRE(style);
    CHECK(style->features.size() == style->weights.size());
    CHECK(s.json.value("learned_from").toObject().value("examples").toArray().size() > 0);
    styles.insert(s.name);
  }
  CHECK(d.examples.size() > 20);
  for (const ProjectItem& e : d.examples) {
    QString style;
    Result<ScenarioExample> ex = example_of(e, &style);
    REQUIRE(ex);
    CHECK(styles.contains(style));
    CHECK(environments.contains(QString::fromStdString(ex->environment)));
    CHECK(!ex->clips.empty());
  }
}

TEST_CASE("project entries that are not valid name the entry", "[studio]") {
  ProjectItem env = small_map();
  env.json.insert("size_m", QJsonArray{-1, 2});
  Result<Environment> e = environment_of(env);
  REQUIRE_FALSE(e);
  CHECK_THAT(e.error(), Catch::Contains("environment 'small'"));
  ProjectItem style{QStringLiteral("odd"), QJsonObject{{"name", "odd"},
                                                       {"scenario", "map"},
                                                       {"features", QJsonArray{"a", "b"}},
                                                       {"weights", QJsonArray{1.0}}}};
  Result<StyleEntry> s = style_of(style);
  REQUIRE_FALSE(s);
  CHECK_THAT(s.error(), Catch::Contains("style 'odd': 1 weights for 2 features"));
  style.json.insert("weights", QJsonArray{0.0, 0.0});
  CHECK_THAT(style_of(style).error(), Catch::Contains("every weight is zero"));
  style.json.insert("scenario", "space");
  CHECK_THAT(style_of(style).error(), Catch::Contains("navigation, map, bombardment or floor"));
  ProjectItem ex{QStringLiteral("e"), QJsonObject{{"name", "e"}, {"environment", "small"}}};
  CHECK_FALSE(example_of(ex));
}

TEST_CASE("the scenario worker previews a style: solved, rolled out to the goal, baked",
          "[studio]") {
  Run run;
  PreviewRequest r = request_for(small_map(), QStringLiteral("playful"), 1);
  // An example recorded there replays; one whose clips do not fit is listed, not dropped.
  ScenarioExample bad;
  bad.name = "bad";
  bad.environment = "small";
  bad.start.clip = "stand_idle:0";
  bad.start.x = 1.0;
  bad.start.z = 0.6;
  bad.clips = {"no_such_clip:0"};
  r.examples = {{QStringLiteral("bad"), QStringLiteral("playful"), bad},
                {QStringLiteral("other"), QStringLiteral("normal"), bad}};
  r.style = QStringLiteral("playful");
  const PreviewResultPtr a = run.go(r);
  REQUIRE(a);
  INFO(a->error.toStdString());
  REQUIRE(a->error.isEmpty());
  CHECK(a->built);
  CHECK(a->work_thread == QThread::currentThreadId());  // the worker's thread: here, this one
  REQUIRE(a->path);
  REQUIRE(!a->trajectory.steps.empty());
  CHECK(a->path->num_clips() == static_cast<int>(a->clips.size()));
  CHECK(a->controller_path.size() == static_cast<size_t>(a->clips.size()) + 1);
  CHECK(a->steps.size() == static_cast<size_t>(a->clips.size()));
  // The controller reaches the goal region.
  const WorldPose end = a->controller_path.back();
  CHECK(a->mdp->environment().goal->contains(end.x, end.z));
  CHECK(a->example_paths.empty());
  REQUIRE(a->example_problems.size() == 1);
  CHECK(a->example_problems.front().contains("no_such_clip"));
  // Every example is checked, the other style's too; only the previewed style's is drawn.
  REQUIRE(a->replays.size() == 2);
  CHECK(a->replays.value(QStringLiteral("other")).contains("no_such_clip"));
  CHECK(a->value_nx == 12);
  CHECK(a->cell_values.size() == 144u);
  // Again, from the other start: the MDP comes from the cache and the solve starts warm.
  r.generation = 2;
  r.start = 1;
  const PreviewResultPtr b = run.go(r);
  REQUIRE(b);
  REQUIRE(b->error.isEmpty());
  CHECK_FALSE(b->built);
  CHECK(b->mdp == a->mdp);
  CHECK(b->solve_iterations <= 1);
  CHECK(b->policy_hash == a->policy_hash);
  CHECK(b->controller_path.front().x > 2.5);  // from start 2, at x = 3
  // Another style on the same MDP changes the policy.
  const PreviewResultPtr c = run.go(request_for(small_map(), QStringLiteral("watchful"), 3));
  REQUIRE(c);
  REQUIRE(c->error.isEmpty());
  CHECK(c->policy_hash != a->policy_hash);
}

TEST_CASE("the scenario worker gives one message for what cannot be previewed", "[studio]") {
  Run run;
  // A navigation style on a map: the features do not match.
  const PreviewResultPtr a = run.go(request_for(small_map(), QStringLiteral("walk"), 1));
  REQUIRE(a);
  CHECK_THAT(a->error.toStdString(), Catch::Contains("style 'walk' (navigation) has the features"));
  CHECK(!a->path);
  // An environment whose MDP cannot be built (its clips name no take of the library).
  ProjectItem env = small_map();
  env.json.insert("clips", QJsonObject{{"takes", QJsonArray{"moonwalk"}}});
  const PreviewResultPtr b = run.go(request_for(env, QStringLiteral("playful"), 2));
  REQUIRE(b);
  CHECK_THAT(b->error.toStdString(),
             Catch::Contains("environment 'small': the MDP cannot be built"));
  // A start the environment does not have.
  PreviewRequest r = request_for(small_map(), QStringLiteral("playful"), 3);
  r.start = 5;
  const PreviewResultPtr c = run.go(r);
  REQUIRE(c);
  CHECK_THAT(c->error.toStdString(), Catch::Contains("start 6 is not one of the environment's 2"));
}

TEST_CASE("the scenario worker skips a request a newer one superseded, and keeps few MDPs",
          "[studio]") {
  Run run;
  PreviewRequest r = request_for(small_map(), QStringLiteral("playful"), 1);
  run.cancel->latest.store(2);  // a newer request is out
  run.worker.preview(r);
  CHECK(run.results.empty());
  // Cache: its capacity of environments stay built; one more pushes the oldest out.
  const int capacity = static_cast<int>(run.cache->capacity());
  std::vector<ScenarioMdpPtr> built;
  for (int k = 0; k <= capacity; ++k) {
    ProjectItem env = small_map();
    env.json.insert("gamma", 0.9 + 0.01 * k);
    const PreviewResultPtr p = run.go(request_for(env, QStringLiteral("playful"), 10 + k));
    REQUIRE(p);
    REQUIRE(p->error.isEmpty());
    CHECK(p->built);
    built.push_back(p->mdp);
  }
  ProjectItem newest = small_map();
  newest.json.insert("gamma", 0.9 + 0.01 * capacity);
  CHECK_FALSE(run.go(request_for(newest, QStringLiteral("playful"), 20))->built);
  ProjectItem oldest = small_map();
  oldest.json.insert("gamma", 0.9);
  CHECK(run.go(request_for(oldest, QStringLiteral("playful"), 21))->built);
}
