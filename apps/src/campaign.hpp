#pragma once
// Campaigns: a preset (TOML file in inputs/presets/ or a user's copy) expands
// into independent runs, one result file each. The same run list serves
// `bagnold validate` (local, then report), `bagnold campaign` (local), and
// `bagnold campaign --emit slurm DIR` (one job script per run, a submit script
// and the merge step). Every run is executed as `bagnold <subcommand> ...
// --out DIR/<id>.h5`, so a run on a cluster node and a local run are the same.
#include <stdexcept>
#include <string>
#include <vector>

namespace bagnold::apps {

struct RunSpec {
  std::string id;                 // result file stem, unique in the campaign
  std::string kind;               // "ed" or "chute"
  std::vector<std::string> args;  // subcommand and its flags, without --out/--format
  int ranks = 1;                  // MPI ranks the run uses
  // A stage of a stiffness ladder starts from the final state (restart) of
  // the run `after`; empty for a run that starts from nothing.
  std::string after;
};

struct Preset {
  std::string name, description, path;
  std::vector<RunSpec> runs;
};

// "quick", "paper" (inputs/presets/<name>.toml) or a path to a TOML file.
// np is the MPI rank count for every chute run. Throws UsageError naming
// the file, the key and the valid range on any bad value.
Preset load_preset(const std::string& name_or_path, int np);
std::string presets_dir();

struct CampaignOptions {
  std::string out_dir;
  int jobs = 1;
  std::vector<std::string> only;  // run just these ids (and nothing else)
  bool quiet = false;             // no progress lines on stderr
};

// The outcome of a run another process holds (its work/<id>.lock): not
// started here.
inline constexpr const char* kRunningElsewhere = "running-elsewhere";

// The campaign stopped on a signal after stopping its runs.
struct Interrupted : std::runtime_error {
  explicit Interrupted(int sig) : std::runtime_error("interrupted by signal " + std::to_string(sig)), signal(sig) {}
  int signal;
};

struct RunOutcome {
  std::string id, status, reason;
  double seconds = 0;
  bool skipped = false;  // already complete from an earlier invocation
};

// Runs every run not yet complete in out_dir, up to `jobs` at once. Runs are
// independent but for ladder stages, which start once the stage they continue
// has completed (its restart in out_dir/work/<id>.restart). A run that fails
// is recorded as a result file with status `failed` and its reason; the others
// go on, and the stages above a failed one are recorded as failed without
// running. Re-running skips runs whose result file is complete (any status but
// `failed`) unless it is stale: a chute from another version of its deck, or a
// stage whose lower stage has changed since (its restart's fingerprint).
std::vector<RunOutcome> run_campaign(const Preset& preset, const CampaignOptions& options);

// What a run will cost, from rates measured on the project's 2-core machine
// (docs/cluster.md, "Time limits and ranks"): the resources its Slurm job asks for.
//   ED: n (equilibrate + average) collisions, equilibration at 0.63e6/s and
//     averaging (observers, g(r)) at 0.35e6/s for N <= 500, 0.19e6/s for
//     N >= 2048 (log-interpolated between); one rank.
//   chute: steps = (set-up 5.2 tau or ramp 2 tau + t_equil + t_sample)
//     dt_fraction / t_c(k_n) times the geometry's particles (quick 1,150,
//     narrow 2,296, paper 9,300 with the base) at 6.3e6 particle-steps per
//     second per rank (LIGGGHTS 1.5x slower), speed-up on r ranks
//     r / (1 + 0.1 (r - 1)). Ranks: spec.ranks (the campaign's --np), doubled
//     while the estimate exceeds 24 h, up to 4x.
//   time limit: estimate x 3, rounded up to whole minutes, at least 10.
struct RunCost {
  double work = 0;                 // collisions (ED) or particle-steps (chute)
  double single_rank_seconds = 0;  // estimate on one rank
  int ranks = 1;                   // ranks the job asks for
  double seconds = 0;              // estimate on `ranks`
  int time_limit_minutes = 10;     // seconds x margin, whole minutes
  std::string basis;               // the estimate in words, for the job script
};
RunCost estimate_run_cost(const RunSpec& spec);
// Slurm's --time of a limit in minutes: HH:MM:00, or D-HH:MM:00 from a day on.
std::string slurm_time(int minutes);

// Writes DIR/runs/<id>.sh (one Slurm job per run, its --ntasks and --time from
// estimate_run_cost), DIR/submit.sh (submits them, then the merge step once
// all have ended), DIR/merge.sh (bagnold report) and DIR/runs.txt. Results go
// to results_dir, whose logs/ folder is made here: Slurm opens a job's
// --output before the job starts. Returns the number of job scripts.
int emit_slurm(const Preset& preset, const std::string& dir, const std::string& results_dir);

// True if path holds a readable result file whose status is final (not `failed`).
bool run_is_complete(const std::string& result_path);
// A chute result written with another version of its deck (fingerprint in
// the result file differs from the deck's now, or is missing): to be re-run.
bool chute_deck_changed(const std::string& result_path, const RunSpec& spec);
// out_dir/work/<id>.restart: the final state of a chute run of a campaign.
std::string restart_of(const RunSpec& spec, const std::string& out_dir);

}  // namespace bagnold::apps
