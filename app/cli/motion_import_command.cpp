// `styleirl motion import FILE --out FILE [--format bvh|take] [--units U] [--up AXIS] ...`:
// imports one motion file (any format import_motion reads), normalizes it (metres, +Y up, as
// `motion info` does) and writes it as BVH (the default) or as a take file (take_file.h: the
// normalized take and its report, bit for bit); prints one JSON line. This is the command the
// studio's helper process runs (app/import_helper), so that a crash inside a third-party parser
// ends only the child: the studio reads back the take file, which our own reader checks.

#include <filesystem>

#include "app/cli/cli.h"
#include "app/cli/isolated_import.h"
#include "app/cli/json_output.h"
#include "app/cli/motion_options.h"
#include "app/cli/output_checks.h"
#include "core/motion/graph/motion_library.h"
#include "core/motion/io/bvh_writer.h"
#include "core/motion/io/take_file.h"

namespace styleirl::cli {

Status run_motion_import(const std::vector<std::string>& args, std::ostream& out) {
  Result<MotionArgs> parsed = parse_motion_args(args, {"out", "format"}, {});
  if (!parsed) return Error{parsed.error()};
  if (parsed->paths.size() != 1) return usage_error("name exactly one motion file to import");
  Result<std::string> out_path = parsed->options.required("out");
  if (!out_path) return Error{out_path.error()};
  Result<std::optional<std::string>> format = parsed->options.single("format");
  if (!format) return Error{format.error()};
  const bool take = format->value_or("bvh") == "take";
  if (!take && format->value_or("bvh") != "bvh") {
    return usage_error("--format must be bvh or take, got '" + **format + "'");
  }
  ImportOptions import;
  NormalizeOptions normalize;
  if (Status s = read_motion_options(parsed->options, import, normalize); !s) return s;
  const std::string& file = parsed->paths.front();
  if (Status s = refuse_output_onto_inputs(*out_path, {file}); !s) return s;

  NormalizeReport report;
  Result<Motion> m = load_motion_isolated(file, import, normalize, &report);
  if (!m) return Error{m.error()};
  if (Status s = take ? save_take(*m, report, *out_path) : save_bvh(*m, *out_path); !s) return s;
  out << "{\"file\": " << json_string(file) << ", \"out\": " << json_string(*out_path)
      << ", \"joints\": " << m->skeleton.num_animated_joints() << ", \"frames\": " << m->num_frames
      << ", \"fps\": " << json_number(m->fps)
      << ", \"units\": " << json_string(unit_name(report.units))
      << ", \"up\": " << json_string(report.up) << ", \"warnings\": [";
  for (size_t i = 0; i < m->warnings.size(); ++i) {
    out << (i ? ", " : "") << json_string(m->warnings[i]);
  }
  out << "]}\n";
  return {};
}

}  // namespace styleirl::cli
