// bagnold: kinetic theory vs dense granular flow. Each subcommand registers
// itself (commands.hpp); this file only owns the top-level app and the
// mapping of errors to exit codes: 0 ok, 2 bad input, 128 + N when stopped
// by signal N, 1 anything else (a failed run, a file that could not be written).
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <stdexcept>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include "bagnold/analysis/result_file.hpp"
#include "bagnold/theory/error.hpp"
#include "campaign.hpp"
#include "cli_support.hpp"
#include "commands.hpp"

namespace {

// A run that launched an engine (mpirun, LAMMPS) stops it too: as the leader
// of its process group (a campaign's run, or a shell's job) bagnold passes
// SIGTERM/SIGHUP to the whole group before it ends by the same signal.
extern "C" void stop_with_group(int sig) {
  std::signal(sig, SIG_DFL);
  if (getpgrp() == getpid()) ::kill(0, sig);
  ::raise(sig);
}

// The last word on stderr: never throws (fmt::print would, when stderr is a
// log on a full disk, and a throw here ends in abort() and a core).
void say(const char* what, const char* message) {
  std::fprintf(stderr, "bagnold: %s %s\n", what, message);
}

}  // namespace

int main(int argc, char** argv) {
  std::signal(SIGTERM, stop_with_group);
  std::signal(SIGHUP, stop_with_group);
  // A file-size limit (ulimit -f) is a write that fails with "File too large",
  // named like a full disk, never a kill by SIGXFSZ with a core and no message.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"bagnold: does kinetic theory hold for dense granular flow?\n"
               "Three routes to the Bagnold coefficients B_ij = sigma_ij/gammadot^2:\n"
               "theory (this library), event-driven hard spheres, LAMMPS chute flows."};
  app.set_version_flag("--version", std::string("bagnold ") + BAGNOLD_VERSION);
  app.require_subcommand(1);
  bagnold::apps::register_theory(app);
  bagnold::apps::register_contact(app);
  bagnold::apps::register_chute(app);
  bagnold::apps::register_ed(app);
  bagnold::apps::register_shear(app);
  bagnold::apps::register_report(app);
  bagnold::apps::register_campaign(app);
  bagnold::apps::register_validate(app);

  // An unknown first word is named, with the valid subcommands (CLI11 would
  // only say that a subcommand is required).
  if (argc > 1 && argv[1][0] == '-') {
    const std::string a = argv[1];
    if (a != "-h" && a != "--help" && a != "--version") {
      fmt::print(stderr, "bagnold: error: unknown option '{}' (before the subcommand only --help and --version; "
                         "see bagnold --help)\n", a);
      return 2;
    }
  }
  if (argc > 1 && argv[1][0] != '-') {
    std::string valid;
    bool known = false;
    for (const auto* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
      known = known || sub->get_name() == argv[1];
      valid += (valid.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      fmt::print(stderr, "bagnold: error: unknown subcommand '{}' (valid: {})\n", argv[1], valid);
      return 2;
    }
  }
  // `bagnold shear --engine ed ...` runs `bagnold ed ...`, options and output alike.
  std::vector<std::string> args(argv, argv + argc);
  args = bagnold::apps::shear_engine_ed_arguments(args);
  std::vector<char*> routed;
  for (auto& a : args) routed.push_back(a.data());
  argc = static_cast<int>(routed.size());
  argv = routed.data();
  try {
    app.parse(argc, argv);
  } catch (const bagnold::apps::Interrupted& e) {
    say("stopped by", strsignal(e.signal));
    return 128 + e.signal;
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();  // a command that ran and reports failure (e.g. a failed run)
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const bagnold::theory::InvalidInput& e) {
    say("error:", e.what());
    return 2;
  } catch (const bagnold::apps::UsageError& e) {
    say("error:", e.what());
    return 2;
  } catch (const bagnold::analysis::ResultFileError& e) {
    say("error:", e.what());
    return 2;
  } catch (const std::invalid_argument& e) {
    say("error:", e.what());  // bad input from any room
    return 2;
  } catch (const std::exception& e) {
    say("failed:", e.what());
    return 1;
  }
  return 0;
}
