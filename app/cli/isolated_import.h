#pragma once
// load_motion_isolated: load_motion() (import and normalize one file) in a forked child, so
// that a third-party parser's crash on a hostile file (Assimp 5.2.5 has some) ends the child
// only. The child sends the take back over a pipe as a take file (take_file.h), which the
// parent reads with its own checks; the result is the same Motion, bit for bit, as an
// in-process load_motion().
//
// Failures are one line starting with the path: the child's own error, or "PATH: the importer
// crashed (Segmentation fault); the file is probably malformed", or "PATH: the importer could
// not be started: ..." when fork() or pipe() fails. The child runs only the import (no other
// thread of the parent exists in it), so call this before starting threads that hold locks
// the import needs; the CLI imports before it solves.

#include <functional>
#include <string>

#include "core/motion/graph/motion_library.h"
#include "core/motion/io/motion_import.h"
#include "core/motion/io/normalize.h"
#include "core/motion/io/take_file.h"
#include "core/util/result.h"

namespace styleirl::cli {

// Runs work() in a forked child and returns what it made; the child's crash or failure to send
// is an error naming path. load_motion_isolated is this with load_motion as the work.
Result<TakeFile> take_from_child(const std::string& path,
                                 const std::function<Result<TakeFile>()>& work);

Result<Motion> load_motion_isolated(const std::string& path, const ImportOptions& import,
                                    const NormalizeOptions& normalize, NormalizeReport* report);

// options with options.load set to load_motion_isolated (with options.import and .normalize).
LibraryOptions isolated(LibraryOptions options);

}  // namespace styleirl::cli
