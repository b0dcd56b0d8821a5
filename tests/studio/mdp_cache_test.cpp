// The studio's one MDP cache (app/studio/mdp_cache.h) without a display: an environment the
// preview built is the MDP the recorder drives in and the learner learns in, built once; the
// same environment asked for by two workers at once is built once; entries with the same
// content share; the cache is bounded; a failed or cancelled build is not kept.

#include <catch2/catch.hpp>

#include <thread>

#include <QJsonArray>
#include <QJsonDocument>

#include "app/studio/demo_project.h"
#include "app/studio/drive_worker.h"
#include "app/studio/learn_inputs.h"
#include "app/studio/mdp_cache.h"
#include "app/studio/motion_worker.h"
#include "app/studio/scenario_items.h"
#include "app/studio/scenario_worker.h"
#include "app/studio/studio_paths.h"

using namespace styleirl;
using namespace styleirl::studio;

namespace {

const LoadedMotionPtr& motion() {
  static const LoadedMotionPtr m =
      load_motion_library({QStringLiteral(STYLEIRL_SOURCE_DIR "/assets/motions")}).motion;
  REQUIRE(m);
  REQUIRE(m->scenario_clips);
  return m;
}

// A small map, quick to build: 3.6 m with 0.3 m cells.
ProjectItem small_map(double gamma = 0.95) {
  QJsonObject o{
      {"format", "styleirl-environment/1"},
      {"name", "small"},
      {"scenario", "map"},
      {"size_m", QJsonArray{3.6, 3.6}},
      {"gamma", gamma},
      {"discretization", QJsonObject{{"cell_m", 0.3}, {"heading_slots", 8}}},
      {"goal", QJsonObject{{"min", QJsonArray{2.4, 2.7}}, {"max", QJsonArray{3.3, 3.3}}}},
      {"starts", QJsonArray{QJsonObject{
                     {"clip", "stand_idle:0"}, {"x", 1.0}, {"z", 0.6}, {"heading_deg", 0}}}}};
  return {QStringLiteral("small"), o};
}

// The demo project's playful map style.
StyleEntry playful() {
  const DemoProject p = make_demo_project(assets_dir());
  REQUIRE(p.ok);
  for (const ProjectItem& i : p.data.styles) {
    if (i.name != QStringLiteral("playful")) continue;
    Result<StyleEntry> s = style_of(i);
    REQUIRE(s);
    return *s;
  }
  FAIL("the demo project has no playful style");
  return {};
}

Environment env_of(const ProjectItem& item) {
  Result<Environment> e = environment_of(item);
  REQUIRE(e);
  return *e;
}

}  // namespace

TEST_CASE("an environment previewed, then driven in and learned in, is built once",
          "[studio][mdp_cache]") {
  auto cache = std::make_shared<MdpCache>();
  // The preview's worker builds it and previews a style there.
  auto cancel = std::make_shared<PreviewCancel>();
  ScenarioWorker worker(cancel, cache);
  PreviewResultPtr result;
  QObject::connect(&worker, &ScenarioWorker::previewed,
                   [&](const PreviewResultPtr& r) { result = r; });
  PreviewRequest r;
  r.generation = 1;
  cancel->latest.store(1);
  r.environment = small_map();
  r.library = motion()->scenario_clips;
  r.styles = {playful()};
  r.coefficients = {1.0};
  worker.preview(r);
  REQUIRE(result);
  INFO(result->error.toStdString());
  REQUIRE(result->error.isEmpty());
  REQUIRE(result->mdp);
  CHECK(result->built);
  CHECK(cache->builds() == 1);

  // The recorder's MDP of the same entry is that object.
  std::shared_ptr<const ClipLibrary> lib;
  Result<ScenarioMdpPtr> drive =
      build_drive_mdp(r.environment.name, r.environment.json, motion(), &lib, *cache);
  REQUIRE(drive);
  CHECK(drive->get() == result->mdp.get());
  CHECK(cache->builds() == 1);

  // So is the learner's, once it has the project's loaded clips.
  ScenarioBuilds builds(cache);
  builds.set_library(motion()->scenario_clips);
  Result<std::shared_ptr<const ScenarioMdp>> learn = builds.get(
      QStringLiteral("unused: the loaded clips are used"), env_of(r.environment), nullptr);
  REQUIRE(learn);
  CHECK(learn->get() == result->mdp.get());
  CHECK(cache->builds() == 1);

  // Another environment is another build.
  Result<ScenarioMdpPtr> other =
      build_drive_mdp(QStringLiteral("small"), small_map(0.9).json, motion(), &lib, *cache);
  REQUIRE(other);
  CHECK(other->get() != result->mdp.get());
  CHECK(cache->builds() == 2);
}

TEST_CASE("two workers asking for one environment at once build it once", "[studio][mdp_cache]") {
  MdpCache cache;
  const Environment env = env_of(small_map());
  std::shared_ptr<const ScenarioMdp> got[2];
  std::thread a([&] { got[0] = cache.get(env, motion()->scenario_clips)->mdp; });
  std::thread b([&] { got[1] = cache.get(env, motion()->scenario_clips)->mdp; });
  a.join();
  b.join();
  REQUIRE(got[0]);
  CHECK(got[0] == got[1]);
  CHECK(cache.builds() == 1);
  CHECK(cache.size() == 1u);
}

TEST_CASE("the MDP cache is bounded, keeps the most recently used, and keeps no failure",
          "[studio][mdp_cache]") {
  MdpCache cache(2);
  const auto lib = motion()->scenario_clips;
  const Environment e1 = env_of(small_map(0.90)), e2 = env_of(small_map(0.91)),
                    e3 = env_of(small_map(0.92));
  const auto m1 = cache.get(e1, lib)->mdp;
  const auto m2 = cache.get(e2, lib)->mdp;
  CHECK_FALSE(cache.get(e1, lib)->built);  // e1 is now the most recently used
  CHECK(cache.get(e3, lib)->built);        // e2 goes
  CHECK(cache.size() == 2u);
  CHECK_FALSE(cache.get(e1, lib)->built);
  CHECK(cache.get(e2, lib)->built);
  CHECK(m2);  // a holder keeps its MDP after the cache let it go
  CHECK(m2->mdp().num_states() > 0);
  CHECK(cache.builds() == 4);

  // Another library object is another key.
  Result<ClipLibrary> copy = ClipLibrary::make(motion()->library, motion()->graph);
  REQUIRE(copy);
  CHECK(cache.get(e1, std::make_shared<const ClipLibrary>(std::move(*copy)))->built);

  // A build that fails is named each time and not kept; so is a cancelled one.
  Environment bad = e1;
  bad.clips.takes = {"moonwalk"};
  Result<MdpCache::Built> f = cache.get(bad, lib);
  REQUIRE_FALSE(f);
  CHECK_THAT(f.error(), Catch::Contains("moonwalk"));
  CHECK_FALSE(cache.get(bad, lib));
  const std::atomic<bool> cancel{true};
  Result<MdpCache::Built> c = cache.get(env_of(small_map(0.93)), lib, &cancel);
  REQUIRE_FALSE(c);
  CHECK_THAT(c.error(), Catch::Contains("cancelled"));
  CHECK(cache.get(env_of(small_map(0.93)), lib)->built);
  // No library: one message.
  Result<MdpCache::Built> none = cache.get(e1, nullptr);
  REQUIRE_FALSE(none);
  CHECK_THAT(none.error(), Catch::Contains("no motion library"));
}
