#pragma once
// Each subcommand of `bagnold` lives in its own cmd_<name>.cpp and registers
// itself on the top-level CLI::App through one of these functions.
#include <CLI/CLI.hpp>

namespace bagnold::apps {

void register_theory(CLI::App& app);
void register_contact(CLI::App& app);
void register_chute(CLI::App& app);
void register_ed(CLI::App& app);
void register_report(CLI::App& app);
void register_campaign(CLI::App& app);
void register_validate(CLI::App& app);

}  // namespace bagnold::apps
