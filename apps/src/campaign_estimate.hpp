#pragma once
// How long a campaign will take (docs/cluster.md, "How long a campaign
// takes"): each run's cost from the one cost model (estimate_run_cost), the
// order the local runner starts runs in, and a list-scheduling simulation of
// that runner over `jobs` workers, which gives the wall time before the
// campaign starts and the time left after each run.
#include <string>
#include <vector>

#include "preset.hpp"

namespace bagnold::apps {

// Longest remaining work first: a chain of ladder stages runs one stage at a
// time, so its head is ranked by the estimated cost of the whole chain above
// it; single runs by their own cost; ties keep the preset's order. Started
// in this order, a campaign ends soonest, with no core idle beside one long
// last run. The local runner and the simulation both use it.
void order_longest_first(const Preset& preset, std::vector<const RunSpec*>& runs);

// One run of a simulated schedule: `after` is the run it must wait for (a
// ladder stage's lower stage); one not in the schedule has already ended.
struct PlannedRun {
  std::string id, after;
  double seconds = 0;
};
// The time the last run ends when the runs, in this start order, are started
// as the local runner starts them: whenever a worker of `jobs` is free, the
// first run in order whose `after` has ended. 0 for no runs.
double simulate_wall_seconds(const std::vector<PlannedRun>& runs, int jobs);

// The runs a campaign still has to run (in any order) and what they cost:
// CPU time on one core, and the wall time of the local runner on `jobs`
// workers (simulate_wall_seconds over order_longest_first), each run taking
// its estimate on its own ranks (RunCost::seconds_on_np).
struct CampaignEstimate {
  std::size_t runs = 0, complete = 0;  // all the campaign's runs; those complete already
  int jobs = 1;
  double cpu_seconds = 0, wall_seconds = 0;
};
CampaignEstimate estimate_campaign(const Preset& preset, std::vector<const RunSpec*> to_run, std::size_t runs,
                                   int jobs);
// "16 runs (3 complete, skipped), about 1.2 core-h to run, estimated 38.4 min on 2 jobs"
std::string estimate_words(const CampaignEstimate& e);

// CPU time on one core: "45 core-s", "12 core-min", "1.2 core-h", "38 core-h"
// (wall time: duration_words, slurm.hpp).
std::string cpu_words(double seconds);

}  // namespace bagnold::apps
