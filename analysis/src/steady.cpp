#include "bagnold/analysis/steady.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "bagnold/schema/format.hpp"

namespace bagnold::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string pct(const schema::Estimate& e) {
  return schema::format_number(100 * e.mean, 3) + " +- " + schema::format_number(100 * e.error, 2) + " %";
}

// Least-squares slope of values against their index and its standard error
// (AR(1)-inflated, schema::ar1_error_factor; NaN with fewer than 3).
schema::Estimate slope_of(const std::vector<double>& v) {
  const std::size_t n = v.size();
  if (n < 3) return {kNaN, kNaN};
  double sx = 0, sy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sx += static_cast<double>(i);
    sy += v[i];
  }
  const double mx = sx / static_cast<double>(n), my = sy / static_cast<double>(n);
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sxx += (static_cast<double>(i) - mx) * (static_cast<double>(i) - mx);
    sxy += (static_cast<double>(i) - mx) * (v[i] - my);
  }
  const double b = sxy / sxx;
  double ss = 0;
  std::vector<double> residuals;
  for (std::size_t i = 0; i < n; ++i) {
    residuals.push_back(v[i] - my - b * (static_cast<double>(i) - mx));
    ss += residuals.back() * residuals.back();
  }
  // Block means of a chute are correlated by its slow breathing: the error inflated as every route's.
  return {b, std::sqrt(ss / static_cast<double>(n - 2) / sxx) * schema::ar1_error_factor(residuals)};
}

// A trend is beyond the limit when it is more than kTrendLimit and more than 2 of its errors from 0.
bool beyond(const schema::Estimate& change) {
  if (!std::isfinite(change.mean)) return false;
  const double e = std::isfinite(change.error) ? change.error : 0.0;
  return std::fabs(change.mean) > kTrendLimit && std::fabs(change.mean) > 2 * e;
}

}  // namespace

SteadyTest steady_test(const SteadyInput& in) {
  SteadyTest t;
  const double m = in.tan_theta_check.mean, e = in.tan_theta_check.error;
  t.force_balance_tolerance = std::max(std::isfinite(e) ? 3 * e : 0.0, kForceBalanceFloor);
  t.ux_change = {kNaN, kNaN};
  if (std::isfinite(in.ux_trend.mean) && in.blocks > 0 && std::fabs(in.ux.mean) > 0)
    t.ux_change = {in.ux_trend.mean * in.blocks / std::fabs(in.ux.mean),
                   in.ux_trend.error * in.blocks / std::fabs(in.ux.mean)};
  t.gammadot_change = {kNaN, kNaN};
  if (in.gammadot_blocks.size() >= 3) {
    double mean = 0;
    for (double g : in.gammadot_blocks) mean += g;
    mean /= static_cast<double>(in.gammadot_blocks.size());
    const auto s = slope_of(in.gammadot_blocks);
    const double n = static_cast<double>(in.gammadot_blocks.size());
    if (std::fabs(mean) > 0) t.gammadot_change = {s.mean * n / std::fabs(mean), s.error * n / std::fabs(mean)};
  }
  std::string why;
  if (!std::isfinite(m)) {
    why = "no force balance (B_xy/B_yy not measured)";
  } else if (std::fabs(m - 1) > t.force_balance_tolerance) {
    why = "force balance (B_xy/B_yy)/tan(theta) = " + schema::format_number(m, 4) + " +- " +
          schema::format_number(e, 2) + " misses 1 by more than " + schema::format_number(t.force_balance_tolerance, 2);
  }
  auto add = [&](const std::string& w) { why += (why.empty() ? "" : "; ") + w; };
  if (beyond(t.ux_change)) add("bulk u_x changes by " + pct(t.ux_change) + " over the window (limit 2 %)");
  if (beyond(t.gammadot_change)) add("bulk gammadot changes by " + pct(t.gammadot_change) + " over the window (limit 2 %)");
  t.why = why;
  t.steady = why.empty();
  return t;
}

void judge_steady(schema::ChuteSummary& c, const SteadyInput& in) {
  const SteadyTest steady = steady_test(in);
  c.force_balance_tolerance = steady.force_balance_tolerance;
  c.ux_window_change = steady.ux_change;
  c.gammadot_change = steady.gammadot_change;
  if (c.status == schema::Status::steady && !steady.steady) {
    c.status = schema::Status::transient;
    c.reason = steady.why;
  }
}

}  // namespace bagnold::analysis
