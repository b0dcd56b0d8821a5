// Trimming and splitting examples in the Examples dock, under Xvfb, driven by Qt Test's mouse
// and key events as a designer would: pick an example in the list, type the clips to keep or
// where to cut, press Trim or Split; each edit is one undo step that brings the example back
// exactly, and every piece replays in its environment's MDP. An example of an environment that
// is not built waits for its MDP (built on the preview's worker) and is then edited.

#include <QJsonArray>
#include <QListWidget>
#include <QPushButton>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include "app/project/project_file.h"
#include "app/studio/example_edit_panel.h"
#include "app/studio/example_items.h"
#include "app/studio/examples_dock.h"
#include "app/studio/preview_controller.h"
#include "app/studio/preview_dock.h"
#include "tests/studio/gui_test_util.h"
#include "tests/studio/learn_test_util.h"

using namespace styleirl;
using namespace styleirl::studio;
using namespace styleirl::studio::testing;

namespace {

QStringList clips_of(const ProjectItem& item) {
  QStringList out;
  for (const QJsonValue& c : item.json.value(QLatin1String("clips")).toArray()) {
    out << c.toString();
  }
  return out;
}

// Types value into a spin box as a user would: select what is there, type, press Enter.
void type_into(QSpinBox* box, int value) {
  box->setFocus();
  QTest::keyClick(box, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(box, QString::number(value));
  QTest::keyClick(box, Qt::Key_Return);
}

}  // namespace

class ExampleEditTest : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  std::unique_ptr<MainWindow> window_;

  // The small map and a copy of it under another name, two scripted examples in the first and
  // one ("elsewhere") in the second, and the demo's normal style to preview.
  MainWindow* open() {
    qputenv("STYLEIRL_RECOVERY_DIR", dir_.filePath(QStringLiteral("recovery")).toUtf8());
    Result<std::shared_ptr<const ScenarioMdp>> m =
        build_scenario(styleirl::testing::small_map(), styleirl::testing::starter_clips());
    if (!m) return nullptr;
    ProjectData d = new_project(QString::fromStdString(assets_dir() + "/motions"));
    d.environments.push_back(environment_item(styleirl::testing::small_map()));
    Environment other = styleirl::testing::small_map();
    other.name = "small_map_b";
    d.environments.push_back(environment_item(other));
    const std::vector<ScenarioExample> examples = scripted_examples(**m, 2);
    for (const ScenarioExample& e : examples)
      d.examples.push_back(styleirl::studio::example_item(e));
    ScenarioExample elsewhere = examples.back();
    elsewhere.name = "elsewhere";
    elsewhere.environment = "small_map_b";
    d.examples.push_back(styleirl::studio::example_item(elsewhere));
    const ProjectRead demo =
        read_project(QString::fromStdString(assets_dir() + "/projects/demo.styleirl"));
    if (!demo.ok) return nullptr;
    for (const ProjectItem& s : demo.data.styles) {
      if (s.name == QLatin1String("normal")) d.styles.push_back(s);
    }
    const QString path = dir_.filePath(QStringLiteral("edit.styleirl"));
    QString error;
    if (!write_project(d, path, &error)) return nullptr;
    window_ = project_window(path);
    return window_.get();
  }

  // Clicks the examples list's row.
  void click_example(MainWindow& w, int row) {
    auto* list = w.findChild<ExamplesDock*>()->findChild<QListWidget*>();
    QVERIFY(list);
    list->scrollToItem(list->item(row));
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {},
                      list->visualItemRect(list->item(row)).center());
    QCOMPARE(w.example_panel()->row(), row);
  }

  // The example replays in the previewed MDP, and its clips are these.
  void check_replays(MainWindow& w, int row, const QStringList& clips) {
    const ProjectItem& item = w.document()->data().examples[row];
    QCOMPARE(clips_of(item), clips);
    QString error;
    const std::optional<ScenarioExample> ex = item_example(item, &error);
    QVERIFY2(ex.has_value(), qPrintable(error));
    Result<Trajectory> t = encode_example(*w.preview()->current()->mdp, *ex);
    QVERIFY2(t.ok(), t.ok() ? "" : t.error().c_str());
    QVERIFY(t->steps.size() >= static_cast<size_t>(clips.size()));
  }

 private slots:
  void cleanup() { window_.reset(); }

  void trimAndSplitThroughTheDock() {
    MainWindow* w = open();
    QVERIFY(w);
    ExampleEditPanel* panel = w->example_panel();
    QVERIFY(!panel->trim_button()->isEnabled());  // nothing selected
    click_example(*w, 0);
    const ProjectItem original = w->document()->data().examples[0];
    const QStringList clips = clips_of(original);
    QVERIFY(clips.size() >= 8);
    QVERIFY(panel->trim_button()->isEnabled());
    QCOMPARE(panel->last_box()->value(), static_cast<int>(clips.size()));
    QUndoStack* undo = w->document()->undo_stack();
    const int commands = undo->count();

    // Keep clips 3 to 7: two dropped at the start, the rest at the end.
    type_into(panel->first_box(), 3);
    type_into(panel->last_box(), 7);
    QTest::mouseClick(panel->trim_button(), Qt::LeftButton);
    QCOMPARE(undo->count(), commands + 1);
    QCOMPARE(w->document()->data().examples.size(), 3);
    check_replays(*w, 0, clips.mid(2, 5));
    QCOMPARE(w->document()->data().examples[0].name, original.name);
    // A piece that starts mid-way starts in the pose of the state it starts in.
    QVERIFY(w->document()->data().examples[0].json.value(QLatin1String("start")) !=
            original.json.value(QLatin1String("start")));
    QVERIFY(panel->status_text().startsWith(QStringLiteral("Trim example")));
    // Ctrl+Z brings it back exactly; Ctrl+Shift+Z trims it again.
    QTest::keyClick(w, Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(w->document()->data().examples[0].json, original.json);
    QTest::keyClick(w, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    check_replays(*w, 0, clips.mid(2, 5));
    undo->undo();
    QCOMPARE(w->document()->data().examples[0].json, original.json);

    // Split after clip 4: "normal 0" the first four clips, "normal 0 2" the rest.
    click_example(*w, 0);
    type_into(panel->split_box(), 4);
    QTest::mouseClick(panel->split_button(), Qt::LeftButton);
    QCOMPARE(w->document()->data().examples.size(), 4);
    QCOMPARE(w->document()->data().examples[0].name, original.name);
    QCOMPARE(w->document()->data().examples[1].name, original.name + QStringLiteral(" 2"));
    check_replays(*w, 0, clips.mid(0, 4));
    check_replays(*w, 1, clips.mid(4));
    QTest::keyClick(w, Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(w->document()->data().examples.size(), 3);
    QCOMPARE(w->document()->data().examples[0].json, original.json);

    // Impossible ranges are named and push nothing.
    click_example(*w, 0);
    const int before = undo->count();
    type_into(panel->first_box(), 6);
    type_into(panel->last_box(), 2);
    QTest::mouseClick(panel->trim_button(), Qt::LeftButton);
    QVERIFY(panel->status_text().contains(QStringLiteral("after 'to'")));
    type_into(panel->first_box(), 1);
    type_into(panel->last_box(), static_cast<int>(clips.size()));
    QTest::mouseClick(panel->trim_button(), Qt::LeftButton);
    QVERIFY(panel->status_text().contains(QStringLiteral("nothing to trim")));
    QCOMPARE(undo->count(), before);
  }

  void anExampleOfAnotherEnvironmentWaitsForItsMdp() {
    MainWindow* w = open();
    QVERIFY(w);
    QCOMPARE(w->preview()->current()->environment, QStringLiteral("small_map"));
    click_example(*w, 2);
    const ProjectItem original = w->document()->data().examples[2];
    QCOMPARE(original.name, QStringLiteral("elsewhere"));
    const QStringList clips = clips_of(original);
    ExampleEditPanel* panel = w->example_panel();
    type_into(panel->first_box(), 2);
    type_into(panel->last_box(), 5);
    QTest::mouseClick(panel->trim_button(), Qt::LeftButton);
    // Its environment is shown (and built on the preview's worker); then the edit is made.
    QVERIFY(panel->waiting());
    QVERIFY(panel->status_text().contains(QStringLiteral("small_map_b")));
    QCOMPARE(clips_of(w->document()->data().examples[2]), clips);
    QTRY_VERIFY_WITH_TIMEOUT(!panel->waiting(), 90000);
    QCOMPARE(w->preview()->current()->environment, QStringLiteral("small_map_b"));
    check_replays(*w, 2, clips.mid(1, 4));
    w->document()->undo_stack()->undo();
    QCOMPARE(w->document()->data().examples[2].json, original.json);
  }
};

int main(int argc, char** argv) { return run_gui_test<ExampleEditTest>(argc, argv); }

#include "example_edit_test.moc"
