// Recordings without a window: a Recording driven by inputs in the real MDP of the drive
// fixture, its journal lines recovered into the same examples (navigation's pieces too), and
// the example edits (add, rename, trim, split, delete) as undo commands that replay.

#include <catch2/catch.hpp>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QUndoStack>

#include "app/project/project_file.h"
#include "app/studio/autosave.h"
#include "app/studio/drive_worker.h"
#include "app/studio/edit_examples.h"
#include "app/studio/example_items.h"
#include "app/studio/motion_worker.h"
#include "app/studio/project_document.h"
#include "app/studio/recording.h"
#include "app/studio/recording_log.h"

using namespace styleirl;
using namespace styleirl::studio;

namespace {

const LoadedMotionPtr& motion() {
  static const LoadedMotionPtr m =
      load_motion_library({QStringLiteral(STYLEIRL_SOURCE_DIR "/assets/motions")}).motion;
  return m;
}

ProjectItem fixture_environment(const QString& name) {
  QFile f(QStringLiteral(STYLEIRL_SOURCE_DIR "/tests/studio/drive/drive.styleirl"));
  REQUIRE(f.open(QIODevice::ReadOnly));
  const QJsonArray envs =
      QJsonDocument::fromJson(f.readAll()).object().value(QLatin1String("environments")).toArray();
  for (const QJsonValue& e : envs) {
    if (e.toObject().value(QLatin1String("name")).toString() == name) {
      return {name, e.toObject()};
    }
  }
  FAIL("no environment " << name.toStdString());
  return {};
}

ScenarioMdpPtr mdp_of(const QString& env) {
  REQUIRE(motion());
  std::shared_ptr<const ClipLibrary> lib;
  const ProjectItem item = fixture_environment(env);
  Result<ScenarioMdpPtr> m = build_drive_mdp(item.name, item.json, motion(), &lib);
  INFO((m.ok() ? "" : m.error()));
  REQUIRE(m.ok());
  return *m;
}

InputState stick(float x, float y) {
  InputState s;
  const float n = std::hypot(x, y);
  s.x = x / n;
  s.y = y / n;
  s.speed = 1;
  return s;
}

// Drives n steps with each input in turn for `each` steps.
Recording drive(const ScenarioMdpPtr& m, const std::vector<InputState>& inputs, int each) {
  Recording rec(m, m->mdp().start_states()[0]);
  for (const InputState& in : inputs) {
    for (int k = 0; k < each && !rec.finished(); ++k) rec.step(in, 0.6);
  }
  return rec;
}

std::vector<std::string> journal_of(const Recording& rec) {
  std::vector<std::string> lines;
  for (size_t k = 0; k < rec.steps().size(); ++k) {
    lines.push_back(journal_step(rec, rec.steps()[k], static_cast<int>(k)));
  }
  return lines;
}

}  // namespace

TEST_CASE("recording: a map recording's examples replay as its steps", "[studio][recording]") {
  const ScenarioMdpPtr m = mdp_of(QStringLiteral("Open map"));
  const Recording rec = drive(m, {stick(0, 1), stick(1, 1), stick(-1, 0)}, 4);
  REQUIRE(rec.steps().size() == 12);
  const std::vector<ScenarioExample> ex = rec.examples("Recording 1");
  REQUIRE(ex.size() == 1);  // a map holds no desired direction: one piece
  CHECK(ex[0].environment == "Open map");
  Result<Trajectory> t = encode_example(*m, ex[0]);
  REQUIRE(t.ok());
  t->steps.resize(12);
  CHECK(*t == rec.pieces()[0]);
  CHECK(rec.playback_trajectory() == rec.pieces()[0]);
}

TEST_CASE("recording: journal lines recover the same examples, a cut-off tail lost",
          "[studio][recording]") {
  for (const QString& env : {QStringLiteral("Open map"), QStringLiteral("Open ground")}) {
    INFO(env.toStdString());
    const ScenarioMdpPtr m = mdp_of(env);
    const Recording rec = drive(m, {stick(0, 1), stick(1, 0), stick(-1, -1)}, 4);
    const std::string header = journal_header(rec, "Recording 3", QStringLiteral("/p.styleirl"));
    std::vector<std::string> lines = journal_of(rec);
    Result<RecoveredRecording> r = recover_recording(header, lines);
    REQUIRE(r.ok());
    CHECK(r->name == "Recording 3");
    CHECK(r->project == QStringLiteral("/p.styleirl"));
    CHECK(r->steps == static_cast<int>(rec.steps().size()));
    CHECK(r->examples == rec.examples("Recording 3"));
    if (env == QStringLiteral("Open ground")) CHECK(r->examples.size() >= 2);  // pieces
    for (const ScenarioExample& e : r->examples) CHECK(encode_example(*m, e).ok());
    // A damaged last line ends the recovery there; what came before is kept.
    lines.back() = lines.back().substr(0, lines.back().size() / 2);
    Result<RecoveredRecording> cut = recover_recording(header, lines);
    REQUIRE(cut.ok());
    CHECK(cut->steps == static_cast<int>(rec.steps().size()) - 1);
  }
  CHECK_FALSE(recover_recording("{\"x\": 1}", {}).ok());
  CHECK_FALSE(recover_recording("not json", {}).ok());
}

TEST_CASE("recording: examples are added, renamed, trimmed, split and deleted with undo",
          "[studio][recording]") {
  const ScenarioMdpPtr m = mdp_of(QStringLiteral("Open map"));
  const Recording rec = drive(m, {stick(0, 1), stick(1, 1), stick(-1, 0)}, 4);
  ProjectDocument doc(new_project(QString()));
  doc.undo_stack()->push(new AddExamples(&doc, {example_item(rec.examples("Recording 1")[0])},
                                         QStringLiteral("Record")));
  REQUIRE(doc.data().examples.size() == 1);
  const ProjectItem original = doc.data().examples[0];
  QString error;

  QUndoCommand* rename = rename_example(&doc, 0, QStringLiteral("  around  "), &error);
  REQUIRE(rename);
  doc.undo_stack()->push(rename);
  CHECK(doc.data().examples[0].name == QStringLiteral("around"));
  CHECK(item_example(doc.data().examples[0])->name == "around");
  CHECK_FALSE(rename_example(&doc, 0, QStringLiteral(" "), &error));
  CHECK(error == QStringLiteral("an example needs a name"));
  CHECK_FALSE(rename_example(&doc, 3, QStringLiteral("x"), &error));

  // Trim to clips 3..8: the start moves to the state the third clip began in.
  QUndoCommand* trim = trim_example(&doc, 0, *m, 2, 8, &error);
  REQUIRE(trim);
  doc.undo_stack()->push(trim);
  std::optional<ScenarioExample> trimmed = item_example(doc.data().examples[0]);
  REQUIRE(trimmed);
  CHECK(trimmed->name == "around");
  const std::vector<std::string> all = rec.examples("x")[0].clips;
  CHECK(trimmed->clips == std::vector<std::string>(all.begin() + 2, all.begin() + 8));
  Result<Trajectory> t = encode_example(*m, *trimmed);
  REQUIRE(t.ok());
  CHECK(t->steps.front() == rec.pieces()[0].steps[2]);
  CHECK_FALSE(trim_example(&doc, 0, *m, 3, 3, &error));
  CHECK_FALSE(trim_example(&doc, 0, *m, 0, 7, &error));
  doc.undo_stack()->undo();
  CHECK(item_example(doc.data().examples[0])->clips == all);

  // Split into three: pieces that replay and together play the whole example.
  QUndoCommand* split = split_example(&doc, 0, *m, {4, 8}, &error);
  REQUIRE(split);
  doc.undo_stack()->push(split);
  REQUIRE(doc.data().examples.size() == 3);
  CHECK(doc.data().examples[1].name == QStringLiteral("around 2"));
  std::vector<std::string> joined;
  for (int k = 0; k < 3; ++k) {
    std::optional<ScenarioExample> e = item_example(doc.data().examples[k]);
    REQUIRE(e);
    Result<Trajectory> p = encode_example(*m, *e);
    REQUIRE(p.ok());
    CHECK(p->steps.front() == rec.pieces()[0].steps[static_cast<size_t>(4 * k)]);
    joined.insert(joined.end(), e->clips.begin(), e->clips.end());
  }
  CHECK(joined == all);
  CHECK_FALSE(split_example(&doc, 0, *m, {0}, &error));
  CHECK_FALSE(split_example(&doc, 0, *m, {3, 2}, &error));
  doc.undo_stack()->undo();
  REQUIRE(doc.data().examples.size() == 1);

  doc.undo_stack()->push(new DeleteExample(&doc, 0));
  CHECK(doc.data().examples.isEmpty());
  doc.undo_stack()->undo();
  doc.undo_stack()->undo();  // the rename
  CHECK(doc.data().examples[0] == original);
}

TEST_CASE("autosave: a modified project is copied to the recovery folder, never over its file",
          "[studio][recording]") {
  QTemporaryDir dir;
  const QString file = dir.filePath(QStringLiteral("p.styleirl"));
  ProjectDocument doc(new_project(QStringLiteral(STYLEIRL_SOURCE_DIR "/assets/motions")));
  QString error;
  REQUIRE(doc.save(file, &error));
  Autosave autosave(dir.filePath(QStringLiteral("recovery")));
  autosave.set_document(&doc);
  CHECK_FALSE(autosave.save_now());  // nothing unsaved
  const QString copy = autosave.copy_path(doc);
  CHECK(copy.startsWith(dir.filePath(QStringLiteral("recovery/autosave-p-"))));
  CHECK_FALSE(QFile::exists(copy));

  ScenarioExample ex;
  ex.name = "e";
  ex.environment = "Open map";
  ex.start.clip = "stand_idle:0";
  ex.clips = {"walk_start:0"};
  doc.undo_stack()->push(new AddExamples(&doc, {example_item(ex)}, QStringLiteral("Record")));
  QFile before(file);
  REQUIRE(before.open(QIODevice::ReadOnly));
  const QByteArray on_disk = before.readAll();
  REQUIRE(autosave.save_now());
  ProjectRead read = read_project(copy);
  REQUIRE(read.ok);
  CHECK(read.data.examples == doc.data().examples);
  CHECK(read.data.motion_library == doc.data().motion_library);
  QFile after(file);
  REQUIRE(after.open(QIODevice::ReadOnly));
  CHECK(after.readAll() == on_disk);  // the designer's file is untouched

  REQUIRE(doc.save(file, &error));  // saved: the copy goes
  CHECK_FALSE(QFile::exists(copy));

  // A folder that cannot be made is reported once, and nothing is lost.
  QFile blocker(dir.filePath(QStringLiteral("blocked")));
  REQUIRE(blocker.open(QIODevice::WriteOnly));
  blocker.close();
  Autosave bad(dir.filePath(QStringLiteral("blocked/recovery")));
  int failed = 0;
  QObject::connect(&bad, &Autosave::failed, [&failed] { ++failed; });
  bad.set_document(&doc);
  doc.undo_stack()->undo();
  CHECK_FALSE(bad.save_now());
  CHECK_FALSE(bad.save_now());
  CHECK(failed == 1);
}
