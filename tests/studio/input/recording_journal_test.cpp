// The recording journal: one line per step, a cut-off tail ignored on reading, and a journal
// left by a process killed with SIGKILL found by the recovery scan with all but at most the
// step in progress.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <catch2/catch.hpp>
#include <climits>

#include "app/studio/input/recording_journal.h"

using namespace styleirl::studio;

TEST_CASE("journal: steps written are read back in order", "[input][journal]") {
  QTemporaryDir dir;
  const QString folder = dir.filePath(QStringLiteral("recovery/nested"));  // made on demand
  auto writer = JournalWriter::create(folder, R"({"project":"a.styleirl"})");
  REQUIRE(writer.ok());
  for (int i = 0; i < 5; ++i) REQUIRE((*writer)->append("step " + std::to_string(i)));
  CHECK((*writer)->stepCount() == 5);
  // Each step is on disk at once, while the writer is still open.
  auto contents = readJournal((*writer)->path());
  REQUIRE(contents.ok());
  CHECK(contents->header == R"({"project":"a.styleirl"})");
  CHECK(contents->steps ==
        std::vector<std::string>{"step 0", "step 1", "step 2", "step 3", "step 4"});
  CHECK_FALSE(contents->cut_off_tail);
  // A step with a line break is refused and changes nothing.
  CHECK_FALSE((*writer)->append("two\nlines"));
  CHECK(readJournal((*writer)->path())->steps.size() == 5);
  CHECK_FALSE(JournalWriter::create(folder, "a\nb").ok());
}

TEST_CASE("journal: a recovery folder that cannot be made is named", "[input][journal]") {
  QTemporaryDir dir;
  const QString file = dir.filePath(QStringLiteral("plain-file"));
  QFile plain(file);
  REQUIRE(plain.open(QIODevice::WriteOnly));
  plain.close();
  auto writer = JournalWriter::create(file + QStringLiteral("/recovery"), "h");
  REQUIRE_FALSE(writer.ok());
  CHECK(writer.error() == "cannot make the recovery folder " + file.toStdString() + "/recovery");
}

TEST_CASE("journal: a line cut mid-way is dropped, every complete line kept", "[input][journal]") {
  QTemporaryDir dir;
  QString path;
  {
    auto writer = JournalWriter::create(dir.path(), "h");
    REQUIRE(writer.ok());
    for (int i = 0; i < 4; ++i) REQUIRE((*writer)->append("step " + std::to_string(i) + " abc"));
    path = (*writer)->path();
  }
  QFile file(path);
  const qint64 whole = file.size();
  REQUIRE(file.resize(whole - 4));  // cut "abc\n" of the last step to "step 3 "
  auto contents = readJournal(path);
  REQUIRE(contents.ok());
  CHECK(contents->steps == std::vector<std::string>{"step 0 abc", "step 1 abc", "step 2 abc"});
  CHECK(contents->cut_off_tail);
  // Cut right after a line's '\n': nothing is lost and nothing flagged.
  REQUIRE(file.resize(whole - static_cast<qint64>(std::string("step 3 abc\n").size())));
  contents = readJournal(path);
  REQUIRE(contents.ok());
  CHECK(contents->steps.size() == 3);
  CHECK_FALSE(contents->cut_off_tail);
}

TEST_CASE("journal: a file that is not a journal is named", "[input][journal]") {
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("x.journal"));
  QFile file(path);
  REQUIRE(file.open(QIODevice::WriteOnly));
  file.write("hello\nworld\n");
  file.close();
  auto contents = readJournal(path);
  REQUIRE_FALSE(contents.ok());
  CHECK(contents.error() ==
        path.toStdString() + " is not a recording journal (no \"styleirl-journal 1\" header)");
  auto missing = readJournal(dir.filePath(QStringLiteral("none.journal")));
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.error().find("none.journal") != std::string::npos);
}

TEST_CASE("journal: the recovery scan skips journals a living writer holds", "[input][journal]") {
  QTemporaryDir dir;
  CHECK(findAbandonedJournals(dir.filePath(QStringLiteral("missing"))).empty());
  auto live = JournalWriter::create(dir.path(), "live");
  REQUIRE(live.ok());
  REQUIRE((*live)->append("one"));
  CHECK(findAbandonedJournals(dir.path()).empty());
  const QString path = (*live)->path();
  live->reset();  // closed without discard: a journal left behind
  auto found = findAbandonedJournals(dir.path());
  REQUIRE(found.size() == 1);
  CHECK(found[0].path == path);
  REQUIRE(found[0].contents.ok());
  CHECK(found[0].contents->steps == std::vector<std::string>{"one"});
  // Discarding removes the journal and its lock.
  auto again = JournalWriter::create(dir.path(), "again");
  REQUIRE(again.ok());
  (*again)->discard();
  CHECK_FALSE(QFile::exists((*again)->path()));
  CHECK_FALSE(QFile::exists((*again)->path() + QStringLiteral(".lock")));
  CHECK(findAbandonedJournals(dir.path()).size() == 1);
}

namespace {

// The number of steps the helper's output acknowledges ("N\n" after step N is on disk).
long acknowledgedIn(const std::string& buffer) {
  const auto end = buffer.rfind('\n');
  if (end == std::string::npos) return 0;
  const auto start = end == 0 ? std::string::npos : buffer.rfind('\n', end - 1);
  return std::stol(buffer.substr(start == std::string::npos ? 0 : start + 1)) + 1;
}

// Reads the helper's output until it acknowledges `count` steps or closes.
long readAcks(int fd, std::string& buffer, long count) {
  char chunk[4096];
  while (acknowledgedIn(buffer) < count) {
    const ssize_t got = read(fd, chunk, sizeof chunk);
    if (got <= 0) break;
    buffer.append(chunk, static_cast<std::size_t>(got));
  }
  return acknowledgedIn(buffer);
}

}  // namespace

TEST_CASE("journal: a writer killed with SIGKILL leaves all but at most the step in progress",
          "[input][journal]") {
  QTemporaryDir dir;
  const std::string folder = dir.path().toStdString();
  int fds[2];
  REQUIRE(pipe(fds) == 0);
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    dup2(fds[1], STDOUT_FILENO);
    close(fds[0]);
    execl(STYLEIRL_JOURNAL_HELPER, STYLEIRL_JOURNAL_HELPER, folder.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  close(fds[1]);
  std::string buffer;
  REQUIRE(readAcks(fds[0], buffer, 200) >= 200);
  CHECK(findAbandonedJournals(dir.path()).empty());  // the child is alive and holds its lock
  REQUIRE(kill(child, SIGKILL) == 0);
  int status = 0;
  REQUIRE(waitpid(child, &status, 0) == child);
  REQUIRE(WIFSIGNALED(status));
  REQUIRE(WTERMSIG(status) == SIGKILL);
  const long acknowledged = readAcks(fds[0], buffer, LONG_MAX);  // what it said before dying
  close(fds[0]);

  auto found = findAbandonedJournals(dir.path());
  REQUIRE(found.size() == 1);
  REQUIRE(found[0].contents.ok());
  const auto& steps = found[0].contents->steps;
  CHECK(found[0].contents->header == "kill-test");
  INFO("acknowledged " << acknowledged << ", in the journal " << steps.size());
  CHECK(static_cast<long>(steps.size()) >= acknowledged);
  CHECK(static_cast<long>(steps.size()) <= acknowledged + 1);
  const std::string padding(3000, 'x');
  for (std::size_t i = 0; i < steps.size(); ++i) {
    REQUIRE(steps[i] == "step " + std::to_string(i) + " " + padding);
  }
}
