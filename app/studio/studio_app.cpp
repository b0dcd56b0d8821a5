#include "app/studio/studio_app.h"

#include <cstdio>

#include <QAction>
#include <QApplication>
#include <QFileInfo>
#include <QSurfaceFormat>
#include <QTimer>

#include "app/studio/automation.h"
#include "app/studio/compare_dock.h"
#include "app/studio/demo_project.h"
#include "app/studio/drive_controller.h"
#include "app/studio/main_window.h"
#include "app/studio/preview_dock.h"
#include "app/studio/studio_options.h"

namespace styleirl::studio {

void set_default_gl_format() {
  QSurfaceFormat format;
  format.setVersion(3, 3);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(8);
  format.setSamples(0);
  format.setSwapInterval(0);
  QSurfaceFormat::setDefaultFormat(format);
}

namespace {

// The named project, else the last one that still exists, else the demo (as a copy). A named
// project that cannot be opened leaves the demo open behind the message; automated runs fail.
bool open_first_project(MainWindow& window, const StudioOptions& o, bool automated) {
  if (!o.project.empty()) {
    if (window.open_project(QString::fromStdString(o.project))) return true;
    if (automated) return false;
    window.open_demo();
    return true;
  }
  const QStringList recent = recent_projects();
  if (!recent.isEmpty() && QFileInfo::exists(recent.front()) &&
      window.open_project(recent.front())) {
    return true;
  }
  return window.open_demo();
}

}  // namespace

int run_studio(int argc, char** argv) {
  ParsedOptions parsed = parse_studio_options(argc, argv);
  if (!parsed.options) {
    std::fprintf(stderr, "styleirl-studio: %s\n%s\n", parsed.error.c_str(), studio_usage());
    return 2;
  }
  StudioOptions o = *parsed.options;
  if (o.help) {
    std::printf("%s\n", studio_usage());
    return 0;
  }
  if (!o.write_demo.empty()) {
    QString error;
    if (!write_demo_project(QString::fromStdString(o.write_demo), &error)) {
      std::fprintf(stderr, "styleirl-studio: %s\n", qPrintable(error));
      return 1;
    }
    std::printf("%s\n", o.write_demo.c_str());
    return 0;
  }
  set_default_gl_format();
  std::vector<char*> qt_argv;
  for (std::string& a : o.qt_args) qt_argv.push_back(a.data());
  int qt_argc = static_cast<int>(qt_argv.size());
  qt_argv.push_back(nullptr);
  QApplication app(qt_argc, qt_argv.data());
  QApplication::setOrganizationName(QStringLiteral("StyleIRL"));
  QApplication::setApplicationName(QStringLiteral("StyleIRL Studio"));
  QApplication::setApplicationVersion(QStringLiteral("0.1.0"));

  MainWindow window;
  const bool automated = !o.screenshot.empty() || o.bench_frames > 0;
  if (!o.input_script.empty()) {
    Result<ScriptSource> script = ScriptSource::load(o.input_script);
    if (!script) {
      std::fprintf(stderr, "styleirl-studio: %s\n", script.error().c_str());
      return 2;
    }
    window.drive()->set_script(std::make_unique<ScriptSource>(std::move(*script)));
  }
  window.set_interactive(!automated);
  if (!o.project.empty() && !QFileInfo::exists(QString::fromStdString(o.project)) && automated) {
    std::fprintf(stderr, "styleirl-studio: %s: no such project file\n", o.project.c_str());
    return 2;
  }
  if (!open_first_project(window, o, automated)) {
    std::fprintf(stderr, "styleirl-studio: %s\n", qPrintable(window.last_error()));
    return 1;
  }
  if (!o.environment.empty() && !window.select_environment(QString::fromStdString(o.environment))) {
    QStringList names;
    for (const ProjectItem& e : window.document()->data().environments) names << e.name;
    std::fprintf(stderr, "styleirl-studio: %s has no environment called \"%s\" (it has: %s)\n",
                 qPrintable(window.document()->display_name()), o.environment.c_str(),
                 qPrintable(names.join(QStringLiteral(", "))));
    return 2;
  }
  if (!o.preview_style.empty() &&
      !window.preview_dock()->select_style(QString::fromStdString(o.preview_style))) {
    QStringList names;
    for (const ProjectItem& e : window.document()->data().styles) names << e.name;
    std::fprintf(stderr, "styleirl-studio: %s has no style called \"%s\" (it has: %s)\n",
                 qPrintable(window.document()->display_name()), o.preview_style.c_str(),
                 qPrintable(names.join(QStringLiteral(", "))));
    return 2;
  }
  if (!o.compare_style.empty() &&
      !window.compare_dock()->select_b(QString::fromStdString(o.compare_style))) {
    QStringList names;
    for (const ProjectItem& e : window.document()->data().styles) names << e.name;
    std::fprintf(stderr, "styleirl-studio: %s has no style called \"%s\" (it has: %s)\n",
                 qPrintable(window.document()->display_name()), o.compare_style.c_str(),
                 qPrintable(names.join(QStringLiteral(", "))));
    return 2;
  }
  if (!o.compare_style.empty()) window.compare_dock()->toggle_action()->setChecked(true);
  window.show();
  window.drive()->start_input();
  if (o.recover || !automated) {
    QTimer::singleShot(0, &window, [&window, ask = !o.recover] { window.drive()->recover(ask); });
  }
  if (!o.screenshot.empty()) {
    start_screenshot(window, QString::fromStdString(o.screenshot), o.at_seconds);
  } else if (o.bench_frames > 0) {
    start_bench(window, o.bench_frames);
  }
  return app.exec();
}

}  // namespace styleirl::studio
