#pragma once
// The studio run by its command line instead of a person: --screenshot and --bench-frames
// (studio_options.h). Each waits for the preview's take (at most a minute), does its work and
// ends the event loop with the process's exit status: 0 done, 1 failed (with one message on
// stderr naming why).

#include <QString>

namespace styleirl::studio {

class MainWindow;

// Writes the main window at `at` seconds into the preview to path (PNG).
void start_screenshot(MainWindow& window, const QString& path, double at);
// Draws frames in a 1280x720 viewport and prints {"fps", "frame_ms_p50", "frame_ms_p95", ...}.
void start_bench(MainWindow& window, int frames);

}  // namespace styleirl::studio
