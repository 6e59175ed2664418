// How long a campaign will take: the runner's start order and a simulation of
// its list scheduling over the cost model's estimates.
#include "campaign_estimate.hpp"

#include <algorithm>
#include <map>
#include <set>

#include <fmt/core.h>

#include "slurm.hpp"

namespace bagnold::apps {

void order_longest_first(const Preset& preset, std::vector<const RunSpec*>& runs) {
  std::map<std::string, double> chain;  // estimated seconds of a run and every stage that continues it
  for (auto it = preset.runs.rbegin(); it != preset.runs.rend(); ++it) {
    chain[it->id] += estimate_run_cost(*it).single_rank_seconds;
    if (!it->after.empty()) chain[it->after] = std::max(chain[it->after], chain[it->id]);
  }
  std::stable_sort(runs.begin(), runs.end(),
                   [&](const RunSpec* a, const RunSpec* b) { return chain[a->id] > chain[b->id]; });
}

double simulate_wall_seconds(const std::vector<PlannedRun>& runs, int jobs) {
  jobs = std::max(1, jobs);
  std::vector<const PlannedRun*> pending;
  for (const auto& r : runs) pending.push_back(&r);
  std::multimap<double, const PlannedRun*> running;  // end time -> run
  std::set<std::string> unfinished;
  for (const auto& r : runs) unfinished.insert(r.id);
  double now = 0;
  while (!pending.empty() || !running.empty()) {
    // As LocalRunner::start_ready: the first ready runs in order fill the free workers.
    for (auto it = pending.begin(); it != pending.end() && static_cast<int>(running.size()) < jobs;) {
      if (!(*it)->after.empty() && unfinished.count((*it)->after)) {
        ++it;
        continue;
      }
      running.emplace(now + std::max(0.0, (*it)->seconds), *it);
      it = pending.erase(it);
    }
    if (running.empty()) break;  // only runs waiting for one that never ends (not a ladder): nothing more starts
    const auto first = running.begin();
    now = first->first;
    unfinished.erase(first->second->id);
    running.erase(first);
  }
  return now;
}

CampaignEstimate estimate_campaign(const Preset& preset, std::vector<const RunSpec*> to_run, std::size_t runs,
                                   int jobs) {
  CampaignEstimate e;
  e.runs = runs;
  e.complete = runs - to_run.size();
  e.jobs = std::max(1, jobs);
  order_longest_first(preset, to_run);
  std::vector<PlannedRun> plan;
  for (const auto* s : to_run) {
    const RunCost c = estimate_run_cost(*s);
    e.cpu_seconds += c.single_rank_seconds;
    plan.push_back({s->id, s->after, c.seconds_on_np});
  }
  e.wall_seconds = simulate_wall_seconds(plan, e.jobs);
  return e;
}

std::string estimate_words(const CampaignEstimate& e) {
  return fmt::format("{} run{} ({} complete, skipped), about {} to run, estimated {} on {} job{}", e.runs,
                     e.runs == 1 ? "" : "s", e.complete, cpu_words(e.cpu_seconds), duration_words(e.wall_seconds),
                     e.jobs, e.jobs == 1 ? "" : "s");
}

std::string cpu_words(double seconds) {
  if (seconds < 120) return fmt::format("{:.0f} core-s", seconds);
  if (seconds < 3600) return fmt::format("{:.0f} core-min", seconds / 60);
  if (seconds < 36000) return fmt::format("{:.1f} core-h", seconds / 3600);
  return fmt::format("{:.0f} core-h", seconds / 3600);
}

}  // namespace bagnold::apps
