// `styleirl motion bench [--clips N] [--fps F] [--keep DIR]`: the scale check of the motion
// layer (the paper's database had 500 clips). Writes N procedural clips as BVH files (the
// starter library's specs, cycled, their speeds and turns varied), then times what
// `motion graph` does with them: import, normalization, segmentation, tagging, pose features,
// and the graph with its components. One JSON line.

#include <chrono>
#include <filesystem>

#include "app/cli/cli.h"
#include "app/cli/json_output.h"
#include "app/cli/options.h"
#include "core/motion/generator/starter_library.h"
#include "core/motion/graph/motion_library.h"
#include "core/motion/io/bvh_writer.h"

namespace styleirl::cli {

namespace {

double since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Spec k of the benchmark: the starter specs in turn, each round a little faster or slower.
GaitSpec bench_spec(const std::vector<GaitSpec>& specs, int k) {
  GaitSpec g = specs[k % specs.size()];
  const int round = k / static_cast<int>(specs.size());
  const double scale = 0.85 + 0.03 * (round % 11);
  g.forward_start *= scale;
  g.forward_end *= scale;
  g.lateral_start *= scale;
  g.lateral_end *= scale;
  g.turn_rad *= scale;
  g.jump_distance *= scale;
  g.name += '_';
  g.name += std::to_string(k);
  return g;
}

}  // namespace

Status run_motion_bench(const std::vector<std::string>& args, std::ostream& out) {
  Result<Options> o = Options::parse(args, {"clips", "fps", "keep"});
  if (!o) return Error{o.error()};
  Result<int64_t> clips = o->integer("clips", 500, 1, 100000);
  if (!clips) return Error{clips.error()};
  Result<int64_t> fps = o->integer("fps", 120, 10, 480);
  if (!fps) return Error{fps.error()};
  Result<std::optional<std::string>> keep = o->single("keep");
  if (!keep) return Error{keep.error()};
  namespace fs = std::filesystem;
  const fs::path dir =
      keep->has_value()
          ? fs::path(**keep)
          : fs::temp_directory_path() /
                ("styleirl-motion-bench-" +
                 std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return Error{dir.string() + ": cannot create the directory: " + ec.message()};

  const std::vector<GaitSpec> specs = starter_clip_specs();
  std::vector<std::string> files;
  double frames = 0;
  for (int k = 0; k < *clips; ++k) {
    const GaitSpec g = bench_spec(specs, k);
    const Motion m = make_gait_clip(g, static_cast<double>(*fps));
    frames += m.num_frames;
    files.push_back((dir / (g.name + ".bvh")).string());
    if (Status s = save_bvh(m, files.back()); !s) return s;
  }

  const auto start = std::chrono::steady_clock::now();
  const MotionLibrary lib = build_library(files);
  const double import_s = since(start);
  const auto graph_start = std::chrono::steady_clock::now();
  Result<MotionGraph> graph = build_motion_graph(lib.poses);
  if (!graph) return Error{graph.error()};
  const double graph_s = since(graph_start);
  const double total_s = since(start);
  if (!keep->has_value()) fs::remove_all(dir, ec);
  if (!lib.errors.empty()) return Error{"benchmark file failed: " + lib.errors.front()};

  out << "{\"files\": " << files.size() << ", \"fps\": " << *fps
      << ", \"frames\": " << static_cast<int64_t>(frames) << ", \"clips\": " << graph->num_clips()
      << ", \"edges\": " << graph->num_edges()
      << ", \"largest_component\": " << graph->largest_component_size()
      << ", \"import_segment_tag_seconds\": " << json_number(import_s)
      << ", \"graph_seconds\": " << json_number(graph_s)
      << ", \"seconds\": " << json_number(total_s) << "}\n";
  return {};
}

}  // namespace styleirl::cli
