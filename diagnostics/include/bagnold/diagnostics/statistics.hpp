#pragma once
// Block averages of a time series: samples are grouped into consecutive
// blocks of block_size, and the block means give the estimate
// (schema::block_estimate, the one error model of every route). The trend
// (least-squares slope of block means per block) is the steady-state test.
#include <cstddef>
#include <vector>

#include "bagnold/schema/estimate.hpp"

namespace bagnold::diagnostics {

using schema::Estimate;

// Least-squares slope of values against their index (the estimate's mean) and
// its standard error (NaN with fewer than 3 values), inflated like the block
// estimate's (schema::ar1_error_factor of the residuals): chute block means of
// 3 tau are correlated by the flow's slow breathing.
Estimate trend(const std::vector<double>& values);

class BlockSeries {
 public:
  explicit BlockSeries(std::size_t block_size = 10);
  void add(double value);
  const std::vector<double>& block_means() const { return blocks_; }
  Estimate result() const { return schema::block_estimate(blocks_); }
  std::size_t samples() const { return samples_; }
  std::size_t block_size() const { return block_size_; }
  // Everything the series keeps, for checkpoints (a series restored from its
  // state continues bitwise as the original).
  struct State {
    std::size_t block_size, samples, in_block;
    double block_sum;
    std::vector<double> blocks;
  };
  State state() const { return {block_size_, samples_, in_block_, block_sum_, blocks_}; }
  void restore(const State& s) {
    block_size_ = s.block_size == 0 ? 1 : s.block_size;
    samples_ = s.samples;
    in_block_ = s.in_block;
    block_sum_ = s.block_sum;
    blocks_ = s.blocks;
  }

 private:
  std::size_t block_size_;
  std::size_t samples_ = 0;
  std::size_t in_block_ = 0;
  double block_sum_ = 0.0;
  std::vector<double> blocks_;
};

}  // namespace bagnold::diagnostics
