#include "process.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include <fmt/core.h>

namespace bagnold::apps {

namespace {

// What the child tells the parent before exec, when a step fails: which step
// and errno. Nothing arrives (EOF) when exec succeeded.
struct ChildFailure {
  int step;
  int err;
};
enum Step { kChdir = 1, kStdout, kStderr, kExec, kParentGone };

void report_and_exit(int fd, int step) {
  const ChildFailure f{step, errno};
  (void)!::write(fd, &f, sizeof f);
  _exit(127);
}

int open_output(const std::string& path) {
  return ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
}

}  // namespace

std::string Exit::describe() const {
  if (signal) return fmt::format("killed by signal {} ({})", signal, strsignal(signal));
  return fmt::format("exit status {}", code);
}

std::string find_program(const std::string& name) {
  if (name.empty() || name.find('/') != std::string::npos) return name;
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/local/bin:/usr/bin:/bin";
  for (std::size_t start = 0; start <= dirs.size();) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string dir = end > start ? dirs.substr(start, end - start) : ".";
    const std::string candidate = dir + "/" + name;
    struct stat st {};
    if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(candidate.c_str(), X_OK) == 0)
      return candidate;
    start = end + 1;
  }
  return "";
}

pid_t spawn(const Launch& l) {
  if (l.argv.empty()) throw std::invalid_argument("spawn: empty argument vector");
  const std::string program = find_program(l.argv[0]);
  if (program.empty()) throw std::runtime_error(fmt::format("cannot start '{}': not found on PATH", l.argv[0]));
  // Everything the child touches is prepared here: between fork and exec only
  // async-signal-safe calls (the caller may have threads).
  std::vector<char*> argv;
  for (const auto& a : l.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const bool merged = !l.stderr_file.empty() && l.stderr_file == l.stdout_file;
  int pipefd[2];
  if (::pipe2(pipefd, O_CLOEXEC) != 0) throw std::runtime_error("cannot start '" + l.argv[0] + "': pipe failed");
  sigset_t all, old;
  sigfillset(&all);
  // No handler of ours may run in the child before exec resets them.
  pthread_sigmask(SIG_SETMASK, &all, &old);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(pipefd[0]);
    const int fd = pipefd[1];
    for (int sig = 1; sig < NSIG; ++sig)
      if (sig != SIGKILL && sig != SIGSTOP) std::signal(sig, SIG_DFL);
    if (l.own_group) ::setpgid(0, 0);
    if (l.die_with_parent) {
      ::prctl(PR_SET_PDEATHSIG, SIGTERM);
      if (::getppid() != parent) report_and_exit(fd, kParentGone);
    }
    sigset_t none;
    sigemptyset(&none);
    pthread_sigmask(SIG_SETMASK, &none, nullptr);
    if (!l.cwd.empty() && ::chdir(l.cwd.c_str()) != 0) report_and_exit(fd, kChdir);
    if (!l.stdout_file.empty()) {
      const int out = open_output(l.stdout_file);
      if (out < 0 || ::dup2(out, STDOUT_FILENO) < 0) report_and_exit(fd, kStdout);
    }
    if (merged) {
      if (::dup2(STDOUT_FILENO, STDERR_FILENO) < 0) report_and_exit(fd, kStderr);
    } else if (!l.stderr_file.empty()) {
      const int err = open_output(l.stderr_file);
      if (err < 0 || ::dup2(err, STDERR_FILENO) < 0) report_and_exit(fd, kStderr);
    }
    if (l.inherit_fd >= 0) ::fcntl(l.inherit_fd, F_SETFD, 0);
    ::execv(program.c_str(), argv.data());
    report_and_exit(fd, kExec);
  }
  const int fork_errno = errno;
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  ::close(pipefd[1]);
  if (pid < 0) {
    ::close(pipefd[0]);
    throw std::runtime_error(fmt::format("cannot start '{}': fork failed ({})", l.argv[0], std::strerror(fork_errno)));
  }
  // Also here: the group must exist before the caller may signal it.
  if (l.own_group) ::setpgid(pid, pid);
  ChildFailure f{};
  ssize_t got;
  while ((got = ::read(pipefd[0], &f, sizeof f)) < 0 && errno == EINTR) {
  }
  ::close(pipefd[0]);
  if (got == static_cast<ssize_t>(sizeof f)) {
    int wstatus;
    while (::waitpid(pid, &wstatus, 0) < 0 && errno == EINTR) {
    }
    const char* cause = std::strerror(f.err);
    switch (f.step) {
      case kChdir: throw std::runtime_error(fmt::format("cannot start '{}' in '{}': {}", l.argv[0], l.cwd, cause));
      case kStdout:
        throw std::runtime_error(fmt::format("cannot start '{}': output file '{}': {}", l.argv[0], l.stdout_file, cause));
      case kStderr:
        throw std::runtime_error(fmt::format("cannot start '{}': error file '{}': {}", l.argv[0], l.stderr_file, cause));
      case kParentGone: throw std::runtime_error(fmt::format("cannot start '{}': its parent ended", l.argv[0]));
      default: throw std::runtime_error(fmt::format("cannot start '{}' ({}): {}", l.argv[0], program, cause));
    }
  }
  return pid;
}

Exit exit_of(int wstatus) {
  Exit e;
  if (WIFEXITED(wstatus)) e.code = WEXITSTATUS(wstatus);
  if (WIFSIGNALED(wstatus)) e.signal = WTERMSIG(wstatus);
  return e;
}

Exit wait_for(pid_t pid) {
  int wstatus = 0;
  while (::waitpid(pid, &wstatus, 0) < 0)
    if (errno != EINTR) throw std::runtime_error(fmt::format("waitpid({}) failed: {}", pid, std::strerror(errno)));
  return exit_of(wstatus);
}

namespace {

volatile std::sig_atomic_t g_target = 0;   // pid, or -pgid with own_group
volatile std::sig_atomic_t g_stopped = 0;  // the first stop signal received

extern "C" void pass_on(int sig) {
  if (!g_stopped) g_stopped = sig;
  if (g_target) ::kill(static_cast<pid_t>(g_target), sig);
}

constexpr int kStopSignals[] = {SIGINT, SIGTERM, SIGHUP};

}  // namespace

Exit run(const Launch& l) {
  struct sigaction sa {}, old[3];
  sa.sa_handler = pass_on;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  g_target = 0;
  g_stopped = 0;
  // Installed before the child exists, with the target set once it does: a
  // signal in between is remembered and passed on right after.
  for (int k = 0; k < 3; ++k) sigaction(kStopSignals[k], &sa, &old[k]);
  struct Restore {
    struct sigaction* old;
    ~Restore() {
      g_target = 0;
      for (int k = 0; k < 3; ++k) sigaction(kStopSignals[k], &old[k], nullptr);
    }
  } restore{old};
  const pid_t pid = spawn(l);
  g_target = l.own_group ? -pid : pid;
  if (g_stopped) ::kill(static_cast<pid_t>(g_target), g_stopped);
  Exit e = wait_for(pid);
  e.stopped_by = g_stopped;
  return e;
}

std::string self_executable() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("bagnold") : p.string();
}

}  // namespace bagnold::apps
