// Project files (`styleirl-project/1`): what is written reads back the same, keys the studio
// does not know survive, relative paths follow the file, and each kind of bad file is refused
// with a message naming what is wrong.

#include <catch2/catch.hpp>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QTemporaryDir>

#include "app/project/project_file.h"

using namespace styleirl::studio;

namespace {

ProjectData sample() {
  ProjectData d = new_project(QStringLiteral("/data/motions"));
  d.name = QStringLiteral("Sample");
  d.graph_threshold_m = 0.12;
  d.mirror_clips = true;
  QJsonObject env{{"name", "Map"}, {"scenario", "map"}, {"future_key", QJsonArray{1, 2, 3}}};
  d.environments.push_back({QStringLiteral("Map"), env});
  QJsonObject ex{{"name", "Take 1"}, {"environment", "Map"}, {"clips", QJsonArray{3, 4, 5}}};
  d.examples.push_back({QStringLiteral("Take 1"), ex});
  QJsonObject st{{"name", "Careful"}, {"scenario", "map"}, {"weights", QJsonArray{0.5, -1.25}}};
  d.styles.push_back({QStringLiteral("Careful"), st});
  d.settings.grid_cell_m = 0.25;
  d.settings.playback_speed = 1.5;
  d.settings.wander_seed = 42;
  d.settings.wander_clips = 9;
  d.settings.shadows = false;
  return d;
}

QString error_of(const char* json) {
  const ProjectRead r = parse_project(QByteArray(json), QStringLiteral("/base"));
  REQUIRE_FALSE(r.ok);
  return r.error;
}

}  // namespace

TEST_CASE("a project written and read back is the same, unknown keys included") {
  const ProjectData d = sample();
  const ProjectRead r = parse_project(project_json(d, QStringLiteral("/data/projects")),
                                      QStringLiteral("/data/projects"));
  REQUIRE(r.ok);
  CHECK(r.data == d);
  CHECK(r.data.environments[0].json.value("future_key").toArray().size() == 3);
}

TEST_CASE("the motion library is stored relative to the project's folder") {
  const QByteArray bytes = project_json(sample(), QStringLiteral("/data/projects"));
  CHECK(bytes.contains("\"path\": \"../motions\""));
  const ProjectRead moved = parse_project(bytes, QStringLiteral("/elsewhere/projects"));
  REQUIRE(moved.ok);
  CHECK(moved.data.motion_library == QStringLiteral("/elsewhere/motions"));
}

TEST_CASE("numbers are written in the C locale") {
  QLocale::setDefault(QLocale(QLocale::German));
  const QByteArray bytes = project_json(sample(), QStringLiteral("/data"));
  QLocale::setDefault(QLocale::c());
  CHECK(bytes.contains("1.5"));
  CHECK_FALSE(bytes.contains("1,5"));
}

TEST_CASE("defaults fill what a minimal project leaves out") {
  const ProjectRead r = parse_project(
      R"({"format": "styleirl-project/1", "motion_library": {"path": "m"}})", "/base");
  REQUIRE(r.ok);
  CHECK(r.data.motion_library == QStringLiteral("/base/m"));
  CHECK(r.data.settings == ProjectSettings{});
  CHECK(r.data.environments.isEmpty());
}

TEST_CASE("bad project files are refused, each with its reason") {
  CHECK(error_of("{\"format\": ").contains("not valid JSON"));
  CHECK(error_of("[1, 2]").contains("top level"));
  CHECK(error_of("{}").contains("no \"format\""));
  CHECK(error_of(R"({"format": "styleirl-mdp/1"})").contains("styleirl-mdp/1"));
  CHECK(error_of(R"({"format": "styleirl-project/2", "motion_library": {"path": "m"}})")
            .contains("newer"));
  CHECK(error_of(R"({"format": "styleirl-project/1"})").contains("motion_library"));
  CHECK(error_of(R"({"format": "styleirl-project/1", "motion_library": {"path": ""}})")
            .contains("empty"));
  const char* head = R"({"format": "styleirl-project/1", "motion_library": {"path": "m"}, )";
  auto with = [&](const char* tail) { return error_of((std::string(head) + tail).c_str()); };
  CHECK(with(R"("environments": {}})").contains("\"environments\" must be an array"));
  CHECK(with(R"("environments": [3]})").contains("environments[0] must be an object"));
  CHECK(with(R"("styles": [{"scenario": "map"}]})").contains("styles[0]: \"name\""));
  CHECK(with(R"("examples": [{"name": "  "}]})").contains("empty"));
  CHECK(with(R"("styles": [{"name": "a"}, {"name": "a"}]})").contains("second entry"));
  CHECK(with(R"("settings": {"grid_cell_m": 0}})").contains("grid_cell_m"));
  CHECK(with(R"("settings": {"playback_speed": "fast"}})").contains("playback_speed"));
  CHECK(with(R"("settings": {"wander_clips": 2.5}})").contains("whole numbers"));
  CHECK(with(R"("settings": {"shadows": 1}})").contains("true or false"));
}

TEST_CASE(
    "files: a missing file is named, a save writes the whole file, a failed one changes nothing") {
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("p.styleirl"));
  ProjectRead missing = read_project(path);
  REQUIRE_FALSE(missing.ok);
  CHECK(missing.error.contains(path));

  QString error;
  REQUIRE(write_project(sample(), path, &error));
  const ProjectRead back = read_project(path);
  REQUIRE(back.ok);
  CHECK(back.data.styles == sample().styles);

  // A folder in the way of the save: refused, with the path in the message.
  const QString blocked = dir.filePath(QStringLiteral("notadir/p.styleirl"));
  QFile blocker(dir.filePath(QStringLiteral("notadir")));
  REQUIRE(blocker.open(QIODevice::WriteOnly));
  blocker.close();
  CHECK_FALSE(write_project(sample(), blocked, &error));
  CHECK(error.contains(QStringLiteral("notadir")));
  CHECK(QDir(dir.path()).entryList(QDir::Files).size() == 2);  // p.styleirl and notadir
}
