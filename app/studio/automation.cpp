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

void start_bench(MainWindow& window, int frames) {
  for (QDockWidget* d : window.findChildren<QDockWidget*>()) d->hide();
  window.viewport()->setFixedSize(1280, 720);
  window.adjustSize();
  when_playing(window, [&window, frames] {
    auto times = std::make_shared<std::vector<qint64>>();
    auto clock = std::make_shared<QElapsedTimer>();
    clock->start();
    auto cpu_start = std::make_shared<double>(0);
    constexpr int kWarmup = 10;
    ViewportWidget* v = window.viewport();
    QObject::connect(
        v, &ViewportWidget::frame_drawn, &window, [&window, v, times, clock, frames, cpu_start] {
          times->push_back(clock->nsecsElapsed());
          if (static_cast<int>(times->size()) == kWarmup + 1) *cpu_start = process_cpu_seconds();
          if (static_cast<int>(times->size()) < frames + kWarmup + 1) return;
          v->set_continuous(false);
          std::vector<double> ms;
          for (size_t i = kWarmup + 1; i < times->size(); ++i) {
            ms.push_back(static_cast<double>((*times)[i] - (*times)[i - 1]) * 1e-6);
          }
          const double total_s = static_cast<double>(times->back() - (*times)[kWarmup]) * 1e-9;
          const double cpu_ms =
              (process_cpu_seconds() - *cpu_start) * 1e3 / static_cast<double>(ms.size());
          std::printf(
              "{\"fps\": %.1f, \"frame_ms_p50\": %.2f, \"frame_ms_p95\": %.2f, "
              "\"cpu_ms_per_frame\": %.2f, \"frames\": %d, \"width\": %d, \"height\": %d, "
              "\"renderer\": \"%s\"}\n",
              static_cast<double>(ms.size()) / total_s, percentile(ms, 0.5), percentile(ms, 0.95),
              cpu_ms, static_cast<int>(ms.size()), v->width(), v->height(),
              qPrintable(v->gl_renderer()));
          std::fflush(stdout);
          QObject::disconnect(v, &ViewportWidget::frame_drawn, &window, nullptr);
          QCoreApplication::exit(0);
        });
    v->set_continuous(true);
  });
}

}  // namespace styleirl::studio
