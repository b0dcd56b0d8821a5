#include "app/cli/isolated_import.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>

namespace styleirl::cli {

namespace {

// In the child: runs the work, writes 'T' and the take file, or 'E' and the error line, and
// exits without running the parent's atexit handlers or flushing its stdio buffers.
[[noreturn]] void run_in_child(int fd, const std::function<Result<TakeFile>()>& work) {
  // A crash ends the child by its signal, for the parent to see, whatever handlers the parent
  // installed (a test framework's, a sanitizer's).
  for (const int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) std::signal(sig, SIG_DFL);
  Result<TakeFile> t = work();
  std::string bytes(1, t ? 'T' : 'E');
  bytes += t ? write_take(t->motion, t->report) : t.error();
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) _exit(3);
    done += static_cast<size_t>(n);
  }
  _exit(0);
}

std::string read_all(int fd) {
  std::string bytes;
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    bytes.append(buf, static_cast<size_t>(n));
  }
  return bytes;
}

}  // namespace

Result<TakeFile> take_from_child(const std::string& path,
                                 const std::function<Result<TakeFile>()>& work) {
  int fd[2];
  if (pipe2(fd, O_CLOEXEC) != 0) {
    return Error{path + ": the importer could not be started: " + std::strerror(errno)};
  }
  const pid_t pid = fork();
  if (pid == 0) {
    close(fd[0]);
    run_in_child(fd[1], work);
  }
  close(fd[1]);
  if (pid < 0) {
    close(fd[0]);
    return Error{path + ": the importer could not be started: " + std::strerror(errno)};
  }
  const std::string bytes = read_all(fd[0]);
  close(fd[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFSIGNALED(status)) {
    return Error{path + ": the importer crashed (" + strsignal(WTERMSIG(status)) +
                 "); the file is probably malformed"};
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || bytes.empty()) {
    return Error{path + ": the importer failed with exit status " +
                 std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1)};
  }
  if (bytes[0] == 'E') return Error{bytes.substr(1)};
  return read_take(std::string_view(bytes).substr(1), path);
}

Result<Motion> load_motion_isolated(const std::string& path, const ImportOptions& import,
                                    const NormalizeOptions& normalize, NormalizeReport* report) {
  Result<TakeFile> take = take_from_child(path, [&]() -> Result<TakeFile> {
    TakeFile t;
    Result<Motion> m = load_motion(path, import, normalize, &t.report);
    if (!m) return Error{m.error()};
    t.motion = std::move(*m);
    return t;
  });
  if (!take) return Error{take.error()};
  if (report) *report = take->report;
  return std::move(take->motion);
}

LibraryOptions isolated(LibraryOptions options) {
  options.load = [import = options.import, normalize = options.normalize](const std::string& file,
                                                                          NormalizeReport& report) {
    return load_motion_isolated(file, import, normalize, &report);
  };
  return options;
}

}  // namespace styleirl::cli
