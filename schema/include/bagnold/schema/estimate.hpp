#pragma once
// A measured value with one standard error, and the one way every route
// (ED blocks, chute blocks, the report's ratios of them) turns block means
// into an Estimate, so that cross-route ratios compare error bars built
// alike (docs/design.md, "One error model").
#include <vector>

namespace bagnold::schema {

struct Estimate {
  double mean = 0.0;
  double error = 0.0;  // one standard error; NaN when it cannot be estimated
};

// Mean and standard error of the mean of block means. The error is inflated
// by sqrt((1 + rho)/(1 - rho)) when the lag-1 autocorrelation rho of the
// blocks is positive (>= 6 blocks; rho bias-corrected, capped at 0.8): blocks
// shorter than the flow's slowest fluctuation are correlated, and treating
// them as independent understates the error. Mean NaN with no block, error
// NaN with fewer than 2.
Estimate block_estimate(const std::vector<double>& block_means);

// The inflation factor above for residuals about a mean or a fit (1 when
// fewer than 6 values or rho <= 0).
double ar1_error_factor(const std::vector<double>& residuals);

}  // namespace bagnold::schema
