#pragma once
// The run-to-run scatter of the ED route and the error bars that include it.
//
// A run's block error measures the fluctuations inside that run; runs from
// other seeds scatter by more than it at some states (studies/ed-seeds: the
// seeds' standard deviation is 0.35-2.1 times the mean block error, and
// 1.2-1.8 times at the worst state of each size). The report therefore
// combines the seeds of one state into one point, and multiplies block
// errors by the measured factor of the run's size (docs/accuracy.md,
// "ED: error bars that include the seed scatter").
#include <cstdint>
#include <string>
#include <vector>

#include "bagnold/analysis/study.hpp"

namespace bagnold::analysis {

// The quantities the scatter is measured on.
const std::vector<std::pair<const char*, Estimate schema::EdSummary::*>>& scatter_quantities();

// One quantity at one state (phi, N, e_n, e_t, shear, TC, lengths) with at
// least two usable seeds: the mean over seeds, the seeds' sample standard
// deviation and the mean of the runs' block errors, both relative to the mean.
struct SeedScatter {
  double phi = 0;
  std::int64_t n = 0;
  int seeds = 0;
  std::string quantity;
  double mean = 0, sd_rel = 0, block_rel = 0;
  double ratio() const { return sd_rel / block_rel; }
};
std::vector<SeedScatter> seed_scatter(const std::vector<EdRun>& runs);

// Per state, the root mean square of the SD / block-error ratios over the
// quantities; per size, the largest of them: the factor a block error is
// multiplied by so that it covers the scatter at every measured state.
struct StateFactor {
  double phi = 0;
  std::int64_t n = 0;
  int seeds = 0;
  double factor = 0;
};
std::vector<StateFactor> state_factors(const std::vector<SeedScatter>& scatter);
struct SizeFactor {
  std::int64_t n = 0;
  double factor = 0;
};
std::vector<SizeFactor> size_factors(const std::vector<StateFactor>& states);

// The factors measured by studies/ed-seeds (rounded up to two decimals), and
// the one applied to a run of N spheres: that of the measured size nearest in
// ln N (sizes beyond 2048 take the largest measured one).
const std::vector<SizeFactor>& measured_size_factors();
double scatter_factor(std::int64_t n);

// The runs with the seeds of each state combined into one EdRun: the mean
// over the k usable seeds, with the error max(SD / sqrt(k), f rms(block) /
// sqrt(k)) for k >= 2 and f x block error for k = 1 (f = scatter_factor(N)).
// Unusable runs stay as they are. `file` lists the files joined by ';'.
std::vector<EdRun> combine_seeds(const std::vector<EdRun>& runs);

}  // namespace bagnold::analysis
