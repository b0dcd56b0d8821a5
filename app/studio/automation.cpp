#include "app/studio/automation.h"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <vector>

#include <ctime>

#include <QApplication>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QImage>
#include <QTimer>

#include "app/studio/compare_controller.h"
#include "app/studio/compare_view.h"
#include "app/studio/main_window.h"
#include "app/studio/motion_controller.h"
#include "app/studio/playback.h"
#include "app/studio/preview_controller.h"
#include "app/studio/preview_dock.h"
#include "app/studio/viewport_widget.h"

namespace styleirl::studio {

namespace {

void fail(const QString& message) {
  std::fprintf(stderr, "styleirl-studio: %s\n", qPrintable(message));
  QCoreApplication::exit(1);
}

// Whether what the window should show plays: with a style to preview, its solved and baked
// take (an error of the preview's fails); without, the playback's take.
bool preview_ready(MainWindow& window, QString* error) {
  PreviewController* p = window.preview();
  if (window.preview_dock()->style_name().isEmpty()) return window.playback()->path() != nullptr;
  if (p->busy()) return false;
  if (!p->last_error().isEmpty()) *error = p->last_error();
  CompareController* c = window.compare();
  if (c->enabled() && !c->last_error().isEmpty()) *error = c->last_error();
  if (c->enabled() && !c->ready_for(p->current())) return false;
  return p->current() && window.playback()->path() == p->current()->path;
}

// Calls then() once the playback has a take, or fails after a minute.
void when_playing(MainWindow& window, std::function<void()> then) {
  auto timeout = std::make_shared<QTimer>();
  timeout->setSingleShot(true);
  QObject::connect(timeout.get(), &QTimer::timeout, &window, [&window] {
    fail(window.last_error().isEmpty()
             ? QApplication::translate("Automation", "no take to play after 120 s")
             : window.last_error());
  });
  timeout->start(120000);
  auto check = std::make_shared<std::function<void()>>();
  *check = [&window, then, timeout, check] {
    QString preview_error;
    const bool ready = preview_ready(window, &preview_error);
    if (!preview_error.isEmpty()) {
      timeout->stop();
      fail(preview_error);
      return;
    }
    if (ready) {
      timeout->stop();
      QTimer::singleShot(200, &window, then);  // let the docks settle first
      return;
    }
    if (!window.motion()->busy() && !window.last_error().isEmpty()) {
      timeout->stop();
      fail(window.last_error());
      return;
    }
    QTimer::singleShot(50, &window, *check);
  };
  (*check)();
}

// CPU seconds of the whole process (all threads, llvmpipe's included).
double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(p * static_cast<double>(v.size())));
  return v[k];
}

}  // namespace

void start_screenshot(MainWindow& window, const QString& path, double at) {
  when_playing(window, [&window, path, at] {
    window.playback()->pause();
    window.playback()->seek(at);
    window.viewport()->snap_camera();
    window.compare_view()->snap_cameras();
    const QImage image = window.grab().toImage();
    if (!image.save(path, "PNG")) {
      fail(QApplication::translate("Automation", "%1: the screenshot cannot be written").arg(path));
      return;
    }
    std::printf("%s\n", qPrintable(path));
    std::fflush(stdout);
    QCoreApplication::exit(0);
  });
}

namespace {

// Frame intervals in ms from consecutive timestamps (ns).
std::vector<double> intervals_ms(const std::vector<qint64>& t, size_t from) {
  std::vector<double> ms;
  for (size_t i = from + 1; i < t.size(); ++i)
    ms.push_back(static_cast<double>(t[i] - t[i - 1]) * 1e-6);
  return ms;
}

// Another style of the previewed one's scenario, for a solve while frames are drawn; empty
// when there is none.
QString other_style(MainWindow& window) {
  const QVector<ProjectItem>& styles = window.document()->data().styles;
  const QString current = window.preview_dock()->style_name();
  QString scenario;
  for (const ProjectItem& s : styles) {
    if (s.name == current) scenario = s.json.value(QLatin1String("scenario")).toString();
  }
  for (const ProjectItem& s : styles) {
    if (s.name != current && s.json.value(QLatin1String("scenario")).toString() == scenario) {
      return s.name;
    }
  }
  return {};
}

struct Bench {
  std::vector<qint64> times, solve_times;
  QElapsedTimer clock;
  double cpu_start = 0;
  QString line;  // the idle measurement's fields
  bool solving = false;
};

}  // namespace

// Draws frames continuously: `frames` with no worker running, then (when the project previews
// a style) while the worker re-solves the preview for another style of its scenario, warm on
// the cached MDP with the solver's threads capped as in any preview that plays.
void start_bench(MainWindow& window, int frames) {
  for (QDockWidget* d : window.findChildren<QDockWidget*>()) d->hide();
  window.viewport()->setFixedSize(1280, 720);
  window.adjustSize();
  when_playing(window, [&window, frames] {
    auto b = std::make_shared<Bench>();
    b->clock.start();
    constexpr int kWarmup = 10;
    ViewportWidget* v = window.viewport();
    auto finish = [&window, v, b] {
      v->set_continuous(false);
      QString solve = QStringLiteral("null");
      if (b->solve_times.size() > 2) {
        const std::vector<double> ms = intervals_ms(b->solve_times, 0);
        const double s = static_cast<double>(b->solve_times.back() - b->solve_times.front()) * 1e-9;
        solve = QString::number(static_cast<double>(ms.size()) / s, 'f', 1) +
                QStringLiteral(", \"solve_seconds\": %1, \"solver_threads\": %2")
                    .arg(window.preview()->current()->solve_seconds, 0, 'f', 2)
                    .arg(window.preview()->solver_threads());
      }
      std::printf("{%s, \"fps_during_solve\": %s}\n", qPrintable(b->line), qPrintable(solve));
      std::fflush(stdout);
      QObject::disconnect(v, &ViewportWidget::frame_drawn, &window, nullptr);
      QCoreApplication::exit(0);
    };
    QObject::connect(v, &ViewportWidget::frame_drawn, &window, [&window, b, frames, v, finish] {
      const qint64 now = b->clock.nsecsElapsed();
      if (b->solving) {
        b->solve_times.push_back(now);
        if (!window.preview()->busy()) finish();
        return;
      }
      b->times.push_back(now);
      if (static_cast<int>(b->times.size()) == kWarmup + 1) b->cpu_start = process_cpu_seconds();
      if (static_cast<int>(b->times.size()) < frames + kWarmup + 1) return;
      const std::vector<double> ms = intervals_ms(b->times, kWarmup);
      const double total_s = static_cast<double>(b->times.back() - b->times[kWarmup]) * 1e-9;
      const double cpu_ms =
          (process_cpu_seconds() - b->cpu_start) * 1e3 / static_cast<double>(ms.size());
      b->line = QStringLiteral(
                    "\"fps\": %1, \"frame_ms_p50\": %2, \"frame_ms_p95\": %3, "
                    "\"cpu_ms_per_frame\": %4, \"frames\": %5, \"width\": %6, "
                    "\"height\": %7, \"renderer\": \"%8\"")
                    .arg(static_cast<double>(ms.size()) / total_s, 0, 'f', 1)
                    .arg(percentile(ms, 0.5), 0, 'f', 2)
                    .arg(percentile(ms, 0.95), 0, 'f', 2)
                    .arg(cpu_ms, 0, 'f', 2)
                    .arg(ms.size())
                    .arg(v->width())
                    .arg(v->height())
                    .arg(v->gl_renderer());
      const QString style = other_style(window);
      if (style.isEmpty() || !window.preview_dock()->select_style(style)) return finish();
      b->solving = true;
    });
    v->set_continuous(true);
  });
}

}  // namespace styleirl::studio
