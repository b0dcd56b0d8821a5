// A child process for the journal's kill test: journal_writer_helper FOLDER appends steps
// "step N <padding>" to a new journal in FOLDER for ever, and after each append returns writes
// "N\n" to standard output, so the parent knows which steps were acknowledged when it kills it.
#include <unistd.h>

#include <cstdio>
#include <string>

#include "app/studio/input/recording_journal.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: journal_writer_helper FOLDER\n");
    return 2;
  }
  auto writer = styleirl::studio::JournalWriter::create(argv[1], "kill-test");
  if (!writer.ok()) {
    std::fprintf(stderr, "%s\n", writer.error().c_str());
    return 1;
  }
  const std::string padding(3000, 'x');
  for (long n = 0;; ++n) {
    if (auto appended = (*writer)->append("step " + std::to_string(n) + " " + padding); !appended) {
      std::fprintf(stderr, "%s\n", appended.error().c_str());
      return 1;
    }
    const std::string ack = std::to_string(n) + "\n";
    if (write(STDOUT_FILENO, ack.data(), ack.size()) < 0) return 1;
  }
}
