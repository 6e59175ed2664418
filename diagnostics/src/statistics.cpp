#include "bagnold/diagnostics/statistics.hpp"

#include <cmath>
#include <limits>

namespace bagnold::diagnostics {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

Estimate trend(const std::vector<double>& values) {
  const std::size_t n = values.size();
  if (n < 3) return {kNaN, kNaN};
  const double nn = static_cast<double>(n);
  const double tbar = (nn - 1.0) / 2.0;
  double ybar = 0.0;
  for (double v : values) ybar += v;
  ybar /= nn;
  double stt = 0.0, sty = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) - tbar;
    stt += t * t;
    sty += t * (values[k] - ybar);
  }
  const double slope = sty / stt;
  double ssr = 0.0;
  std::vector<double> residuals;
  residuals.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double r = values[k] - ybar - slope * (static_cast<double>(k) - tbar);
    ssr += r * r;
    residuals.push_back(r);
  }
  return {slope, std::sqrt(ssr / (nn - 2.0) / stt) * schema::ar1_error_factor(residuals)};
}

BlockSeries::BlockSeries(std::size_t block_size) : block_size_(block_size == 0 ? 1 : block_size) {}

void BlockSeries::add(double value) {
  ++samples_;
  block_sum_ += value;
  if (++in_block_ == block_size_) {
    blocks_.push_back(block_sum_ / static_cast<double>(block_size_));
    block_sum_ = 0.0;
    in_block_ = 0;
  }
}

}  // namespace bagnold::diagnostics
