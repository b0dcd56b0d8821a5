#pragma once
// import_in_helper: imports a motion file in a child process, so that whatever a hostile file
// does to a third-party parser (a crash, a hang, memory without end) ends only the child. The
// child is the command-line tool's `motion import FILE --out OUT.bvh` (app/cli); the caller
// then reads OUT.bvh, our own writer's BVH, through the strict BVH check.
//
// Core-free on purpose (only the C++ library and POSIX): the studio links it without pulling
// Assimp into its own process. Blocking: call it from a worker thread, not the UI thread.
//
// Every failure is one line that starts with the file's path: the child's own error line, or
// "PATH: the importer crashed (Segmentation fault)", "PATH: the importer took longer than 60 s
// and was stopped", "PATH: the importer ran out of its 4096 MiB of memory", "PATH: the
// importer could not be started: ...".

#include <cstdint>
#include <string>
#include <vector>

namespace styleirl::import_helper {

struct HelperOptions {
  // The program and its first arguments; "motion", "import", FILE, "--out", OUT and
  // extra_args are appended. Usually {path of the styleirl executable}.
  std::vector<std::string> command;
  std::vector<std::string> extra_args;              // e.g. {"--units", "cm"}
  double timeout_s = 60;                            // wall time before the child is killed
  uint64_t memory_limit_bytes = uint64_t{4} << 30;  // the child's address space (RLIMIT_AS)
};

struct HelperResult {
  bool ok = false;
  std::string report;  // on success: the child's JSON line (joints, frames, fps, warnings)
  std::string error;   // on failure: one line naming the file
};

HelperResult import_in_helper(const std::string& file, const std::string& out_bvh,
                              const HelperOptions& options);

}  // namespace styleirl::import_helper
