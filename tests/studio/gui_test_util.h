#pragma once
// What the studio's window tests share: a shown window on the demo project, the colour count
// that tells the character's pixels from the rest, and the test main, which points the
// preferences (QSettings) at a temporary folder before QApplication exists.

#include <memory>
#include <vector>

#include <Eigen/Core>
#include <QApplication>
#include <QFile>
#include <QImage>
#include <QTemporaryDir>
#include <QTest>

#include "app/studio/main_window.h"
#include "app/studio/playback.h"
#include "app/studio/preview_controller.h"
#include "app/studio/studio_app.h"

namespace styleirl::studio::testing {

// Pixels near a limb colour, however it is shaded: the hue's channel order is kept.
struct ColourCount {
  int left = 0, right = 0;
};

inline ColourCount count_limb_colours(const QImage& image) {
  ColourCount n;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const QColor c = image.pixelColor(x, y);
      if (c.blue() > c.red() + 60 && c.blue() > c.green() + 20) ++n.left;
      if (c.red() > c.blue() + 80 && c.green() > c.blue() + 40) ++n.right;
    }
  }
  return n;
}

inline double pose_distance(const std::vector<Eigen::Vector3d>& a,
                            const std::vector<Eigen::Vector3d>& b) {
  double d = 0;
  for (size_t i = 0; i < a.size(); ++i) d = std::max(d, (a[i] - b[i]).norm());
  return d;
}

// A shown window, without prompts, with the demo playing; null (and a test failure) when not.
inline std::unique_ptr<MainWindow> demo_window() {
  auto w = std::make_unique<MainWindow>();
  w->set_interactive(false);
  w->resize(1500, 920);
  w->show();
  if (!QTest::qWaitForWindowExposed(w.get()) || !w->open_demo()) return nullptr;
  // The demo previews a style: its MDP is built and solved first (seconds on a busy machine).
  if (!QTest::qWaitFor([&] { return w->playback()->path() != nullptr; }, 90000)) return nullptr;
  return w;
}

// A shown, active window, without prompts, on the project at path, its first preview solved;
// null when any of that fails.
inline std::unique_ptr<MainWindow> project_window(const QString& path) {
  auto w = std::make_unique<MainWindow>();
  w->set_interactive(false);
  w->resize(1500, 920);
  w->show();
  if (!QTest::qWaitForWindowExposed(w.get())) return nullptr;
  w->activateWindow();
  if (!QTest::qWaitForWindowActive(w.get()) || !w->open_project(path)) return nullptr;
  MainWindow* m = w.get();
  if (!QTest::qWaitFor([m] { return m->preview()->current() && !m->preview()->busy(); }, 90000)) {
    return nullptr;
  }
  return w;
}

inline QString write_file(const QTemporaryDir& dir, const QString& name, const QByteArray& bytes) {
  QFile f(dir.filePath(name));
  if (!f.open(QIODevice::WriteOnly)) return {};
  f.write(bytes);
  return f.fileName();
}

template <typename Test>
int run_gui_test(int argc, char** argv) {
  QTemporaryDir settings_dir;
  qputenv("XDG_CONFIG_HOME", settings_dir.filePath(QStringLiteral("config")).toUtf8());
  qputenv("XDG_DATA_HOME", settings_dir.filePath(QStringLiteral("data")).toUtf8());
  set_default_gl_format();
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("StyleIRL-tests"));
  Test test;
  return QTest::qExec(&test, argc, argv);
}

}  // namespace styleirl::studio::testing
