#pragma once
// Campaigns: a preset (TOML file in inputs/presets/ or a user's copy) expands
// into independent runs, one result file each. The same run list serves
// `bagnold validate` (local, then report), `bagnold campaign` (local), and
// `bagnold campaign --emit slurm DIR` (one job script per run, a submit script
// and the merge step). Every run is executed as `bagnold <subcommand> ...
// --out DIR/<id>.h5`, so a run on a cluster node and a local run are the same.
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

// Writes DIR/runs/<id>.sh (one Slurm job per run), DIR/submit.sh (submits them,
// then the merge step once all have ended), DIR/merge.sh (bagnold report) and
// DIR/runs.txt. Results go to results_dir. Returns the number of job scripts.
int emit_slurm(const Preset& preset, const std::string& dir, const std::string& results_dir);

// True if path holds a readable result file whose status is final (not `failed`).
bool run_is_complete(const std::string& result_path);
// A chute result written with another version of its deck (fingerprint in
// the result file differs from the deck's now, or is missing): to be re-run.
bool chute_deck_changed(const std::string& result_path, const RunSpec& spec);
// out_dir/work/<id>.restart: the final state of a chute run of a campaign.
std::string restart_of(const RunSpec& spec, const std::string& out_dir);

}  // namespace bagnold::apps
