// The process launcher (apps/src/process.hpp) and the report's python figure
// drawer built on it.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <thread>

#include "temp_dir_test.hpp"
#include "bagnold/analysis/report.hpp"
#include "bagnold/analysis/result_file.hpp"
#include "figures.hpp"
#include "process.hpp"

namespace fs = std::filesystem;
using bagnold::apps::Launch;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

using Process = bagnold::testing::TempDirTest;

}  // namespace

// Arguments reach the program as they are: no shell re-reads quotes, spaces,
// $ or ; (the old shell command had to quote every one).
TEST_F(Process, ArgumentsArePassedVerbatimWithoutAShell) {
  Launch l;
  l.argv = {"printf", "%s|", "a b", "it's", "$HOME", "; rm -rf x", ""};
  l.stdout_file = (dir / "out.txt").string();
  const auto e = bagnold::apps::run(l);
  EXPECT_TRUE(e.ok()) << e.describe();
  EXPECT_EQ(slurp(dir / "out.txt"), "a b|it's|$HOME|; rm -rf x||");
}

TEST_F(Process, ExitStatusWorkingDirectoryAndMergedOutput) {
  Launch l;
  l.argv = {"/bin/sh", "-c", "pwd; echo to-stderr >&2; exit 3"};
  l.cwd = dir.string();
  l.stdout_file = l.stderr_file = (dir / "both.txt").string();
  const auto e = bagnold::apps::run(l);
  EXPECT_EQ(e.code, 3);
  EXPECT_EQ(e.signal, 0);
  EXPECT_FALSE(e.ok());
  EXPECT_EQ(e.describe(), "exit status 3");
  EXPECT_EQ(slurp(dir / "both.txt"), fs::canonical(dir).string() + "\nto-stderr\n");
}

TEST_F(Process, SeparateErrorFileAndSignalledExit) {
  Launch l;
  l.argv = {"/bin/sh", "-c", "echo out; echo err >&2; kill -KILL $$"};
  l.stdout_file = (dir / "out.txt").string();
  l.stderr_file = (dir / "err.txt").string();
  const auto e = bagnold::apps::run(l);
  EXPECT_EQ(e.signal, SIGKILL);
  EXPECT_EQ(e.code, -1);
  EXPECT_NE(e.describe().find("killed by signal 9"), std::string::npos) << e.describe();
  EXPECT_EQ(slurp(dir / "out.txt"), "out\n");
  EXPECT_EQ(slurp(dir / "err.txt"), "err\n");
}

// What cannot be started is an error naming the program and the cause, at
// once (not an exit status 127 found later).
TEST_F(Process, WhatCannotStartIsNamed) {
  auto message = [](Launch l) {
    try {
      bagnold::apps::spawn(l);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("started");
  };
  Launch missing;
  missing.argv = {"no-such-program-bagnold"};
  EXPECT_EQ(message(missing), "cannot start 'no-such-program-bagnold': not found on PATH");
  Launch not_exec;
  std::ofstream((dir / "plain.txt").string()) << "text\n";
  not_exec.argv = {(dir / "plain.txt").string()};
  EXPECT_NE(message(not_exec).find("Permission denied"), std::string::npos) << message(not_exec);
  Launch bad_cwd;
  bad_cwd.argv = {"true"};
  bad_cwd.cwd = (dir / "absent").string();
  EXPECT_NE(message(bad_cwd).find("in '" + bad_cwd.cwd + "': No such file or directory"), std::string::npos)
      << message(bad_cwd);
  Launch bad_out;
  bad_out.argv = {"true"};
  bad_out.stdout_file = (dir / "absent" / "out.txt").string();
  EXPECT_NE(message(bad_out).find("output file '" + bad_out.stdout_file + "'"), std::string::npos)
      << message(bad_out);
  EXPECT_EQ(bagnold::apps::find_program("sh").empty(), false);
  EXPECT_EQ(bagnold::apps::find_program("./x"), "./x");
}

// A stop signal that reaches the caller during run() is passed on to the
// program, whose end is waited for and reported as stopped_by; the caller's
// own handler is back afterwards.
TEST_F(Process, RunPassesAStopSignalOnAndReportsIt) {
  auto previous = std::signal(SIGTERM, SIG_IGN);
  Launch l;
  l.argv = {"/bin/sh", "-c", "echo started > started; exec sleep 30"};
  l.cwd = dir.string();
  std::thread stopper([&] {
    for (int i = 0; i < 200 && !fs::exists(dir / "started"); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(25));
    ::kill(::getpid(), SIGTERM);
  });
  const auto t0 = std::chrono::steady_clock::now();
  const auto e = bagnold::apps::run(l);
  stopper.join();
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(e.stopped_by, SIGTERM);
  EXPECT_EQ(e.signal, SIGTERM);
  EXPECT_LT(secs, 20.0);
  EXPECT_EQ(std::signal(SIGTERM, previous), SIG_IGN);
}

// With own_group the program leads a new process group (a campaign signals
// the group of a run: the run and the engine it started).
TEST_F(Process, OwnGroupAndInheritedDescriptor) {
  const int fd = ::open((dir / "lock").c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644);
  ASSERT_GE(fd, 0);
  Launch l;
  l.argv = {"/bin/sh", "-c", "cut -d' ' -f5 /proc/$$/stat; echo $$; [ -e /proc/self/fd/" + std::to_string(fd) +
                                 " ] && echo kept || echo closed"};
  l.own_group = true;
  l.inherit_fd = fd;
  l.stdout_file = (dir / "out.txt").string();
  const auto e = bagnold::apps::run(l);
  ::close(fd);
  ASSERT_TRUE(e.ok()) << e.describe() << slurp(dir / "out.txt");
  std::ifstream in(dir / "out.txt");
  std::string pgid, pid, kept;
  in >> pgid >> pid >> kept;
  EXPECT_EQ(pgid, pid);
  EXPECT_EQ(kept, "kept");
}

// With die_with_parent the program gets SIGTERM when its parent dies by
// kill -9: here the parent is a forked copy of this test.
TEST_F(Process, DiesWithItsParent) {
  const fs::path pidfile = dir / "child.pid";
  const pid_t parent = ::fork();
  ASSERT_GE(parent, 0);
  if (parent == 0) {
    Launch l;
    l.argv = {"/bin/sh", "-c", "echo $$ > child.pid.tmp && mv child.pid.tmp child.pid; exec sleep 60"};
    l.cwd = dir.string();
    l.die_with_parent = true;
    bagnold::apps::spawn(l);
    ::pause();
    _exit(0);
  }
  for (int i = 0; i < 400 && !fs::exists(pidfile); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(25));
  ASSERT_TRUE(fs::exists(pidfile));
  const pid_t child = std::stoi(slurp(pidfile));
  ::kill(parent, SIGKILL);
  ::waitpid(parent, nullptr, 0);
  bool gone = false;
  for (int i = 0; i < 400 && !gone; ++i) {
    gone = ::kill(child, 0) != 0;
    if (!gone) std::this_thread::sleep_for(std::chrono::milliseconds(25));
  }
  if (!gone) ::kill(child, SIGKILL);
  EXPECT_TRUE(gone) << "the program outlived its parent";
}

// The report's drawer runs analysis/plots/figures.py on a real summary.h5.
TEST_F(Process, PythonFiguresDrawTheReportsFigures) {
  {
    bagnold::analysis::ResultWriter w((dir / "chute.h5").string(), "chute");
    w.set_status(bagnold::schema::Status::steady);
    w.parameter("engine", std::string("lammps"));
    w.parameter("theta", 24.0);
    w.parameter("kn", 2e5);
    for (const auto& [k, v] : std::vector<std::pair<const char*, double>>{
             {"phi", 0.56}, {"Byy", 100}, {"Byy_err", 2}, {"Bxx", 100}, {"Bxx_err", 2}, {"Bzz", 90}, {"Bzz_err", 2},
             {"Bxy", 44.5}, {"Bxy_err", 1}, {"Z", 1.3}, {"Z_err", 0.01}, {"force_ratio", 0.25},
             {"force_ratio_err", 0.005}, {"tan_theta_check", 1.0}, {"tan_theta_check_err", 0.01}})
      w.summary(k, v);
    w.commit();
  }
  bagnold::analysis::ReportOptions o;
  o.dir = dir.string();
  o.draw_figures = bagnold::apps::python_figures();
  const auto files = bagnold::analysis::write_report(o);
  EXPECT_EQ(files.figure_warning, "");
  EXPECT_EQ(files.figures.size(), 9u);  // figures.py draws nine (its docstring lists them)
  for (const auto& f : files.figures) EXPECT_GT(fs::file_size(f), 1000u) << f;
  // A script that is not there is a warning, not a crash, and the tables stand.
  o.draw_figures = bagnold::apps::python_figures("/usr/bin/python3", (dir / "absent.py").string());
  const auto without = bagnold::analysis::write_report(o);
  EXPECT_NE(without.figure_warning.find("figure script not found"), std::string::npos) << without.figure_warning;
  EXPECT_TRUE(fs::exists(without.report_md));
  o.draw_figures = bagnold::apps::python_figures("no-such-python-bagnold");
  EXPECT_NE(bagnold::analysis::write_report(o).figure_warning.find("cannot start 'no-such-python-bagnold'"),
            std::string::npos);
}
