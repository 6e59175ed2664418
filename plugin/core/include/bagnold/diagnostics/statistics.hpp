#pragma once
// Block averages of a time series: samples are grouped into consecutive
// blocks of block_size; the error of the mean is the standard error over
// completed blocks (blocks long compared to the correlation time make them
// independent). The trend (least-squares slope of block means per sample)
// is the steady-state test.
#include <cstddef>
#include <vector>

namespace bagnold::diagnostics {

struct Estimate {
  double mean;    // NaN with no completed block
  double error;   // standard error of the mean; NaN with fewer than 2 blocks
  std::size_t blocks;
};

// Mean and standard error of independent values (the block means).
Estimate estimate(const std::vector<double>& values);

// Least-squares slope of values against their index, and its standard error
// (NaN with fewer than 3 values). Both errors (this and estimate()) are
// inflated by sqrt((1 + rho)/(1 - rho)) when the residuals' lag-1
// autocorrelation rho is positive (>= 6 values; rho capped at 0.8): chute
// block means of 3 tau are correlated by the flow's slow breathing.
struct Trend {
  double slope;
  double error;
};
Trend trend(const std::vector<double>& values);

class BlockSeries {
 public:
  explicit BlockSeries(std::size_t block_size = 10);
  void add(double value);
  const std::vector<double>& block_means() const { return blocks_; }
  Estimate result() const { return estimate(blocks_); }
  std::size_t samples() const { return samples_; }
  std::size_t block_size() const { return block_size_; }

 private:
  std::size_t block_size_;
  std::size_t samples_ = 0;
  std::size_t in_block_ = 0;
  double block_sum_ = 0.0;
  std::vector<double> blocks_;
};

}  // namespace bagnold::diagnostics
