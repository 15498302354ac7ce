#include "bench/io/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <thread>

#include "reasoning/text.h"

extern char** environ;

namespace pegaso::io {
namespace {

namespace fs = std::filesystem;

// An open file descriptor, closed when it goes out of scope.
struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

void openFd(Fd& f, const fs::path& p, int flags) {
  f.fd = ::open(p.c_str(), flags | O_CLOEXEC, 0644);
  if (f.fd < 0) throw std::runtime_error(p.string() + ": " + std::strerror(errno));
}

// The parent's environment with `set` added, each replacing a variable of its name.
std::vector<std::string> environment(const std::vector<std::string>& set) {
  std::vector<std::string> out;
  for (char** e = environ; *e; ++e) {
    const std::string entry = *e;
    const std::string name = entry.substr(0, entry.find('=') + 1);
    bool replaced = false;
    for (const std::string& s : set) replaced = replaced || s.rfind(name, 0) == 0;
    if (!replaced) out.push_back(entry);
  }
  out.insert(out.end(), set.begin(), set.end());
  return out;
}

std::vector<char*> pointers(std::vector<std::string>& strings) {
  std::vector<char*> out;
  for (std::string& s : strings) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

ChildStatus statusOf(int status) {
  if (WIFEXITED(status)) return {ChildStatus::Kind::kExited, WEXITSTATUS(status)};
  return {ChildStatus::Kind::kSignalled, WTERMSIG(status)};
}

// Waits for `pid` until the deadline, then kills it.
ChildStatus await(pid_t pid, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  int status = 0;
  while (true) {
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid) return statusOf(status);
    if (r < 0 && errno != EINTR)
      throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
      return {ChildStatus::Kind::kTimedOut, static_cast<int>(timeout.count())};
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

}  // namespace

std::optional<fs::path> findOnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (!path || !*path || program.empty() || program.find('/') != std::string::npos) return {};
  const std::string dirs = path;
  for (size_t from = 0; from <= dirs.size();) {
    size_t to = dirs.find(':', from);
    if (to == std::string::npos) to = dirs.size();
    const fs::path dir = to == from ? fs::path(".") : fs::path(dirs.substr(from, to - from));
    std::error_code ec;
    const fs::path candidate = fs::absolute(dir / program, ec);
    if (!ec && fs::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0)
      return candidate;
    from = to + 1;
  }
  return {};
}

std::string ChildStatus::describe() const {
  switch (kind) {
    case Kind::kExited:
      return "exited with status " + std::to_string(code);
    case Kind::kSignalled:
      return "was killed by signal " + std::to_string(code);
    case Kind::kTimedOut:
      break;
  }
  return "ran past its " + significant(code / 1000.0, 6) + " s and was killed";
}

ChildStatus runChild(const ChildRun& run) {
  Fd in, out, err;
  openFd(in, "/dev/null", O_RDONLY);
  openFd(out, run.out, O_WRONLY | O_CREAT | O_TRUNC);
  openFd(err, run.err, O_WRONLY | O_CREAT | O_TRUNC);
  // Everything the child needs is made before fork: after it, in a process
  // that may have had threads, the child makes only system calls.
  std::vector<std::string> argv{run.program.filename().string()};
  argv.insert(argv.end(), run.args.begin(), run.args.end());
  std::vector<std::string> envp = environment(run.env);
  std::vector<char*> argp = pointers(argv), envpp = pointers(envp);
  const std::string program = run.program.string(), cwd = run.cwd.string();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    if (::dup2(in.fd, 0) < 0 || ::dup2(out.fd, 1) < 0 || ::dup2(err.fd, 2) < 0 ||
        ::chdir(cwd.c_str()) < 0)
      ::_exit(126);
    ::execve(program.c_str(), argp.data(), envpp.data());
    ::_exit(127);
  }
  return await(pid, run.timeout);
}

}  // namespace pegaso::io
