#pragma once
// Statistics of correlated time series: block averaging (Flyvbjerg & Petersen,
// J. Chem. Phys. 91, 461, 1989) and error propagation for ratios.
#include <cstddef>
#include <vector>

namespace bagnold::analysis {

struct Estimate {
  double mean = 0;
  double err = 0;  // one standard error; NaN when it cannot be estimated
};

struct BlockAverage {
  double mean = 0;
  double err = 0;             // standard error of the mean at the chosen level
  std::size_t block_size = 1; // samples per block at the chosen level
  std::size_t blocks = 0;
  bool plateau = false;       // false: the error still grew at the last usable level
                              // (series too short: err is a lower bound)
};

// Repeatedly averages neighbouring pairs; the standard error estimate rises
// with block size until blocks are longer than the correlation time, then
// stays flat within its own error sigma_err = err/sqrt(2(blocks-1)). Returns
// the first level whose successor agrees within that error; levels need at
// least `min_blocks` blocks. Needs >= 2 samples.
BlockAverage block_average(const std::vector<double>& series, std::size_t min_blocks = 16);

// a/b and a*b with independent errors (first order).
Estimate ratio(const Estimate& a, const Estimate& b);
Estimate product(const Estimate& a, const Estimate& b);

}  // namespace bagnold::analysis
