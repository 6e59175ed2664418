#pragma once
// Each subcommand of `bagnold` lives in its own cmd_<name>.cpp and registers
// itself on the top-level CLI::App through one of these functions.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace bagnold::apps {

void register_theory(CLI::App& app);
void register_contact(CLI::App& app);
// check_only: parse and check every argument against its range, then return
// without running (a campaign checks each run of a preset this way, so a range
// is defined once, where the command reads it).
void register_chute(CLI::App& app, bool check_only = false);
void register_ed(CLI::App& app, bool check_only = false);
// `bagnold shear --engine lammps`; `--engine ed` is `bagnold ed` (shear_engine_ed_arguments).
void register_shear(CLI::App& app, bool check_only = false);
void register_report(CLI::App& app);
void register_campaign(CLI::App& app);
void register_validate(CLI::App& app);

// `bagnold shear --engine ed ARGS` is `bagnold ed ARGS`: the arguments with
// "shear" replaced by "ed" and the --engine option removed; unchanged for any
// other command line.
std::vector<std::string> shear_engine_ed_arguments(const std::vector<std::string>& args);

// Checks `bagnold ARGS` (e.g. {"ed", "--phi", "0.55", ...}) as the command
// would, without running it; throws UsageError naming the bad value.
void check_run_arguments(const std::vector<std::string>& args);

}  // namespace bagnold::apps
