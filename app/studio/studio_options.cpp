#include "app/studio/studio_options.h"

#include <charconv>
#include <cmath>
#include <cstring>

namespace styleirl::studio {

namespace {

bool parse_double(const std::string& s, double& out) {
  const char* end = s.data() + s.size();
  auto [p, ec] = std::from_chars(s.data(), end, out);
  return ec == std::errc() && p == end && std::isfinite(out);
}

bool parse_int(const std::string& s, int& out) {
  const char* end = s.data() + s.size();
  auto [p, ec] = std::from_chars(s.data(), end, out);
  return ec == std::errc() && p == end;
}

// Qt's own options (QGuiApplication, QApplication), single or double dash.
const char* const kQtValued[] = {"platform",        "platformpluginpath",
                                 "platformtheme",   "plugin",
                                 "style",           "stylesheet",
                                 "session",         "display",
                                 "geometry",        "title",
                                 "qwindowgeometry", "qwindowtitle",
                                 "qwindowicon",     "name",
                                 "visual",          "qmljsdebugger"};
const char* const kQtFlags[] = {"reverse", "widgetcount", "nograb", "dograb", "sync"};

std::string qt_name(const std::string& arg) {
  std::string name = arg.substr(arg.rfind("--", 0) == 0 ? 2 : 1);
  return name.substr(0, name.find('='));
}

bool qt_option_takes_value(const std::string& arg) {
  if (arg.find('=') != std::string::npos) return false;
  for (const char* n : kQtValued) {
    if (qt_name(arg) == n) return true;
  }
  return false;
}

bool is_qt_option(const std::string& arg) {
  if (arg.size() < 2 || arg[0] != '-') return false;
  const std::string name = qt_name(arg);
  for (const char* n : kQtValued) {
    if (name == n) return true;
  }
  for (const char* n : kQtFlags) {
    if (name == n) return true;
  }
  return false;
}

}  // namespace

const char* studio_usage() {
  return "usage: styleirl-studio [PROJECT] [--environment NAME] [--preview-style NAME] "
         "[--compare-style NAME] "
         "[--screenshot FILE [--at SECONDS]] [--bench-frames N] [--input-script FILE] "
         "[--recover] [--write-demo FILE] [Qt options]";
}

ParsedOptions parse_studio_options(int argc, const char* const* argv) {
  StudioOptions o;
  o.qt_args.push_back(argc > 0 ? argv[0] : "styleirl-studio");
  bool at_given = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&](std::string& out) {
      if (i + 1 >= argc) return false;
      out = argv[++i];
      return true;
    };
    std::string v;
    if (arg == "--help" || arg == "-h") {
      o.help = true;
    } else if (arg == "--screenshot") {
      if (!value(o.screenshot) || o.screenshot.empty()) return {{}, "--screenshot needs a FILE"};
    } else if (arg == "--environment") {
      if (!value(o.environment) || o.environment.empty()) {
        return {{}, "--environment needs a NAME"};
      }
    } else if (arg == "--preview-style") {
      if (!value(o.preview_style) || o.preview_style.empty()) {
        return {{}, "--preview-style needs a NAME"};
      }
    } else if (arg == "--compare-style") {
      if (!value(o.compare_style) || o.compare_style.empty()) {
        return {{}, "--compare-style needs a NAME"};
      }
    } else if (arg == "--write-demo") {
      if (!value(o.write_demo) || o.write_demo.empty()) return {{}, "--write-demo needs a FILE"};
    } else if (arg == "--at") {
      if (!value(v) || !parse_double(v, o.at_seconds) || o.at_seconds < 0) {
        return {{}, "--at needs a time in seconds, 0 or more"};
      }
      at_given = true;
    } else if (arg == "--bench-frames") {
      if (!value(v) || !parse_int(v, o.bench_frames) || o.bench_frames < 1 ||
          o.bench_frames > 100000) {
        return {{}, "--bench-frames needs a number of frames from 1 to 100000"};
      }
    } else if (arg == "--input-script") {
      if (!value(o.input_script) || o.input_script.empty()) {
        return {{}, "--input-script needs a FILE"};
      }
    } else if (arg == "--recover") {
      o.recover = true;
    } else if (is_qt_option(arg)) {
      o.qt_args.push_back(arg);
      if (qt_option_takes_value(arg)) {
        if (i + 1 >= argc) return {{}, arg + " needs a value"};
        o.qt_args.push_back(argv[++i]);
      }
    } else if (arg.size() > 1 && arg[0] == '-') {
      return {{}, "unknown option " + arg + " (--style is Qt's widget style)"};
    } else if (o.project.empty()) {
      o.project = arg;
    } else {
      return {{}, "more than one project named (" + o.project + ", " + arg + ")"};
    }
  }
  if (at_given && o.screenshot.empty()) return {{}, "--at is for --screenshot"};
  if (!o.screenshot.empty() && o.bench_frames > 0) {
    return {{}, "--screenshot and --bench-frames cannot be used together"};
  }
  return {o, {}};
}

}  // namespace styleirl::studio
