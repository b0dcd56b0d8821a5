// `styleirl motion starter [--out DIR] [--figures]`: writes the bundled starter library of
// procedural clips (core/motion/starter_library.h), by default into the checkout's assets/motions/;
// --figures prints each clip's gait figures instead (motion gait's, one JSON line a clip).

#include <filesystem>
#include <set>

#include "app/cli/cli.h"
#include "app/cli/gait_json.h"
#include "app/cli/json_output.h"
#include "app/cli/options.h"
#include "core/motion/generator/starter_library.h"
#include "core/motion/graph/gait_figures.h"

namespace styleirl::cli {

Status run_motion_starter(const std::vector<std::string>& args, std::ostream& out) {
  Result<Options> o = Options::parse(args, {"out"}, {"figures"});
  if (!o) return Error{o.error()};
  if (o->flag("figures")) {
    // Each clip's gait figures, a steady gait's measured over three of its cycles.
    for (GaitSpec spec : starter_clip_specs()) {
      if (spec.kind == GaitKind::kCycle && !spec.bell) spec.cycles *= 3;
      const Motion m = make_gait_clip(spec, kStarterFps);
      print_gait_figures(out, spec.name, measure_gait(m, analyze_take(m)));
    }
    return {};
  }
  Result<std::optional<std::string>> dir_option = o->single("out");
  if (!dir_option) return Error{dir_option.error()};
  const std::string dir = dir_option->value_or(STYLEIRL_ASSETS_DIR "/motions");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Error{dir + ": cannot create the directory: " + ec.message()};
  std::vector<std::string> written;
  if (Status s = write_starter_library(dir, &written); !s) return s;
  // .bvh files there that the generator no longer makes (left in place; say so).
  const std::set<std::string> made(written.begin(), written.end());
  std::vector<std::string> stale;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string p = (std::filesystem::path(dir) / entry.path().filename()).string();
    if (entry.path().extension() == ".bvh" && !made.count(p)) stale.push_back(p);
  }
  out << "{\"dir\": " << json_string(dir) << ", \"clips\": " << written.size() << ", \"stale\": [";
  for (size_t i = 0; i < stale.size(); ++i) out << (i ? ", " : "") << json_string(stale[i]);
  out << "]}\n";
  return {};
}

}  // namespace styleirl::cli
