#pragma once
// Steady means steady (shared/SPEC.md, "Steady chutes"): a chute (DE or ED)
// is steady when its force balance holds, |(B_xy/B_yy)/tan(theta) - 1| <=
// max(3 sigma, 1 %), and neither its bulk u_x nor its bulk gammadot has a
// trend beyond 2 % over the window (the slope of the block means times the
// blocks, relative to the mean: "beyond" = more than 2 % and more than 2 of
// its own errors from 0). The fix's own status ("steady": u_x changes by less
// than 15 %) is the first test; this one decides what a comparison may use.
// One function for the command (bagnold chute's status) and the report (which
// judges every file by it, whatever its status was written with).
#include <string>
#include <vector>

#include "bagnold/schema/estimate.hpp"
#include "bagnold/schema/summary.hpp"

namespace bagnold::analysis {

struct SteadyInput {
  schema::Estimate tan_theta_check;  // (B_xy/B_yy)/tan(theta)
  schema::Estimate ux;               // bulk mean u_x
  schema::Estimate ux_trend;         // slope of the block means of u_x, per block
  double blocks = 0;                 // blocks of the window
  std::vector<double> gammadot_blocks;  // block means of the bulk gammadot (empty: not known)
};

struct SteadyTest {
  bool steady = false;
  double force_balance_tolerance = 0;  // max(3 sigma, 1 %)
  schema::Estimate ux_change;          // signed relative change of u_x over the window
  schema::Estimate gammadot_change;    // the same for gammadot (NaN: not known)
  std::string why;                     // what misses, with its numbers; "" when steady
};

constexpr double kForceBalanceFloor = 0.01;
constexpr double kTrendLimit = 0.02;

SteadyTest steady_test(const SteadyInput& in);

// The test applied to a chute's summary: its distance from steady recorded
// (force_balance_tolerance, ux_window_change, gammadot_change), and a status
// steady that fails the test made transient, with what misses as the reason.
void judge_steady(schema::ChuteSummary& c, const SteadyInput& in);

}  // namespace bagnold::analysis
