#pragma once
// The studio's own command line, parsed before QApplication exists (QApplication then takes
// Qt's options, such as -style and -platform, from what is left):
//   styleirl-studio [PROJECT] [--environment NAME] [--preview-style NAME]
//                   [--screenshot FILE [--at SECONDS]] [--bench-frames N]
//                   [--compare-style NAME] [--input-script FILE] [--recover]
//   styleirl-studio --write-demo FILE
// --screenshot renders the main window once the preview plays, at SECONDS into it, writes
// FILE (PNG) and exits; --environment shows that environment of the project (exit 2 when it
// has none of that name); --bench-frames draws N frames in a 1280x720 viewport and prints one
// JSON line (fps, frame_ms_p50, frame_ms_p95) before exiting. --preview-style previews that
// style (exit 2 when the project has none of that name); --screenshot then waits until it is
// solved and baked. --compare-style turns Compare on with that style on the right (exit 2 when
// the project has none of that name); --screenshot then waits for both sides. --input-script drives
// Drive mode from a script of timed inputs (docs/input.md); --recover takes back a crashed run's
// recordings without asking.
// --write-demo writes the demo project made from assets/ (demo_project.h).

#include <optional>
#include <string>
#include <vector>

namespace styleirl::studio {

struct StudioOptions {
  std::string project;  // empty: the last project, or the demo
  std::string screenshot;
  std::string environment;    // empty: the project's first
  std::string preview_style;  // empty: the first style that fits the environment
  std::string compare_style;  // empty: Compare off
  std::string write_demo;
  double at_seconds = 1.0;
  int bench_frames = 0;
  std::string input_script;  // --input-script: an input source read with the pad and keyboard
  bool recover = false;      // --recover: recover abandoned recordings without asking
  bool help = false;
  std::vector<std::string> qt_args;  // argv[0] and what is Qt's
};

struct ParsedOptions {
  std::optional<StudioOptions> options;
  std::string error;  // when options is empty
};

ParsedOptions parse_studio_options(int argc, const char* const* argv);
const char* studio_usage();

}  // namespace styleirl::studio
