#include "app/import_helper/import_helper.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

namespace styleirl::import_helper {

namespace {

constexpr size_t kMaxCapture = size_t{1} << 20;  // of each of the child's stdout and stderr

struct Pipe {
  int fd[2] = {-1, -1};
  bool open() { return pipe2(fd, O_CLOEXEC) == 0; }
  void close_all() {
    for (int& f : fd) {
      if (f >= 0) ::close(f);
      f = -1;
    }
  }
};

// In the child: limits, redirections, exec. Only async-signal-safe calls after fork().
[[noreturn]] void exec_child(const std::vector<char*>& argv, Pipe& out, Pipe& err,
                             uint64_t memory_limit) {
  const rlimit limit{memory_limit, memory_limit};
  setrlimit(RLIMIT_AS, &limit);
  const rlimit no_core{0, 0};
  setrlimit(RLIMIT_CORE, &no_core);
  dup2(out.fd[1], STDOUT_FILENO);
  dup2(err.fd[1], STDERR_FILENO);
  execv(argv[0], argv.data());
  _exit(127);
}

// Reads both pipes until the child closes them or the deadline passes; false on timeout.
bool collect(int out_fd, int err_fd, double timeout_s, std::string& out, std::string& err) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  pollfd fds[2] = {{out_fd, POLLIN, 0}, {err_fd, POLLIN, 0}};
  std::string* sinks[2] = {&out, &err};
  int open = 2;
  char buf[65536];
  while (open > 0) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    const int n = poll(fds, 2, static_cast<int>(std::min<int64_t>(left.count(), 1000)));
    if (n < 0 && errno != EINTR) return true;
    for (int k = 0; k < 2 && n > 0; ++k) {
      if (fds[k].fd < 0 || fds[k].revents == 0) continue;
      const ssize_t got = read(fds[k].fd, buf, sizeof buf);
      if (got <= 0) {
        fds[k].fd = -1;
        --open;
      } else if (sinks[k]->size() < kMaxCapture) {
        sinks[k]->append(buf, static_cast<size_t>(got));
      }
    }
  }
  return true;
}

std::string first_line(const std::string& text) {
  std::string line = text.substr(0, text.find('\n'));
  if (line.size() > 600) line = line.substr(0, 600) + "...";
  return line;
}

// The child's error line without its "styleirl motion import: " prefix.
std::string child_error(const std::string& file, const std::string& err, int code) {
  std::string line = first_line(err);
  const std::string prefix = "styleirl motion import: ";
  if (line.rfind(prefix, 0) == 0) line = line.substr(prefix.size());
  if (line.empty()) line = "the importer failed with exit status " + std::to_string(code);
  if (line.rfind(file + ": ", 0) != 0) line = file + ": " + line;
  return line;
}

}  // namespace

HelperResult import_in_helper(const std::string& file, const std::string& out_bvh,
                              const HelperOptions& options) {
  HelperResult result;
  if (options.command.empty()) {
    result.error = file + ": the importer could not be started: no command given";
    return result;
  }
  std::vector<std::string> args = options.command;
  for (const std::string& a :
       {std::string("motion"), std::string("import"), file, std::string("--out"), out_bvh}) {
    args.push_back(a);
  }
  args.insert(args.end(), options.extra_args.begin(), options.extra_args.end());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  Pipe out, err;
  if (!out.open() || !err.open()) {
    result.error = file + ": the importer could not be started: " + std::strerror(errno);
    out.close_all();
    err.close_all();
    return result;
  }
  const pid_t pid = fork();
  if (pid == 0) exec_child(argv, out, err, options.memory_limit_bytes);
  ::close(out.fd[1]);
  ::close(err.fd[1]);
  out.fd[1] = err.fd[1] = -1;
  if (pid < 0) {
    result.error = file + ": the importer could not be started: " + std::strerror(errno);
    out.close_all();
    err.close_all();
    return result;
  }
  std::string child_out, child_err;
  const bool finished = collect(out.fd[0], err.fd[0], options.timeout_s, child_out, child_err);
  if (!finished) kill(pid, SIGKILL);
  out.close_all();
  err.close_all();
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!finished) {
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%g", options.timeout_s);
    result.error = file + ": the importer took longer than " + seconds + " s and was stopped";
  } else if (WIFSIGNALED(status)) {
    result.error = file + ": the importer crashed (" + strsignal(WTERMSIG(status)) +
                   "); the file is probably malformed";
  } else if (WIFEXITED(status) && WEXITSTATUS(status) == 127 && child_out.empty() &&
             child_err.empty()) {
    result.error = file + ": the importer could not be started: cannot run " + options.command[0];
  } else if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const std::string line = child_error(file, child_err, WEXITSTATUS(status));
    result.error = line.find("out of memory") != std::string::npos
                       ? file + ": the importer ran out of its " +
                             std::to_string(options.memory_limit_bytes >> 20) + " MiB of memory"
                       : line;
  } else {
    result.ok = true;
    result.report = first_line(child_out);
  }
  return result;
}

}  // namespace styleirl::import_helper
