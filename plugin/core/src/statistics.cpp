#include "bagnold/diagnostics/statistics.hpp"

#include <cmath>
#include <limits>

namespace bagnold::diagnostics {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Variance inflation of a mean (or slope) over n correlated values, from the
// lag-1 autocorrelation rho of their residuals under an AR(1) model:
// var = var_iid (1 + rho) / (1 - rho) (e.g. Flyvbjerg & Petersen, J. Chem.
// Phys. 91, 461 (1989) for why blocks shorter than the correlation time
// underestimate errors). Applied only for n >= kMinCorrelated and rho > 0;
// rho is capped at 0.8 (factor 3 in the error): a series that correlated
// needs longer blocks, not a bigger factor.
constexpr std::size_t kMinCorrelated = 6;
double ar1_error_factor(const std::vector<double>& residuals) {
  const std::size_t n = residuals.size();
  if (n < kMinCorrelated) return 1.0;
  double c0 = 0.0, c1 = 0.0;
  for (std::size_t k = 0; k < n; ++k) c0 += residuals[k] * residuals[k];
  for (std::size_t k = 0; k + 1 < n; ++k) c1 += residuals[k] * residuals[k + 1];
  if (!(c0 > 0.0)) return 1.0;
  // Lag-1 estimate, corrected for its small-sample bias E[r] = rho - (1 + 3 rho)/n
  // (Marriott & Pope, Biometrika 41, 390 (1954)).
  double rho = c1 / c0;
  rho += (1.0 + 3.0 * rho) / static_cast<double>(n);
  if (!(rho > 0.0)) return 1.0;
  if (rho > 0.8) rho = 0.8;
  return std::sqrt((1.0 + rho) / (1.0 - rho));
}
}  // namespace

Estimate estimate(const std::vector<double>& values) {
  const std::size_t n = values.size();
  if (n == 0) return {kNaN, kNaN, 0};
  double mean = 0.0;
  for (double v : values) mean += v;
  mean /= static_cast<double>(n);
  if (n < 2) return {mean, kNaN, n};
  double var = 0.0;
  std::vector<double> residuals;
  residuals.reserve(n);
  for (double v : values) {
    var += (v - mean) * (v - mean);
    residuals.push_back(v - mean);
  }
  var /= static_cast<double>(n - 1);
  return {mean, std::sqrt(var / static_cast<double>(n)) * ar1_error_factor(residuals), n};
}

Trend trend(const std::vector<double>& values) {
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
  return {slope, std::sqrt(ssr / (nn - 2.0) / stt) * ar1_error_factor(residuals)};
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
