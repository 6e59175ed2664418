// bagnold campaign / bagnold validate: run a preset's runs (locally or as Slurm
// jobs), skipping complete ones; validate also writes the report.
#include <algorithm>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <fmt/core.h>
#include <fmt/ranges.h>

#include "bagnold/analysis/report.hpp"
#include "bagnold/analysis/rulers.hpp"
#include "bagnold/analysis/study.hpp"
#include "campaign.hpp"
#include "campaign_estimate.hpp"
#include "cli_support.hpp"
#include "commands.hpp"
#include "figures.hpp"

namespace bagnold::apps {
namespace {

struct CampaignCliOptions {
  std::string preset;
  std::string out;
  int jobs = 0;  // 0: one per core (not given)
  bool jobs_given = false;
  int np = 1;
  std::vector<std::string> emit;  // {"slurm", DIR}
  std::vector<std::string> only;
  bool list = false;
  bool report = false;
};

int default_jobs() { return std::max(1u, std::thread::hardware_concurrency()); }

// Exit status: 0 when every run reached a final status other than `failed`
// here (a run another process holds has not).
int summarize(const std::vector<RunOutcome>& outcomes) {
  int failed = 0, elsewhere = 0;
  for (const auto& r : outcomes) {
    failed += r.status == schema::Status::failed;
    elsewhere += r.status == kRunningElsewhere;
  }
  fmt::print("{} runs: {} complete or skipped, {} failed", outcomes.size(), outcomes.size() - failed - elsewhere,
             failed);
  fmt::print(elsewhere ? fmt::format(", {} being run by another process\n", elsewhere) : std::string("\n"));
  for (const auto& r : outcomes)
    if (r.status == schema::Status::failed || r.status == kRunningElsewhere)
      fmt::print("  {} {}: {}\n", r.status == schema::Status::failed ? "failed" : "not started", r.id, r.reason);
  return failed || elsewhere ? 1 : 0;
}

void print_report(const std::string& dir) {
  analysis::ReportOptions ro;
  ro.dir = dir;
  ro.draw_figures = python_figures();
  const auto files = analysis::write_report(ro);
  const auto study = analysis::load_study(dir);
  fmt::print("verdicts of the published study (details in {}):\n", files.report_md);
  for (const auto& c : analysis::verdicts(study))
    fmt::print("  [{}] {}: {}\n", analysis::to_string(c.verdict), c.statement, analysis::deciding_clause(c));
  if (!files.figure_warning.empty()) fmt::print(stderr, "bagnold: warning: {}\n", files.figure_warning);
  fmt::print("report: {}\n", files.report_md);
}

int run(const CampaignCliOptions& o, bool validate) {
  if (o.jobs_given && (o.jobs < 1 || o.jobs > 1024))
    throw UsageError("--jobs = " + std::to_string(o.jobs) + " is outside 1..1024");
  const Preset preset = load_preset(o.preset, o.np);
  const std::string out = o.out.empty() ? "results/" + (validate ? std::string("validate") : preset.name) : o.out;
  if (o.list) {
    // One line per run (stdout): id, kind, ranks, estimated CPU time on one
    // core, what a campaign into `out` would do with it; then (stderr) the
    // estimate of the whole campaign, as its first line would give it.
    CampaignOptions co;
    co.out_dir = out;
    co.only = o.only;
    std::vector<const RunSpec*> to_run;
    const auto plans = plan_campaign(preset, co);
    for (const auto& p : plans) {
      const auto& s = *p.spec;
      const char* state = p.skip ? "complete" : !p.why.empty() ? "stale" : p.failed_before ? "failed" : "pending";
      fmt::print("{:<44} {:<6} ranks={:<3} {:>13}  {}\n", s.id, s.kind, s.ranks,
                 cpu_words(estimate_run_cost(s).single_rank_seconds), state);
      if (!p.skip) to_run.push_back(p.spec);
    }
    const int jobs = o.jobs == 0 ? default_jobs() : o.jobs;
    fmt::print(stderr, "{} '{}' into {}: {}\n", validate ? "validate" : "campaign", preset.name, out,
               estimate_words(estimate_campaign(preset, to_run, plans.size(), jobs)));
    return 0;
  }
  if (!o.emit.empty()) {
    if (o.emit.size() != 2 || o.emit[0] != "slurm")
      throw UsageError("--emit takes 'slurm DIR' (the only scheduler supported), got '" +
                       fmt::format("{}", fmt::join(o.emit, " ")) + "'");
    if (!o.only.empty()) throw UsageError("--run and --emit: the emitted job set runs every run (each job is one --run)");
    check_writable_dir("--emit slurm", o.emit[1]);
    check_writable_dir("--out", out);
    const int n = emit_slurm(preset, o.emit[1], out);
    fmt::print("wrote {} Slurm job scripts, submit.sh and merge.sh to {} (results: {})\n", n, o.emit[1], out);
    fmt::print("submit with: bash {}/submit.sh\n", o.emit[1]);
    return 0;
  }
  // Every --run names a run before anything is created.
  for (const auto& id : o.only)
    if (std::none_of(preset.runs.begin(), preset.runs.end(), [&](const RunSpec& s) { return s.id == id; }))
      throw UsageError("--run = '" + id + "' is not a run of preset " + preset.name + " (see --list)");
  check_writable_dir("--out", out);
  CampaignOptions co;
  co.out_dir = out;
  co.jobs = o.jobs == 0 ? default_jobs() : o.jobs;
  co.only = o.only;
  co.label = validate ? "validate" : "campaign";
  co.np = o.np;
  const auto outcomes = run_campaign(preset, co);
  const int status = summarize(outcomes);
  if (validate || o.report) print_report(out);
  return status;
}

void add_common(CLI::App* cmd, CampaignCliOptions& o) {
  cmd->add_option("--jobs", o.jobs, "runs at once, 1..1024 (default: one per core)")
      ->each([&o](const std::string&) { o.jobs_given = true; });
  cmd->add_option("--np", o.np, "MPI ranks per LAMMPS/LIGGGHTS run")->capture_default_str();
  cmd->add_option("--out", o.out, "results folder (default: results/<preset name>, validate: results/validate)");
  cmd->add_flag("--list", o.list, "print the run list and exit");
}

}  // namespace

namespace {

// `campaign` and `validate`: one command each over the same options; validate
// always writes the report (run(..., true)).
void register_campaign_command(CLI::App& app, const char* name, const char* help, const char* preset,
                               const char* preset_help, bool validate) {
  auto o = std::make_shared<CampaignCliOptions>();
  o->preset = preset;
  auto* cmd = app.add_subcommand(name, help);
  cmd->add_option("--preset", o->preset, preset_help)->capture_default_str();
  add_common(cmd, *o);
  if (!validate) {
    cmd->add_option("--emit", o->emit, "emit job scripts instead of running: slurm DIR")->expected(2);
    cmd->add_option("--run", o->only, "run only this run id (repeatable; see --list)");
    cmd->add_flag("--report", o->report, "write the report when the runs are done");
  }
  refuse_empty_values(*cmd);
  cmd->callback([o, validate] {
    const int rc = run(*o, validate);
    if (rc) throw CLI::RuntimeError(rc);
  });
}

}  // namespace

void register_campaign(CLI::App& app) {
  register_campaign_command(app, "campaign",
                            "Run a preset's whole study locally or emit Slurm jobs; re-runs skip complete runs", "paper",
                            "quick, paper, or a TOML file (see inputs/presets/)", false);
}

void register_validate(CLI::App& app) {
  register_campaign_command(app, "validate",
                            "The main job: run the three routes side by side and write the report (default: preset quick)",
                            "quick", "quick, paper, or a TOML file", true);
}

}  // namespace bagnold::apps
