#pragma once
// The recording journal (issue 18, "never lose work"): while the designer records, each step is
// one line appended to a file in the studio's recovery folder and handed to the OS at once, so a
// crash or a kill loses at most the step being written. The journal sits outside the undo
// stack; when a recording ends the studio turns it into an example and discards the journal.
//
// File: "styleirl-journal 1\n", the caller's header line (what the recording belongs to), then
// one line per step. Lines hold no '\n' or '\r'. A last line without its '\n' was cut off by a
// crash and is ignored on reading. While a writer is alive it holds FILE.lock (a QLockFile);
// a journal whose lock is free or stale (its process gone) was left behind by a dead run.

#include <QString>
#include <memory>
#include <string>
#include <vector>

#include "core/util/result.h"

class QFile;
class QLockFile;

namespace styleirl::studio {

class JournalWriter {
 public:
  // Creates a new journal in `folder` (made if missing), named recording-<time>-<pid>.journal,
  // takes its lock and writes the two header lines. `header` must be one line.
  static Result<std::unique_ptr<JournalWriter>> create(const QString& folder,
                                                       const std::string& header);
  ~JournalWriter();  // releases the lock and keeps the file (still recoverable)
  JournalWriter(const JournalWriter&) = delete;
  JournalWriter& operator=(const JournalWriter&) = delete;

  // Appends one step and flushes it to the OS before returning. A failure (full disk, a step
  // with a line break) leaves the lines written so far intact.
  Result<void> append(const std::string& step);
  // Removes the journal and its lock: the recording is safe elsewhere now.
  void discard();

  const QString& path() const { return path_; }
  int stepCount() const { return steps_; }

 private:
  JournalWriter() = default;
  QString path_;
  std::unique_ptr<QLockFile> lock_;
  std::unique_ptr<QFile> file_;
  int steps_ = 0;
};

struct JournalContents {
  std::string header;
  std::vector<std::string> steps;  // every complete step line, in order
  bool cut_off_tail = false;       // a partial last line was dropped
};

// Reads a journal; a file that is not one (or lost its header) gives a message naming it.
Result<JournalContents> readJournal(const QString& path);

struct AbandonedJournal {
  QString path;
  Result<JournalContents> contents;
};

// The journals in `folder` that no living writer holds: what a crashed run left behind, oldest
// first. Journals another running studio is writing are not listed. A missing folder lists none.
std::vector<AbandonedJournal> findAbandonedJournals(const QString& folder);

}  // namespace styleirl::studio
