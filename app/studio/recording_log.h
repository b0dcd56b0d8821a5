#pragma once
// What a recording writes to its journal (app/studio/input/recording_journal.h), and how a
// journal left by a crash becomes examples again (issue 18, "never lose work"). Lines are
// compact JSON objects; docs/input.md describes them:
//   header: {"recording": NAME, "project": PATH, "environment": ENV, "kind": "map",
//            "start": {"clip": ..., "x": ..., "z": ..., "heading_deg": ..., "direction_deg": ...}}
//   step:   {"k": 3, "clip": "walk:0", "state": 812, "dir_deg": 12.5,
//            "in": [x, y, speed, "jsr"]}  (held buttons: j jump, s stop, r run)
//           with "piece": {"clip": ..., "direction_deg": ...} where navigation's desired
//           direction changed and a new piece (example) starts.
// Recovery needs no MDP: the pieces are rebuilt from the header's start and the steps' clips.

#include <string>
#include <vector>

#include <QString>

#include "app/studio/recording.h"
#include "core/scenario/examples.h"
#include "core/util/result.h"

namespace styleirl::studio {

std::string journal_header(const Recording& rec, const std::string& name,
                           const QString& project_path);
std::string journal_step(const Recording& rec, const RecordedStep& step, int index);

struct RecoveredRecording {
  std::string name;         // the recording's name ("Recording 2")
  QString project;          // the project file it belonged to (empty: untitled)
  std::string environment;  // the environment's name
  std::vector<ScenarioExample> examples;
  int steps = 0;
};

// The examples a journal holds. A step line that cannot be read ends the recovery there (the
// steps before it are kept); a header that cannot be read is an error naming it.
Result<RecoveredRecording> recover_recording(const std::string& header,
                                             const std::vector<std::string>& steps);

}  // namespace styleirl::studio
