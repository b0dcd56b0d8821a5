// The studio's motion import goes through a helper process (app/studio/helper_import.h): a real
// motion-capture file comes in through the styleirl program, the same take bit for bit as an
// import in this process, with progress on the way; an importer that crashes, hangs or meets a
// bad file gives one message naming the file, and the project stays as it was.
// Under Xvfb; preferences go to a temporary folder.

#include <QDir>
#include <QFile>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include "app/project/project_file.h"
#include "app/studio/main_window.h"
#include "app/studio/motion_controller.h"
#include "app/studio/project_document.h"
#include "app/studio/studio_log.h"
#include "app/studio/studio_paths.h"
#include "core/motion/graph/motion_library.h"
#include "tests/studio/gui_test_util.h"

using namespace styleirl;
using namespace styleirl::studio;
using namespace styleirl::studio::testing;

namespace {

const QString kMocap = QStringLiteral(STYLEIRL_MOCAP_DIR);

import_helper::HelperOptions shell(const QString& script, double timeout_s = 60) {
  import_helper::HelperOptions o;
  o.command = {"/bin/sh", "-c", script.toStdString(), "sh"};
  o.timeout_s = timeout_s;
  return o;
}

}  // namespace

class StudioImportTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<MainWindow> window_;
  QTemporaryDir dir_;

  // A project whose motion library is `motion`, saved, and its bytes on disk.
  QString project_on(const QString& motion, const QString& name, QByteArray* bytes) {
    ProjectData d = new_project(motion);
    d.name = name;
    const QString path = dir_.filePath(name + QStringLiteral(".styleirl"));
    QString error;
    if (!write_project(d, path, &error)) return {};
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return {};
    *bytes = f.readAll();
    return path;
  }

  // Opens path in a new window whose importer is `importer`; waits until the load is done.
  bool open_with(const QString& path, const import_helper::HelperOptions& importer) {
    window_ = std::make_unique<MainWindow>();
    window_->set_interactive(false);
    window_->show();
    if (!QTest::qWaitForWindowExposed(window_.get())) return false;
    window_->motion()->set_importer(importer);
    if (!window_->open_project(path)) return false;
    return QTest::qWaitFor([&] { return !window_->motion()->busy(); }, 120000);
  }

  // The load failed with one warning holding every part, and the project is as it was.
  void check_one_message(const QString& path, const QByteArray& bytes, const QStringList& parts) {
    QVERIFY(!window_->motion()->motion());
    QCOMPARE(window_->log()->num_warnings(), 1);
    const QString shown = window_->statusBar()->currentMessage();
    for (const QString& p : parts) QVERIFY2(shown.contains(p), qPrintable(shown));
    QVERIFY(!shown.contains(QLatin1Char('\n')));
    QVERIFY(!window_->isWindowModified());
    QCOMPARE(window_->document()->undo_stack()->count(), 0);
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), bytes);
    QVERIFY(window_->isVisible());  // the studio goes on
  }

 private slots:
  void cleanup() { window_.reset(); }

  void realMotionComesThroughTheHelper() {
    const QString file = QDir::cleanPath(kMocap + QStringLiteral("/cmu_daz/16_36.bvh"));
    if (!QFile::exists(file))
      QSKIP("SKIPPED: the real motion-capture data is not at " STYLEIRL_MOCAP_DIR);
    QByteArray bytes;
    const QString path = project_on(file, QStringLiteral("mocap"), &bytes);
    QVERIFY(!path.isEmpty());
    // The real importer, behind a shell that notes each run: the import ran in a child.
    const QString runs = dir_.filePath(QStringLiteral("runs.txt"));
    const QString cli = QStringLiteral(STYLEIRL_CLI_PATH);
    window_ = std::make_unique<MainWindow>();
    window_->set_interactive(false);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QSignalSpy progress(window_->motion(), &MotionController::import_progress);
    window_->motion()->set_importer(
        shell(QStringLiteral("echo \"$2\" >> '%1'; exec '%2' \"$@\"").arg(runs, cli)));
    QVERIFY(window_->open_project(path));
    QTRY_VERIFY_WITH_TIMEOUT(!window_->motion()->busy(), 120000);
    const LoadedMotionPtr m = window_->motion()->motion();
    QVERIFY2(m, qPrintable(window_->statusBar()->currentMessage()));
    QFile noted(runs);
    QVERIFY(noted.open(QIODevice::ReadOnly));
    QCOMPARE(noted.readAll().trimmed(),
             QByteArray("import"));  // one child, running `motion import`
    QCOMPARE(progress.count(), 1);
    QCOMPARE(progress.at(0).at(0).toInt(), 0);
    QCOMPARE(progress.at(0).at(1).toInt(), 1);
    QCOMPARE(progress.at(0).at(2).toString(), file);
    // The same take as an import in this process, bit for bit, and the same clips.
    Result<Motion> direct = load_motion(file.toStdString());
    QVERIFY(direct.ok());
    QCOMPARE(m->library.motions.size(), size_t{1});
    const Motion& got = m->library.motions[0];
    QVERIFY(got.source == file.toStdString());
    QCOMPARE(got.num_frames, direct->num_frames);
    QVERIFY(got.skeleton.names == direct->skeleton.names);
    QVERIFY(got.rotations == direct->rotations);
    QVERIFY(got.root_translations == direct->root_translations);
    LibraryOptions options;
    const MotionLibrary lib = build_library({file.toStdString()}, options);
    QCOMPARE(m->num_clips(), static_cast<int>(lib.clips.size()));
    QVERIFY(m->num_clips() > 1);
    QVERIFY(!window_->isWindowModified());
  }

  void aCrashingImporterGivesOneMessage() {
    const QString file = QDir(starter_motions_path()).filePath(QStringLiteral("walk.bvh"));
    QByteArray bytes;
    const QString path = project_on(file, QStringLiteral("crash"), &bytes);
    QVERIFY(open_with(path, shell(QStringLiteral("kill -SEGV $$"))));
    check_one_message(path, bytes,
                      {file, QStringLiteral("the importer crashed (Segmentation fault); the file "
                                            "is probably malformed")});
  }

  void aHangingImporterIsStopped() {
    const QString file = QDir(starter_motions_path()).filePath(QStringLiteral("walk.bvh"));
    QByteArray bytes;
    const QString path = project_on(file, QStringLiteral("hang"), &bytes);
    QVERIFY(open_with(path, shell(QStringLiteral("sleep 30"), 0.5)));
    check_one_message(
        path, bytes, {file, QStringLiteral("the importer took longer than 0.5 s and was stopped")});
  }

  void aBadFileIsNamed() {
    const QString file = write_file(dir_, QStringLiteral("model.fbx"), "v 0 0 0\n");
    QByteArray bytes;
    const QString path = project_on(file, QStringLiteral("bad"), &bytes);
    import_helper::HelperOptions real;
    real.command = {STYLEIRL_CLI_PATH};
    QVERIFY(open_with(path, real));
    check_one_message(path, bytes,
                      {file, QStringLiteral("by its content this is not BVH, FBX, glTF or GLB")});
  }

  void aMissingImporterIsNamed() {
    const QString file = QDir(starter_motions_path()).filePath(QStringLiteral("walk.bvh"));
    QByteArray bytes;
    const QString path = project_on(file, QStringLiteral("missing"), &bytes);
    import_helper::HelperOptions none;
    none.command = {dir_.filePath(QStringLiteral("no-such-styleirl")).toStdString()};
    QVERIFY(open_with(path, none));
    check_one_message(
        path, bytes,
        {QStringLiteral("no-such-styleirl is missing"), QStringLiteral("STYLEIRL_CLI")});
  }
};

int main(int argc, char** argv) { return run_gui_test<StudioImportTest>(argc, argv); }

#include "studio_import_test.moc"
