#include "bagnold/analysis/statistics.hpp"

#include <algorithm>
#include <cmath>

#include "bagnold/schema/blocking.hpp"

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

LinearFit fit_line(const std::vector<std::pair<double, Estimate>>& points, double max_x) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  LinearFit f;
  double sw = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  std::vector<std::pair<double, Estimate>> used;
  for (const auto& [x, y] : points) {
    if (!(x <= max_x) || !std::isfinite(y.mean) || !(y.error > 0)) continue;
    used.push_back({x, y});
    const double w = 1.0 / (y.error * y.error);
    sw += w;
    sx += w * x;
    sy += w * y.mean;
    sxx += w * x * x;
    sxy += w * x * y.mean;
  }
  f.points = static_cast<int>(used.size());
  const double det = sw * sxx - sx * sx;
  if (f.points < 3 || !(det > 0)) {
    f.intercept = f.slope = {kNaN, kNaN};
    return f;
  }
  const double b = (sw * sxy - sx * sy) / det;
  const double a = (sxx * sy - sx * sxy) / det;
  double chi2 = 0;
  for (const auto& [x, y] : used) chi2 += std::pow((y.mean - a - b * x) / y.error, 2);
  f.chi2_dof = chi2 / (f.points - 2);
  f.intercept = {a, std::sqrt(sxx / det)};
  f.slope = {b, std::sqrt(sw / det)};
  f.ok = true;
  return f;
}

Estimate weighted_mean(const std::vector<Estimate>& v) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  const auto weighs = [](const Estimate& e) { return e.error > 0 && std::isfinite(e.error) && std::isfinite(e.mean); };
  double w = 0, wx = 0;
  int n = 0;
  for (const auto& e : v)
    if (weighs(e)) w += 1 / (e.error * e.error), wx += e.mean / (e.error * e.error), ++n;
  if (!(w > 0)) return {kNaN, kNaN};
  const double mean = wx / w;
  double chi2 = 0;
  for (const auto& e : v)
    if (weighs(e)) chi2 += std::pow((e.mean - mean) / e.error, 2);
  const double scale = n > 1 ? std::max(1.0, std::sqrt(chi2 / (n - 1))) : 1.0;
  return {mean, scale / std::sqrt(w)};
}

}  // namespace bagnold::analysis
