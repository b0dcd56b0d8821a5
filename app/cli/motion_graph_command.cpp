// `styleirl motion graph FILES_OR_DIRS... [--out FILE] [--mirror]`: import, segment and tag the
// motion (with --mirror, every take also mirrored left for right), build the motion graph and
// print a one-line summary; --out also writes every clip and edge.

#include <chrono>
#include <fstream>
#include <map>

#include "app/cli/cli.h"
#include "app/cli/json_output.h"
#include "app/cli/motion_options.h"
#include "app/cli/output_checks.h"
#include "core/motion/graph/motion_library.h"

namespace styleirl::cli {

namespace {

void write_summary(std::ostream& s, const MotionLibrary& lib, const MotionGraph& g,
                   size_t num_files, double threshold, double seconds) {
  double motion_seconds = 0;
  std::map<std::string, int> labels;
  for (const LibraryClip& c : lib.clips) {
    motion_seconds += c.tags.seconds;
    ++labels[c.tags.label()];
  }
  s << "\"files\": " << num_files << ", \"takes\": " << lib.takes.size()
    << ", \"skeletons\": " << lib.num_skeleton_groups << ", \"clips\": " << g.num_clips()
    << ", \"edges\": " << g.num_edges() << ", \"components\": " << g.num_components()
    << ", \"largest_component\": " << g.largest_component_size()
    << ", \"dangling\": " << g.num_dangling() << ", \"threshold_m\": " << json_number(threshold)
    << ", \"motion_seconds\": " << json_number(motion_seconds) << ", \"labels\": {";
  bool first = true;
  for (const auto& [label, count] : labels) {
    s << (first ? "" : ", ") << json_string(label) << ": " << count;
    first = false;
  }
  s << "}, \"errors\": [";
  for (size_t i = 0; i < lib.errors.size(); ++i) s << (i ? ", " : "") << json_string(lib.errors[i]);
  s << "], \"seconds\": " << json_number(seconds);
}

void write_details(std::ostream& s, const MotionLibrary& lib, const MotionGraph& g) {
  s << ", \"clip_list\": [";
  for (size_t i = 0; i < lib.clips.size(); ++i) {
    const LibraryClip& c = lib.clips[i];
    const ClipTags& t = c.tags;
    s << (i ? ",\n  " : "\n  ") << "{\"id\": " << i
      << ", \"file\": " << json_string(lib.takes[c.take].source) << ", \"first\": " << c.range.first
      << ", \"last\": " << c.range.last << ", \"seconds\": " << json_number(t.seconds)
      << ", \"label\": " << json_string(t.label()) << ", \"tags\": " << json_string(t.tag_list())
      << ", \"speed_mps\": " << json_number(t.speed_mps) << ", \"dx\": " << json_number(t.dx)
      << ", \"dz\": " << json_number(t.dz) << ", \"dtheta\": " << json_number(t.dtheta)
      << ", \"travel_angle_deg\": " << json_number(t.travel_angle_deg)
      << ", \"head_yaw_to_body_deg\": " << json_number(t.head_yaw_to_body_deg)
      << ", \"component\": " << g.component(static_cast<int>(i)) << "}";
  }
  s << "],\n\"edge_list\": [";
  bool first = true;
  for (int i = 0; i < g.num_clips(); ++i) {
    const std::span<const int32_t> to = g.successors(i);
    const std::span<const float> cost = g.costs(i);
    for (size_t e = 0; e < to.size(); ++e) {
      s << (first ? "" : ", ") << "[" << i << ", " << to[e] << ", " << json_number(cost[e]) << "]";
      first = false;
    }
  }
  s << "]";
}

}  // namespace

Status run_motion_graph(const std::vector<std::string>& args, std::ostream& out) {
  Result<MotionArgs> parsed =
      parse_motion_args(args, {"out", "threshold"}, {"no-segment", "mirror"});
  if (!parsed) return Error{parsed.error()};
  if (parsed->paths.empty()) return usage_error("name at least one motion file or directory");
  const Options& o = parsed->options;
  LibraryOptions options;
  if (Status s = read_library_options(o, options); !s) return s;
  Result<MotionGraphParams> graph_params = read_graph_options(o);
  if (!graph_params) return Error{graph_params.error()};
  Result<std::optional<std::string>> out_path = o.single("out");
  if (!out_path) return Error{out_path.error()};

  const auto start = std::chrono::steady_clock::now();
  if (out_path->has_value()) {
    Result<std::vector<std::string>> inputs = collect_motion_files(parsed->paths);
    if (!inputs) return Error{inputs.error()};
    if (Status s = refuse_output_onto_inputs(**out_path, *inputs); !s) return s;
  }
  Result<LibraryAndGraph> loaded = load_library_and_graph(parsed->paths, options, *graph_params);
  if (!loaded) return Error{loaded.error()};
  const MotionLibrary& lib = loaded->lib;
  const MotionGraph& graph = loaded->graph;
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  out << "{";
  write_summary(out, lib, graph, loaded->num_files, graph_params->threshold_m, seconds);
  out << "}\n";
  if (out_path->has_value()) {
    std::ofstream file(**out_path);
    if (!file) return Error{"cannot write " + **out_path};
    file << "{";
    write_summary(file, lib, graph, loaded->num_files, graph_params->threshold_m, seconds);
    write_details(file, lib, graph);
    file << "}\n";
    file.close();
    if (!file) return Error{"writing " + **out_path + " failed"};
  }
  return {};
}

}  // namespace styleirl::cli
