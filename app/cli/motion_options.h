#pragma once
// Shared parsing for the `motion` commands: positional files or directories mixed with
// `--name value` options and flags, and the normalization options they all accept
// (--units, --up, --animation, --keep-tpose, --root-offset); and loading the files named into
// a library and its motion graph, as `motion graph` and `motion play` both do.

#include <set>
#include <string>
#include <vector>

#include "app/cli/options.h"
#include "core/motion/graph/motion_library.h"
#include "core/motion/io/motion_import.h"
#include "core/motion/io/normalize.h"
#include "core/util/result.h"

namespace styleirl::cli {

struct MotionArgs {
  std::vector<std::string> paths;  // the positional arguments, in order
  Options options;
};

// Splits args into positionals and options; `valued` and `flags` are the command's own, on
// top of the shared ones.
Result<MotionArgs> parse_motion_args(const std::vector<std::string>& args,
                                     std::set<std::string> valued, std::set<std::string> flags);

// The shared options as import and normalization settings.
Status read_motion_options(const Options& o, ImportOptions& import, NormalizeOptions& normalize);

// The shared options, --no-segment and --mirror as library options.
Status read_library_options(const Options& o, LibraryOptions& options);

// --threshold as motion graph parameters (validated).
Result<MotionGraphParams> read_graph_options(const Options& o);

// The motion files named by paths, their library and its motion graph; fails when there are no
// files or none could be used.
struct LibraryAndGraph {
  size_t num_files;
  MotionLibrary lib;
  MotionGraph graph;
};
Result<LibraryAndGraph> load_library_and_graph(const std::vector<std::string>& paths,
                                               const LibraryOptions& options,
                                               const MotionGraphParams& graph_params);

// The usage text of the shared options.
inline constexpr const char* kMotionOptionsUsage =
    "[--units m|cm|mm|cmu|in] [--up +x|-x|+y|-y|+z|-z] [--root-offset add|ignore] "
    "[--animation N] [--keep-tpose]";

}  // namespace styleirl::cli
