#pragma once
// The studio imports motion files in a helper process: each file goes to `styleirl motion
// import FILE --out TAKE --format take` (app/import_helper), so whatever a hostile file does to
// a third-party parser (Assimp 5.2.5 crashes on some malformed glTF) ends only the child; the
// studio reads back the take file through its own checks (take_file.h), the same take bit for
// bit as an import in this process. Blocking: the motion and learning workers call it.
//
// A file that fails is one line naming it ("F: the importer crashed (Segmentation fault); the
// file is probably malformed", "F: the importer took longer than 60 s and was stopped", the
// importer's own message for a bad file); build_library() keeps it among its errors and goes
// on with the other files.

#include <functional>
#include <string>
#include <vector>

#include <QString>

#include "app/import_helper/import_helper.h"
#include "core/motion/graph/motion_library.h"
#include "core/scenario/clip_library.h"

namespace styleirl::studio {

// The importer the studio runs: $STYLEIRL_CLI when set, else the styleirl program beside the
// studio's own (both are installed into the same bin folder).
import_helper::HelperOptions default_import_options();

// An error naming the importer when it is not an executable file; empty when it is (or when
// options.command runs something else, e.g. /bin/sh in the tests).
QString importer_problem(const import_helper::HelperOptions& options);

// Called as each file starts: how many are done, how many in all, the file.
using ImportProgress = std::function<void(int done, int total, const std::string& file)>;

// options with options.load set to import through the helper. Imports every file of `files`
// before it returns, two helpers at a time (progress is called from those threads), so that
// build_library(files, ...) then only collects the takes; a file not among them is imported
// when it is asked for. The take files go to temporary folders that are removed again.
LibraryOptions through_helper(LibraryOptions options, const import_helper::HelperOptions& helper,
                              const std::vector<std::string>& files = {},
                              ImportProgress progress = {});

// ClipLibrary::load() with every file imported through the helper: the files named by path
// (a file or a folder), default segmentation and graph, errors as ClipLibrary::load gives them.
Result<ClipLibrary> load_clip_library(const std::string& path,
                                      const import_helper::HelperOptions& helper);

}  // namespace styleirl::studio
