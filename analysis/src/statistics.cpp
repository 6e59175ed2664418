#include "bagnold/analysis/statistics.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace bagnold::analysis {

namespace {
struct Level {
  double mean, err, err_of_err;
  std::size_t blocks;
};

Level level_of(const std::vector<double>& x) {
  const std::size_t n = x.size();
  double mean = 0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(n);
  double var = 0;
  for (double v : x) var += (v - mean) * (v - mean);
  var /= static_cast<double>(n - 1);
  const double err = std::sqrt(var / static_cast<double>(n));
  return {mean, err, err / std::sqrt(2.0 * static_cast<double>(n - 1)), n};
}
}  // namespace

BlockAverage block_average(const std::vector<double>& series, std::size_t min_blocks) {
  if (series.size() < 2)
    throw std::invalid_argument("block_average needs at least 2 samples, got " +
                                std::to_string(series.size()));
  if (min_blocks < 2) min_blocks = 2;
  std::vector<double> x = series;
  std::size_t size = 1;
  Level current = level_of(x);
  BlockAverage out{current.mean, current.err, size, current.blocks, false};
  while (x.size() / 2 >= min_blocks) {
    std::vector<double> next(x.size() / 2);
    for (std::size_t i = 0; i < next.size(); ++i) next[i] = 0.5 * (x[2 * i] + x[2 * i + 1]);
    const Level coarser = level_of(next);
    if (coarser.err - current.err <= current.err_of_err) {
      out = {current.mean, current.err, size, current.blocks, true};
      // Report the larger of the two: the plateau value, not an under-estimate.
      if (coarser.err > out.err) out.err = coarser.err;
      out.mean = level_of(series).mean;
      return out;
    }
    x.swap(next);
    size *= 2;
    current = coarser;
    out = {level_of(series).mean, current.err, size, current.blocks, false};
  }
  return out;
}

Estimate ratio(const Estimate& a, const Estimate& b) {
  if (b.mean == 0) return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  const double r = a.mean / b.mean;
  const double ra = a.mean != 0 ? a.err / a.mean : 0;
  const double rb = b.err / b.mean;
  return {r, std::fabs(r) * std::sqrt(ra * ra + rb * rb)};
}

Estimate product(const Estimate& a, const Estimate& b) {
  const double p = a.mean * b.mean;
  return {p, std::sqrt(std::pow(a.err * b.mean, 2) + std::pow(b.err * a.mean, 2))};
}

}  // namespace bagnold::analysis
