// `styleirl motion play FILES_OR_DIRS... --path I,J,K [--out FILE.bvh] [--blend S]
// [--foot-blend S] [--no-cleanup] [--threshold M] [--no-segment] [--mirror]`: plays a path of clips
// (the ids of `motion graph --out`'s clip_list) as one take, transitions blended and planted feet
// cleaned up (core/motion/clip_path.h), and writes it as BVH for any viewer. Prints one JSON
// line: the frames, each transition (whether the graph has that edge, its cost, the blend) and
// the foot slide during stances before and after the cleanup.

#include <sstream>

#include "app/cli/cli.h"
#include "app/cli/json_output.h"
#include "app/cli/motion_options.h"
#include "app/cli/output_checks.h"
#include "core/motion/graph/motion_library.h"
#include "core/motion/io/bvh_writer.h"
#include "core/motion/playback/clip_path.h"

namespace styleirl::cli {

namespace {

// Longer blends than this are no transition any more (and their frame counts could overflow).
constexpr double kMaxBlendSeconds = 10;

Result<std::vector<int>> parse_path(const std::string& text) {
  std::vector<int> ids;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    size_t used = 0;
    int id = -1;
    try {
      id = std::stoi(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || id < 0) {
      return usage_error("--path: \"" + item + "\" is not a clip id (a whole number, 0 or more)");
    }
    ids.push_back(id);
  }
  if (ids.empty()) return usage_error("--path: name at least one clip id");
  return ids;
}

// The cost of edge i -> j, or a negative number when the graph has no such edge.
double edge_cost(const MotionGraph& g, int i, int j) {
  const std::span<const int32_t> to = g.successors(i);
  for (size_t e = 0; e < to.size(); ++e) {
    if (to[e] == j) return g.costs(i)[e];
  }
  return -1;
}

}  // namespace

Status run_motion_play(const std::vector<std::string>& args, std::ostream& out) {
  Result<MotionArgs> parsed =
      parse_motion_args(args, {"path", "out", "blend", "foot-blend", "threshold"},
                        {"no-cleanup", "no-segment", "mirror"});
  if (!parsed) return Error{parsed.error()};
  if (parsed->paths.empty()) return usage_error("name at least one motion file or directory");
  const Options& o = parsed->options;
  LibraryOptions options;
  if (Status s = read_library_options(o, options); !s) return s;
  options.keep_motions = true;
  Result<std::string> path_text = o.required("path");
  if (!path_text) return Error{path_text.error()};
  Result<std::vector<int>> ids = parse_path(*path_text);
  if (!ids) return Error{ids.error()};
  ClipPathParams params;
  params.clean_feet = !o.flag("no-cleanup");
  Result<double> blend = o.real("blend", params.transition.blend_s);
  if (!blend) return Error{blend.error()};
  params.transition.blend_s = *blend;
  Result<double> foot_blend = o.real("foot-blend", params.cleanup.blend_s);
  if (!foot_blend) return Error{foot_blend.error()};
  params.cleanup.blend_s = *foot_blend;
  for (const auto& [name, seconds] :
       {std::pair{"--blend", *blend}, {"--foot-blend", *foot_blend}}) {
    if (!(seconds >= 0 && seconds <= kMaxBlendSeconds)) {
      return usage_error(std::string(name) + " must be between 0 and " +
                         json_number(kMaxBlendSeconds) + " seconds, got " + json_number(seconds));
    }
  }
  if (Status s = params.validate(); !s) return usage_error(s.error());
  Result<MotionGraphParams> graph_params = read_graph_options(o);
  if (!graph_params) return Error{graph_params.error()};
  Result<std::optional<std::string>> out_path = o.single("out");
  if (!out_path) return Error{out_path.error()};

  if (out_path->has_value()) {
    Result<std::vector<std::string>> inputs = collect_motion_files(parsed->paths);
    if (!inputs) return Error{inputs.error()};
    if (Status s = refuse_output_onto_inputs(**out_path, *inputs); !s) return s;
  }
  Result<LibraryAndGraph> loaded = load_library_and_graph(parsed->paths, options, *graph_params);
  if (!loaded) return Error{loaded.error()};
  const MotionLibrary& lib = loaded->lib;
  std::vector<ClipRange> ranges;
  for (const LibraryClip& c : lib.clips) ranges.push_back(c.range);
  Result<std::vector<PathClip>> path = path_of_clips(ranges, *ids);
  if (!path) return Error{"--path: " + path.error()};
  // The same path without the cleanup, to report what it removed.
  ClipPathParams raw_params = params;
  raw_params.clean_feet = false;
  Result<ClipPath> raw = ClipPath::build(lib.motions, *path, raw_params);
  if (!raw) return Error{raw.error()};
  Result<ClipPath> played = params.clean_feet ? ClipPath::build(lib.motions, *path, params) : raw;
  if (!played) return Error{played.error()};
  auto slide = [](const ClipPath& p) {
    return measure_foot_slide(p.motion(), p.roles(), p.contacts(), true, &p.foot_reference());
  };
  const FootSlide before = slide(*raw), after = slide(*played);

  if (out_path->has_value()) {
    Motion take = played->motion();
    take.source = **out_path;
    if (Status s = save_bvh(take, **out_path); !s) return s;
  }
  out << "{\"out\": " << (out_path->has_value() ? json_string(**out_path) : "null")
      << ", \"clips\": " << played->num_clips() << ", \"frames\": " << played->num_frames()
      << ", \"fps\": " << json_number(played->motion().fps)
      << ", \"seconds\": " << json_number(played->seconds()) << ", \"transitions\": [";
  for (int k = 1; k < played->num_clips(); ++k) {
    const int from = (*ids)[k - 1], to = (*ids)[k];
    const double cost = edge_cost(loaded->graph, from, to);
    out << (k > 1 ? ", " : "") << "{\"from\": " << from << ", \"to\": " << to
        << ", \"edge\": " << (cost >= 0 ? "true" : "false")
        << ", \"cost\": " << (cost >= 0 ? json_number(cost) : "null")
        << ", \"blend_frames\": " << played->blend_frames(k) << "}";
  }
  out << "], \"stances\": " << after.runs
      << ", \"foot_slide_before_m\": " << json_number(before.max_m)
      << ", \"foot_slide_after_m\": " << json_number(after.max_m)
      << ", \"cleaned\": " << (params.clean_feet ? "true" : "false")
      << ", \"max_root_drop_m\": " << json_number(played->cleanup().max_root_drop_m)
      << ", \"warnings\": [";
  const std::vector<std::string>& warnings = played->cleanup().warnings;
  for (size_t i = 0; i < warnings.size(); ++i) out << (i ? ", " : "") << json_string(warnings[i]);
  out << "]}\n";
  return {};
}

}  // namespace styleirl::cli
