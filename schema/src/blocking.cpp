#include "bagnold/schema/blocking.hpp"

#include <cmath>
#include <limits>

namespace bagnold::schema {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A rise beyond this many of a level's own uncertainties is significant.
constexpr double kRiseSigmas = 2.0;

BlockingLevel level_of(const std::vector<double>& v, std::size_t block_length) {
  const std::size_t n = v.size();
  double mean = 0.0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(n);
  double c0 = 0.0;
  for (double x : v) c0 += (x - mean) * (x - mean);
  c0 /= static_cast<double>(n);
  // Flyvbjerg & Petersen: the error of the mean is sqrt(c0 / (n - 1)), and
  // its own standard error that over sqrt(2 (n - 1)) (Gaussian blocks).
  const double dof = static_cast<double>(n - 1);
  const double error = std::sqrt(c0 / dof);
  return {block_length, n, error, error / std::sqrt(2.0 * dof)};
}

bool rises_above(const BlockingLevel& later, double error) {
  return later.blocks >= kBlockingMinBlocks && later.error > error + kRiseSigmas * later.uncertainty;
}

}  // namespace

Blocking blocking_analysis(const std::vector<double>& series) {
  Blocking b;
  b.plateau_error = {kNaN, kNaN};
  std::vector<double> v = series;
  for (std::size_t length = 1; v.size() >= 2; length *= 2) {
    b.levels.push_back(level_of(v, length));
    std::vector<double> next(v.size() / 2);  // an odd last value is dropped
    for (std::size_t i = 0; i < next.size(); ++i) next[i] = 0.5 * (v[2 * i] + v[2 * i + 1]);
    v.swap(next);
  }
  if (b.levels.empty() || !(b.levels[0].error > 0.0)) return b;
  const double n = static_cast<double>(series.size());
  for (std::size_t k = 0; k + 1 < b.levels.size(); ++k) {
    const BlockingLevel& at = b.levels[k];
    const double length = static_cast<double>(at.block_length);
    const double r = at.error / b.levels[0].error;
    if (!(length * length * length > 2.0 * n * r * r * r * r)) continue;
    if (b.levels[k + 1].blocks < kBlockingMinBlocks) break;  // nothing longer can be confirmed either
    bool rise = false, dip = false;
    for (std::size_t j = k + 1; j < b.levels.size(); ++j) rise = rise || rises_above(b.levels[j], at.error);
    // A level whose error fell below a shorter level's meets criterion 1 by
    // chance: for positively correlated values the error does not fall as
    // blocks lengthen. (Anticorrelated values, whose error does fall, get no
    // plateau: their naive error is already an upper bound.)
    for (std::size_t j = 0; j < k; ++j) dip = dip || b.levels[j].error > at.error + kRiseSigmas * at.uncertainty;
    if (rise || dip) continue;
    b.plateau = true;
    b.plateau_level = k;
    b.plateau_error = {at.error, at.uncertainty};
    break;
  }
  return b;
}

bool error_understated(double reported_error, const Blocking& blocking) {
  if (std::isnan(reported_error)) return false;
  for (const auto& level : blocking.levels)
    if (rises_above(level, reported_error)) return true;
  return false;
}

ErrorCheck check_error(const std::vector<double>& series, double reported_error) {
  ErrorCheck c{{kNaN, kNaN}, false};
  for (double x : series)
    if (!std::isfinite(x)) return c;
  const Blocking b = blocking_analysis(series);
  c.plateau = b.plateau_error;
  c.understated = error_understated(reported_error, b);
  return c;
}

}  // namespace bagnold::schema
