#pragma once
// The equal-I ruler: DE against ED at the chute's own inertial number, free of
// phi matching and of the fixed angle's amplification (mu and phi read
// directly; the tolerance of phi stated through ED's B(phi)).
#include <string>
#include <utility>
#include <vector>

#include "bagnold/analysis/rheology.hpp"
#include "bagnold/analysis/study.hpp"
#include "bagnold/analysis/verdict.hpp"

namespace bagnold::analysis {

// DE against ED at the chute's own I: ED's mu and phi interpolated linearly
// in I between the two ED states (the curve of ed_curve()) that bracket
// I_DE, "outside ED range" (inside = false) beyond them.
struct EqualIRow {
  const ChuteRun* run = nullptr;
  Estimate I, mu_de, stress_ratio, phi_de;
  bool inside = false;
  Estimate mu_ed, phi_ed;
  Estimate mu_ratio;   // mu_DE / mu_ED(I_DE)
  Estimate phi_diff;   // phi_DE - phi_ED(I_DE)
  // The phi shift that moves ED's B_yy by a factor 1.4 (the 40 % normal
  // tolerance, through ED's d ln B_yy / d phi between the same two states).
  double phi_tolerance = 0;
};
std::vector<EqualIRow> equal_i_rows(const Study& s);
// ED's I range (usable ED curve): NaN, NaN without two states.
std::pair<double, double> ed_I_range(const Study& s);

// The verdict of DE against ED at equal I at k_n = 2e5 and 2e8 (in verdicts()).
Claim claim_equal_i(const Study& s);

}  // namespace bagnold::analysis
