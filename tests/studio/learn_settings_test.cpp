// The project's learning choices (settings.learning): they round-trip through the project file,
// a project without them gets the defaults and writes none, the priority order is applied to a
// scenario's features, and each malformed value is refused naming the key.

#include <catch2/catch.hpp>

#include <QJsonArray>
#include <QJsonDocument>

#include "app/project/learn_settings.h"
#include "app/project/project_file.h"
#include "app/studio/add_style.h"

using namespace styleirl::studio;

namespace {

QString error_of(const char* learning) {
  const QByteArray text = QByteArray(
                              "{\"format\": \"styleirl-project/1\", \"motion_library\": "
                              "{\"path\": \"m\"}, \"settings\": {\"learning\": ") +
                          learning + "}}";
  const ProjectRead r = parse_project(text, QStringLiteral("/p"));
  return r.ok ? QString() : r.error;
}

}  // namespace

TEST_CASE("learning settings: written, read back equal") {
  ProjectData d = new_project(QStringLiteral("/data/motions"));
  LearnSettings& s = d.settings.learning;
  s.algorithm = QStringLiteral("projection");
  s.max_iterations = 75;
  s.examples_off = {"take 3"};
  s.scenarios[QStringLiteral("map")] = {{"in_goal", "moving_s"}, {"jump"}};
  s.scenarios[QStringLiteral("navigation")] = {{}, {"facing"}};
  const ProjectRead r = parse_project(project_json(d, QStringLiteral("/data")), "/data");
  REQUIRE(r.ok);
  CHECK(r.data.settings.learning == s);
  CHECK(r.data == d);
}

TEST_CASE(
    "learning settings: the defaults are not written and are what a file without them "
    "gives") {
  const ProjectData d = new_project(QStringLiteral("/data/motions"));
  const QByteArray text = project_json(d, QStringLiteral("/data"));
  CHECK(!text.contains("learning"));
  const ProjectRead r = parse_project(text, "/data");
  REQUIRE(r.ok);
  CHECK(r.data.settings.learning == LearnSettings{});
  CHECK(r.data.settings.learning.algorithm == QStringLiteral("convex"));
}

TEST_CASE("learning settings: each malformed value is named") {
  CHECK(error_of("3") == "settings: \"learning\" must be an object");
  CHECK(error_of("{\"algorithm\": \"gradient\"}") ==
        "settings: learning: \"algorithm\" is \"convex\", \"projection\" or \"maxmargin\"");
  CHECK(error_of("{\"max_iterations\": 0}") ==
        "settings: learning: \"max_iterations\" must be a whole number from 1 to 1000");
  CHECK(error_of("{\"max_iterations\": 2.5}") ==
        "settings: learning: \"max_iterations\" must be a whole number from 1 to 1000");
  CHECK(error_of("{\"map\": {\"off\": [\"jump\", 3]}}") ==
        "settings: learning: map: \"off\" must be an array of feature names");
  CHECK(error_of("{\"map\": {\"priority\": \"jump\"}}") ==
        "settings: learning: map: \"priority\" must be an array of feature names");
  CHECK(error_of("{\"examples_off\": [1]}") ==
        "settings: learning: \"examples_off\" must be an array of example names");
  CHECK(error_of("{\"map\": true}") ==
        "settings: learning: \"map\" must be a scenario's object of \"priority\" and \"off\"");
  CHECK(error_of("{\"map\": {\"priority\": [\"in_goal\"]}}").isEmpty());
}

TEST_CASE("learning settings: the priority order, then the scenario's own") {
  const QStringList scenario = {"a", "b", "c", "d"};
  CHECK(ordered_features({}, scenario) == scenario);
  CHECK(ordered_features({{"c", "a"}, {}}, scenario) == QStringList{"c", "a", "b", "d"});
  // Names the scenario does not have, and repeats, are skipped.
  CHECK(ordered_features({{"z", "d", "d"}, {}}, scenario) == QStringList{"d", "a", "b", "c"});
}

TEST_CASE("learned styles: the entry and a name not yet taken") {
  LearnOutcome o;
  o.ok = true;
  o.algorithm = QStringLiteral("convex");
  o.scenario_features = {"a", "b", "c"};
  o.learned_features = {"a", "c"};
  o.weights = {0.6, 0.0, -0.8};
  o.distance = 1.5;
  o.iterations = 12;
  o.best_iteration = 9;
  o.certified = true;
  o.stop = QStringLiteral("certified");
  o.environments = {"map_crates"};
  o.examples = {"one", "two"};
  const ProjectItem item = style_entry(o, QStringLiteral("careful"), QStringLiteral("map"));
  CHECK(item.name == QStringLiteral("careful"));
  const QJsonObject j = item.json;
  CHECK(j.value("format").toString() == QStringLiteral("styleirl-style/1"));
  CHECK(j.value("scenario").toString() == QStringLiteral("map"));
  CHECK(j.value("weights").toArray() == QJsonArray{0.6, 0.0, -0.8});
  CHECK(j.value("features").toArray() == QJsonArray{"a", "b", "c"});
  CHECK(j.value("learned_features").toArray() == QJsonArray{"a", "c"});
  CHECK(j.value("certified").toBool());
  CHECK(j.value("trained_on").toArray() == QJsonArray{"map_crates"});
  CHECK(j.value("examples").toArray() == QJsonArray{"one", "two"});
  ProjectData d = new_project(QStringLiteral("/m"));
  CHECK(unique_style_name(d, QStringLiteral(" careful ")) == QStringLiteral("careful"));
  d.styles.push_back(item);
  CHECK(unique_style_name(d, QStringLiteral("careful")) == QStringLiteral("careful 2"));
  d.styles.push_back({QStringLiteral("careful 2"), {}});
  CHECK(unique_style_name(d, QStringLiteral("careful")) == QStringLiteral("careful 3"));
  CHECK(unique_style_name(d, QString()) == QStringLiteral("style"));
}
