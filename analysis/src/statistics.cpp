#include "bagnold/analysis/statistics.hpp"

#include <algorithm>
#include <cmath>

#include "bagnold/schema/blocking.hpp"

#include <cmath>
#include <limits>

namespace bagnold::analysis {

Estimate ratio(const Estimate& a, const Estimate& b) {
  if (b.mean == 0) return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  const double r = a.mean / b.mean;
  const double ra = a.mean != 0 ? a.error / a.mean : 0;
  const double rb = b.error / b.mean;
  return {r, std::fabs(r) * std::sqrt(ra * ra + rb * rb)};
}

Estimate product(const Estimate& a, const Estimate& b) {
  const double p = a.mean * b.mean;
  return {p, std::sqrt(std::pow(a.error * b.mean, 2) + std::pow(b.error * a.mean, 2))};
}

bool hold_error(Estimate& e, const std::vector<double>& block_means) {
  for (double x : block_means)
    if (!std::isfinite(x)) return false;
  const schema::Blocking b = schema::blocking_analysis(block_means);
  double err = e.error;
  if (b.plateau) {
    err = std::max(err, b.plateau_error.mean);
  } else {
    for (const auto& level : b.levels)
      if (level.blocks >= schema::kBlockingMinBlocks) err = std::max(err, level.error);
  }
  if (!(std::isfinite(err) && err > e.error * (1 + 1e-12))) return false;
  e.error = err;
  return true;
}

}  // namespace bagnold::analysis
