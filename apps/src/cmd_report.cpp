// bagnold report DIR: rebuild every table and figure from the result files in DIR.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "bagnold/analysis/report.hpp"
#include "bagnold/analysis/rulers.hpp"
#include "bagnold/analysis/result_file.hpp"
#include "cli_support.hpp"
#include "commands.hpp"
#include "figures.hpp"

namespace bagnold::apps {
namespace {

struct ReportCliOptions {
  std::string dir;
  std::vector<std::string> with;
  bool no_figures = false;
};

void run_report(const ReportCliOptions& o) {
  if (!std::filesystem::is_directory(o.dir))
    throw UsageError("DIR = '" + o.dir + "' is not a directory of result files");
  for (std::size_t k = 0; k < o.with.size(); ++k) {
    const auto& w = o.with[k];
    if (!std::filesystem::is_directory(w)) throw UsageError("--with '" + w + "' is not a directory of result files");
    if (std::filesystem::equivalent(w, o.dir)) throw UsageError("--with '" + w + "' is DIR itself");
    for (std::size_t j = 0; j < k; ++j)
      if (std::filesystem::equivalent(w, o.with[j]))
        throw UsageError("--with '" + w + "' names the folder of --with '" + o.with[j] + "' again");
  }
  // Checked before anything is written: a report of no runs would only litter the folder.
  const auto require_runs = [](const analysis::Study& s, const std::string& what) {
    if (!analysis::holds_runs(s))
      throw UsageError(what + " holds no result files (<run>.h5 of kind ed, chute or shear)");
  };
  for (const auto& w : o.with) require_runs(analysis::load_study(w), "--with '" + w + "'");
  const auto study = analysis::load_study(o.dir, o.with);
  require_runs(study, "DIR = '" + o.dir + "'");
  analysis::ReportOptions opts;
  opts.dir = o.dir;
  opts.with = o.with;
  opts.figures = !o.no_figures;
  opts.draw_figures = python_figures();
  const auto files = analysis::write_report(opts, study);
  fmt::print("report: {} ED runs, {} chute runs ({} ED states)\n", study.ed_runs.size(), study.chute.size(),
             study.ed.size());
  for (const auto& c : analysis::verdicts(study))
    fmt::print("  [{}] {}: {}\n", analysis::to_string(c.verdict), c.statement, analysis::deciding_clause(c));
  fmt::print("wrote {}\nwrote {}\nwrote {}\n", files.summary_csv, files.summary_h5, files.report_md);
  for (const auto& f : files.figures) fmt::print("wrote {}\n", f);
  if (!files.figure_warning.empty() && opts.figures)
    fmt::print(stderr, "bagnold report: warning: {}\n", files.figure_warning);
}

}  // namespace

void register_report(CLI::App& app) {
  auto opts = std::make_shared<ReportCliOptions>();
  auto* cmd = app.add_subcommand("report", "Rebuild summary tables, figures and report.md from the result files in DIR");
  cmd->add_option("DIR", opts->dir, "folder of result files (*.h5), e.g. results/validate")->required();
  cmd->add_option("--with", opts->with,
                  "a further folder whose result files join DIR's (repeatable), e.g. a study run apart beside its "
                  "campaign; its files are named by their path relative to DIR");
  cmd->add_flag("--no-figures", opts->no_figures, "skip the matplotlib figures");
  cmd->callback([opts] { run_report(*opts); });
}

}  // namespace bagnold::apps
