#include "bagnold/schema/estimate.hpp"

#include <cmath>
#include <limits>

namespace bagnold::schema {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Below this many values the lag-1 estimate is noise: no inflation.
constexpr std::size_t kMinCorrelated = 6;
// A series more correlated needs longer blocks, not a bigger factor (3 at most).
constexpr double kMaxRho = 0.8;
}  // namespace

// Variance inflation of a mean (or slope) over n correlated values under an
// AR(1) model: var = var_iid (1 + rho) / (1 - rho) (Flyvbjerg & Petersen,
// J. Chem. Phys. 91, 461 (1989), for why short blocks understate errors).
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
  if (rho > kMaxRho) rho = kMaxRho;
  return std::sqrt((1.0 + rho) / (1.0 - rho));
}

Estimate block_estimate(const std::vector<double>& values) {
  const std::size_t n = values.size();
  if (n == 0) return {kNaN, kNaN};
  double mean = 0.0;
  for (double v : values) mean += v;
  mean /= static_cast<double>(n);
  if (n < 2) return {mean, kNaN};
  double var = 0.0;
  std::vector<double> residuals;
  residuals.reserve(n);
  for (double v : values) {
    var += (v - mean) * (v - mean);
    residuals.push_back(v - mean);
  }
  var /= static_cast<double>(n - 1);
  return {mean, std::sqrt(var / static_cast<double>(n)) * ar1_error_factor(residuals)};
}

}  // namespace bagnold::schema
