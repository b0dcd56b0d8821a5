// `styleirl motion info FILE...`: what each motion file holds once imported and normalized,
// one JSON line per file.

#include <cmath>

#include "app/cli/cli.h"
#include "app/cli/isolated_import.h"
#include "app/cli/json_output.h"
#include "app/cli/motion_options.h"
#include "core/motion/base/root_motion.h"
#include "core/motion/graph/motion_library.h"

namespace styleirl::cli {

namespace {

// Length of the root's ground path sampled every 0.1 s (mocap jitter does not add to it).
double path_length(const RootMotion& root) {
  const int step = std::max(1, static_cast<int>(std::lround(0.1 * root.fps)));
  double length = 0;
  int previous = 0;
  for (int f = step; f < root.num_frames(); f += step) {
    length += ground_distance(root, previous, f);
    previous = f;
  }
  if (previous < root.num_frames() - 1)
    length += ground_distance(root, previous, root.num_frames() - 1);
  return length;
}

std::string warnings_json(const std::vector<std::string>& warnings) {
  std::string s = "[";
  for (size_t i = 0; i < warnings.size(); ++i) s += (i ? ", " : "") + json_string(warnings[i]);
  return s + "]";
}

}  // namespace

Status run_motion_info(const std::vector<std::string>& args, std::ostream& out) {
  Result<MotionArgs> parsed = parse_motion_args(args, {}, {});
  if (!parsed) return Error{parsed.error()};
  if (parsed->paths.empty()) return usage_error("name at least one motion file");
  ImportOptions import;
  NormalizeOptions normalize;
  if (Status s = read_motion_options(parsed->options, import, normalize); !s) return s;

  int failed = 0;
  std::string first_error;
  for (const std::string& file : parsed->paths) {
    NormalizeReport report;
    Result<Motion> m = load_motion_isolated(file, import, normalize, &report);
    if (!m) {
      if (failed++ == 0) first_error = m.error();
      out << "{\"file\": " << json_string(file) << ", \"error\": " << json_string(m.error())
          << "}\n";
      continue;
    }
    const TakeAnalysis analysis = analyze_take(*m);
    const double travel = ground_distance(analysis.root, 0, m->num_frames - 1);
    const double seconds = m->seconds();
    out << "{\"file\": " << json_string(file)
        << ", \"joints\": " << m->skeleton.num_animated_joints()
        << ", \"end_sites\": " << m->num_joints() - m->skeleton.num_animated_joints()
        << ", \"frames\": " << m->num_frames << ", \"fps\": " << json_number(m->fps)
        << ", \"seconds\": " << json_number(seconds)
        << ", \"units\": " << json_string(unit_name(report.units))
        << ", \"units_detected\": " << (report.units_detected ? "true" : "false")
        << ", \"scale_to_metres\": " << json_number(report.metres_per_unit)
        << ", \"up\": " << json_string(report.up)
        << ", \"dropped_leading_frames\": " << report.dropped_leading_frames
        << ", \"root_offset_added\": " << (report.root_offset_added ? "true" : "false")
        << ", \"feet\": " << (analysis.roles.has_feet() ? "true" : "false")
        << ", \"root_travel_m\": " << json_number(travel) << ", \"mean_speed_mps\": "
        << json_number(seconds > 0 ? path_length(analysis.root) / seconds : 0)
        << ", \"warnings\": " << warnings_json(m->warnings) << "}\n";
  }
  if (failed > 0) {
    return Error{std::to_string(failed) + " of " + std::to_string(parsed->paths.size()) +
                 " files could not be used; the first: " + first_error};
  }
  return {};
}

}  // namespace styleirl::cli
