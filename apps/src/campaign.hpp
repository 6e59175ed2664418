#pragma once
// Campaigns: a preset (preset.hpp) expands into independent runs, one result
// file each. The same run list serves `bagnold validate` (local, then report),
// `bagnold campaign` (local, here), and `bagnold campaign --emit slurm DIR`
// (slurm.hpp). Every run is executed as `bagnold <subcommand> ... --out
// DIR/<id>.h5`, so a run on a cluster node and a local run are the same.
#include "bagnold/schema/status.hpp"
#include "preset.hpp"
#include "slurm.hpp"
#include <stdexcept>
#include <string>
#include <vector>

namespace bagnold::apps {

struct CampaignOptions {
  std::string out_dir;
  int jobs = 1;
  std::vector<std::string> only;  // run just these ids (and nothing else)
  bool quiet = false;             // no progress lines on stderr
  std::string label = "campaign";  // the command, first word of the first progress line
  int np = 1;                      // MPI ranks per chute (named in the first line)
};

// The outcome of a run another process holds (its work/<id>.lock): not
// started here, still running there.
inline constexpr schema::Status kRunningElsewhere = schema::Status::running;

// The campaign stopped on a signal after stopping its runs.
struct Interrupted : std::runtime_error {
  explicit Interrupted(int sig) : std::runtime_error("interrupted by signal " + std::to_string(sig)), signal(sig) {}
  int signal;
};

struct RunOutcome {
  std::string id;
  schema::Status status = schema::Status::failed;
  std::string reason;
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

// What a campaign into options.out_dir does with a run of the preset (or of
// options.only), read from the folder without changing it.
struct RunPlan {
  const RunSpec* spec = nullptr;
  bool skip = false;  // its result is complete and current: not run again
  schema::Status status = schema::Status::failed;  // skip: the result's status
  std::string why;    // a complete result that is run again: why; else empty
  bool failed_before = false;  // its result file records a failure: run again
};
// In the preset's order; throws UsageError for an options.only that names no run.
std::vector<RunPlan> plan_campaign(const Preset& preset, const CampaignOptions& options);

// True if path holds a readable result file whose status is final (not `failed`).
bool run_is_complete(const std::string& result_path);
// A chute result written with another version of its deck, as far as the
// deck's physics goes (result_deck_changed): to be re-run.
bool chute_deck_changed(const std::string& result_path, const RunSpec& spec);
// The same for a result and the deck it was run with: its recorded
// deck_physics_fingerprint differs from the deck's now (chute_deck.hpp: an
// edit that changes no number does not count), or, in a result written
// before that fingerprint, its deck_fingerprint (bytes) differs or is missing.
bool result_deck_changed(const std::string& result_path, const std::string& deck);
// out_dir/work/<id>.restart: the final state of a chute run of a campaign.
std::string restart_of(const RunSpec& spec, const std::string& out_dir);

}  // namespace bagnold::apps
