#pragma once
// The cluster path of a campaign (docs/cluster.md).
#include <string>

#include "preset.hpp"

namespace bagnold::apps {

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
  double seconds_on_np = 0;        // estimate on spec.ranks, as a local campaign runs it
  int time_limit_minutes = 10;     // seconds x margin, whole minutes
  std::string basis;               // the estimate in words, for the job script
};
RunCost estimate_run_cost(const RunSpec& spec);
// "12 s", "4.5 min", "3.2 h".
std::string duration_words(double seconds);
// Slurm's --time of a limit in minutes: HH:MM:00, or D-HH:MM:00 from a day on.
std::string slurm_time(int minutes);

// Writes DIR/runs/<id>.sh (one Slurm job per run, its --ntasks and --time from
// estimate_run_cost), DIR/submit.sh (submits them, then the merge step once
// all have ended), DIR/merge.sh (bagnold report) and DIR/runs.txt. Results go
// to results_dir, whose logs/ folder is made here: Slurm opens a job's
// --output before the job starts. Returns the number of job scripts.
int emit_slurm(const Preset& preset, const std::string& dir, const std::string& results_dir);

}  // namespace bagnold::apps
