#include "bagnold/analysis/statistics.hpp"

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

}  // namespace bagnold::analysis
