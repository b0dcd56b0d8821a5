// File > Export's worker (app/studio/export_menu.h) on a project the test writes: an export runs
// off the UI thread (the menu is busy while the event loop goes on), its result comes back
// queued, the file it wrote reads back, a second export is refused while one runs, and a bad
// request ends in a message naming it.

#include <QSignalSpy>
#include <QTest>

#include "app/project/project_file.h"
#include "app/studio/export_menu.h"
#include "core/export/controller_file.h"
#include "core/export/style_weights.h"
#include "tests/cli/project_fixture.h"

using namespace styleirl;
using namespace styleirl::studio;

class ExportMenuTest : public QObject {
  Q_OBJECT

  ProjectData project(const testing::TempDir& dir) {
    const std::string path = testing::write_project(dir, testing::project_json());
    ProjectRead read = read_project(QString::fromStdString(path));
    if (!read.ok) qWarning() << read.error;
    return read.data;
  }

 private slots:
  void exportsAControllerOffTheUiThread() {
    testing::TempDir dir;
    const ProjectData data = project(dir);
    StudioLog log;
    ExportMenu menu(
        nullptr, [&] { return data; }, &log);
    QSignalSpy done(&menu, &ExportMenu::finished);
    const QString file = QString::fromStdString(dir.file("goal.controller.json"));
    QVERIFY(menu.run(ExportMenu::Kind::controller, "goal", "small_map", file));
    QVERIFY(menu.busy());  // run() returned before the work was done
    QVERIFY(!menu.run(ExportMenu::Kind::weights, "goal", "", file + ".w"));
    QVERIFY(done.wait(120000));
    QCOMPARE(done.count(), 1);
    QVERIFY2(done[0][0].toBool(), qPrintable(done[0][1].toString()));
    QVERIFY(!menu.busy());
    Result<Controller> c = load_controller(file.toStdString());
    QVERIFY2(c.ok(), c.ok() ? "" : c.error().c_str());
    QCOMPARE(c->style, std::string("goal"));
    QCOMPARE(c->environment.name, std::string("small_map"));
  }

  void exportsWeights() {
    testing::TempDir dir;
    const ProjectData data = project(dir);
    StudioLog log;
    ExportMenu menu(
        nullptr, [&] { return data; }, &log);
    QSignalSpy done(&menu, &ExportMenu::finished);
    const std::string file = dir.file("goal.weights.json");
    QVERIFY(menu.run(ExportMenu::Kind::weights, "goal", "", QString::fromStdString(file)));
    QVERIFY(done.wait(120000));
    QVERIFY2(done[0][0].toBool(), qPrintable(done[0][1].toString()));
    QVERIFY(parse_style_weights(testing::read_file(file), file).ok());
  }

  void aBadRequestIsNamed() {
    testing::TempDir dir;
    const ProjectData data = project(dir);
    StudioLog log;
    ExportMenu menu(
        nullptr, [&] { return data; }, &log);
    QSignalSpy done(&menu, &ExportMenu::finished);
    QVERIFY(menu.run(ExportMenu::Kind::motion, "glee", "small_map",
                     QString::fromStdString(dir.file("take.bvh"))));
    QVERIFY(done.wait(120000));
    QVERIFY(!done[0][0].toBool());
    QVERIFY2(done[0][1].toString().contains("no style called 'glee'"),
             qPrintable(done[0][1].toString()));
  }
};

QTEST_MAIN(ExportMenuTest)
#include "export_menu_test.moc"
