#pragma once
// The one way bagnold starts another program (an engine, mpirun, a campaign's
// run, python for the figures): an argument vector, never a shell string, so
// no path or value is ever re-read by a shell; the outcome as an exit code or
// the signal that ended it.
#include <sys/types.h>

#include <string>
#include <vector>

namespace bagnold::apps {

struct Launch {
  std::vector<std::string> argv;  // argv[0]: a path, or a name looked up on PATH
  std::string cwd;                // "" = the caller's
  std::string stdout_file;        // "" = the caller's stdout
  std::string stderr_file;        // "" = the caller's stderr; == stdout_file: both into one file
  // Its own process group, so that a signal sent to the group reaches the
  // program and whatever it starts (a campaign stops a run and its engine).
  bool own_group = false;
  // SIGTERM to the program when the caller dies, by kill -9 too: no engine
  // outlives the bagnold that started it.
  bool die_with_parent = false;
  int inherit_fd = -1;  // a close-on-exec descriptor the program keeps (a run lock)
};

struct Exit {
  int code = -1;       // exit status; -1 when ended by a signal
  int signal = 0;      // the signal that ended it, or 0
  int stopped_by = 0;  // run(): SIGINT, SIGTERM or SIGHUP that reached the caller and was passed on
  bool ok() const { return code == 0; }
  std::string describe() const;  // "exit status 3", "killed by signal 9 (Killed)"
};

// Starts the program and returns its pid at once. A program that cannot be
// started (not found, not executable, cwd or an output file not usable) is a
// std::runtime_error naming it and the cause: the child reports its failure
// through a close-on-exec pipe before exec, so it never shows up later as an
// unexplained exit status 127.
pid_t spawn(const Launch& launch);

// The outcome of a waitpid status.
Exit exit_of(int wstatus);

// Waits for pid to end (EINTR is retried).
Exit wait_for(pid_t pid);

// spawn, then wait. SIGINT, SIGTERM and SIGHUP that reach the caller meanwhile
// are passed on to the program (to its group with own_group) and the caller
// waits for it to end; Exit::stopped_by names the first of them, so the
// caller can stop cleanly (no result file) instead of dying with the program
// still running. The caller's handlers come back afterwards.
Exit run(const Launch& launch);

// argv[0] resolved on PATH as execvp would (done before fork: the search
// allocates). Unchanged when it holds a '/'; "" when nothing on PATH matches.
std::string find_program(const std::string& name);

// This executable (/proc/self/exe), or "bagnold" (from PATH) if unknown.
std::string self_executable();

}  // namespace bagnold::apps
