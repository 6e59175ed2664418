#include <CLI/CLI.hpp>
#include <fmt/core.h>
#include <fmt/ranges.h>

#include "cli_support.hpp"
#include "commands.hpp"

namespace bagnold::apps {

void check_run_arguments(const std::vector<std::string>& args) {
  CLI::App app{"check"};
  register_ed(app, true);
  register_chute(app, true);
  register_shear(app, true);
  app.require_subcommand(1);
  // CLI11 parses argv in reverse order from a vector.
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    throw UsageError(fmt::format("{} ({})", e.what(), fmt::join(args, " ")));
  }
}

}  // namespace bagnold::apps
