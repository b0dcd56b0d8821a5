// `styleirl motion gait FILE... [--sketch PNG] [--first F] [--step N] [--count N]`: the gait
// figures of each take (core/motion/graph/gait_figures.h), one JSON line per file (with
// --knees a second line of per-frame knee flexion and contacts), and
// optionally stick figures of the first file as a PNG (stick_figure_png.h).

#include <cmath>

#include "app/cli/cli.h"
#include "app/cli/gait_json.h"
#include "app/cli/json_output.h"
#include "app/cli/motion_options.h"
#include "app/cli/stick_figure_png.h"
#include "core/motion/graph/gait_figures.h"
#include "core/motion/graph/motion_library.h"

namespace styleirl::cli {

namespace {

Result<int> int_option(const Options& o, const std::string& name, int fallback, int low) {
  Result<std::optional<std::string>> v = o.single(name);
  if (!v) return Error{v.error()};
  if (!v->has_value()) return fallback;
  char* end = nullptr;
  const long x = std::strtol((*v)->c_str(), &end, 10);
  if (end == (*v)->c_str() || *end || x < low || x > 1000000) {
    return Error{"--" + name + " must be a whole number from " + std::to_string(low)};
  }
  return static_cast<int>(x);
}

}  // namespace

void print_gait_figures(std::ostream& out, const std::string& file, const GaitFigures& g) {
  const auto n = [](double x) { return json_number(std::round(x * 1000) / 1000); };
  out << "{\"file\": " << json_string(file) << ", \"stances\": " << g.stances
      << ", \"stance_knee_low_deg\": " << n(g.stance_knee_low_deg)
      << ", \"stance_knee_high_deg\": " << n(g.stance_knee_high_deg)
      << ", \"knee_at_contact_deg\": " << n(g.knee_at_contact_deg)
      << ", \"knee_loading_peak_deg\": " << n(g.knee_loading_peak_deg)
      << ", \"knee_midstance_deg\": " << n(g.knee_midstance_deg)
      << ", \"standing_height_m\": " << n(g.standing_height_m)
      << ", \"pelvis_drop_m\": " << n(g.pelvis_drop_m)
      << ", \"swing_clearance_m\": " << n(g.swing_clearance_m)
      << ", \"toe_clearance_m\": " << n(g.toe_clearance_m)
      << ", \"heel_strike_pitch_deg\": " << n(g.heel_strike_pitch_deg)
      << ", \"toe_off_pitch_deg\": " << n(g.toe_off_pitch_deg)
      << ", \"max_knee_speed_dps\": " << n(g.max_knee_speed_dps)
      << ", \"max_hip_speed_dps\": " << n(g.max_hip_speed_dps)
      << ", \"min_passing_gap_m\": " << n(g.min_passing_gap_m)
      << ", \"max_leg_difference_deg\": " << n(g.max_leg_difference_deg)
      << ", \"landings\": " << g.landings << ", \"landing_knee_deg\": " << n(g.landing_knee_deg)
      << ", \"arm_leg_correlation\": " << n(g.arm_leg_correlation) << "}\n";
}

Status run_motion_gait(const std::vector<std::string>& args, std::ostream& out) {
  Result<MotionArgs> parsed =
      parse_motion_args(args, {"sketch", "first", "step", "count"}, {"knees"});
  if (!parsed) return Error{parsed.error()};
  if (parsed->paths.empty()) return Error{"name at least one motion file"};
  ImportOptions import;
  NormalizeOptions normalize;
  if (Status s = read_motion_options(parsed->options, import, normalize); !s) return s;
  Result<std::optional<std::string>> sketch = parsed->options.single("sketch");
  if (!sketch) return Error{sketch.error()};
  Result<int> first = int_option(parsed->options, "first", 0, 0);
  Result<int> step = int_option(parsed->options, "step", 6, 1);
  Result<int> count = int_option(parsed->options, "count", 12, 1);
  for (const Result<int>* r : {&first, &step, &count}) {
    if (!*r) return Error{r->error()};
  }
  int failed = 0;
  for (size_t i = 0; i < parsed->paths.size(); ++i) {
    const std::string& file = parsed->paths[i];
    Result<Motion> m = load_motion(file, import, normalize);
    if (!m) {
      ++failed;
      out << "{\"file\": " << json_string(file) << ", \"error\": " << json_string(m.error())
          << "}\n";
      continue;
    }
    const TakeAnalysis analysis = analyze_take(*m);
    const GaitFigures g = measure_gait(*m, analysis);
    print_gait_figures(out, file, g);
    if (parsed->options.flag("knees")) {
      // Per frame: left and right knee flexion (degrees) and contacts, one JSON line.
      out << "{\"knee_left_deg\": " << json_array<double>(g.knee_deg[0])
          << ", \"knee_right_deg\": " << json_array<double>(g.knee_deg[1])
          << ", \"contact_left\": " << json_array<uint8_t>(analysis.contacts.left)
          << ", \"contact_right\": " << json_array<uint8_t>(analysis.contacts.right) << "}\n";
    }
    if (i == 0 && sketch->has_value()) {
      if (Status s = write_png(sketch_motion(*m, *first, *step, *count), **sketch); !s) return s;
    }
  }
  if (failed)
    return Error{std::to_string(failed) + " of " + std::to_string(parsed->paths.size()) +
                 " files could not be read"};
  return {};
}

}  // namespace styleirl::cli
