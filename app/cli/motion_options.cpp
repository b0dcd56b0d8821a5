#include "app/cli/motion_options.h"

#include "app/cli/isolated_import.h"

namespace styleirl::cli {

Result<MotionArgs> parse_motion_args(const std::vector<std::string>& args,
                                     std::set<std::string> valued, std::set<std::string> flags) {
  valued.insert({"units", "up", "animation", "root-offset"});
  flags.insert("keep-tpose");
  MotionArgs parsed;
  std::vector<std::string> option_args;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i].rfind("--", 0) != 0) {
      parsed.paths.push_back(args[i]);
      continue;
    }
    option_args.push_back(args[i]);
    if (valued.count(args[i].substr(2)) && i + 1 < args.size()) option_args.push_back(args[++i]);
  }
  Result<Options> o = Options::parse(option_args, valued, flags);
  if (!o) return Error{o.error()};
  parsed.options = std::move(o).value();
  return parsed;
}

Status read_motion_options(const Options& o, ImportOptions& import, NormalizeOptions& normalize) {
  Result<std::optional<std::string>> units = o.single("units");
  if (!units) return Error{units.error()};
  if (units->has_value()) {
    const std::optional<LengthUnit> u = parse_unit(**units);
    if (!u) return usage_error("--units must be m, cm, mm, cmu or in, got '" + **units + "'");
    normalize.units = *u;
  }
  Result<std::optional<std::string>> up = o.single("up");
  if (!up) return Error{up.error()};
  if (up->has_value()) {
    const std::string& s = **up;
    if (s.size() != 2 || (s[0] != '+' && s[0] != '-') || s[1] < 'x' || s[1] > 'z') {
      return usage_error("--up must be one of +x, -x, +y, -y, +z, -z, got '" + s + "'");
    }
    normalize.up_axis = s[1] - 'x';
    normalize.up_negative = s[0] == '-';
  }
  Result<std::optional<std::string>> offset = o.single("root-offset");
  if (!offset) return Error{offset.error()};
  if (offset->has_value()) {
    if (**offset == "add") {
      normalize.root_offset = RootOffsetRule::kAdd;
    } else if (**offset == "ignore") {
      normalize.root_offset = RootOffsetRule::kIgnore;
    } else {
      return usage_error("--root-offset must be add or ignore, got '" + **offset + "'");
    }
  }
  Result<int64_t> animation = o.integer("animation", 0, 0, 1 << 20);
  if (!animation) return Error{animation.error()};
  import.animation = static_cast<int>(*animation);
  normalize.drop_leading_tpose = !o.flag("keep-tpose");
  return {};
}

Status read_library_options(const Options& o, LibraryOptions& options) {
  if (Status s = read_motion_options(o, options.import, options.normalize); !s) return s;
  options.segment = !o.flag("no-segment");
  options.mirror = o.flag("mirror");
  return {};
}

Result<MotionGraphParams> read_graph_options(const Options& o) {
  MotionGraphParams params;
  Result<double> threshold = o.real("threshold", params.threshold_m);
  if (!threshold) return Error{threshold.error()};
  params.threshold_m = *threshold;
  if (Status s = params.validate(); !s) return usage_error("--threshold: " + s.error());
  return params;
}

Result<LibraryAndGraph> load_library_and_graph(const std::vector<std::string>& paths,
                                               const LibraryOptions& options,
                                               const MotionGraphParams& graph_params) {
  Result<std::vector<std::string>> files = collect_motion_files(paths);
  if (!files) return Error{files.error()};
  if (files->empty()) return Error{"no motion files (.bvh, .fbx, .gltf, .glb) found"};
  MotionLibrary lib = build_library(*files, isolated(options));
  if (lib.clips.empty()) {
    return Error{"none of the " + std::to_string(files->size()) +
                 " files could be used; the first: " + lib.errors.front()};
  }
  Result<MotionGraph> graph = build_motion_graph(lib.poses, graph_params);
  if (!graph) return Error{graph.error()};
  return LibraryAndGraph{files->size(), std::move(lib), std::move(*graph)};
}

}  // namespace styleirl::cli
