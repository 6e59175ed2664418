#pragma once
// The equal-I ruler: DE against ED at the chute's own inertial number, free of
// phi matching and of the fixed angle's amplification (mu and phi read
// directly; the tolerance of phi stated through ED's B(phi)).
#include <string>
#include <utility>
#include <vector>

#include "bagnold/analysis/rheology.hpp"
#include "bagnold/analysis/statistics.hpp"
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

// The local rheology slab by slab, per chute whose profile carries its
// slabs' errors (local_points):
// - the momentum balance slab by slab: a steady chute uniform in x has
//   -P_xy/P_yy = tan theta at every height, so each bulk slab's stress ratio
//   is compared with tan theta: chi^2 over the slabs (dof = slabs);
// - DE against ED at each slab's own I, where inside ED's range: weighted
//   means over those slabs of mu_DE/mu_ED(I_k) and phi_DE - phi_ED(I_k).
//   Each mean's error is scaled by sqrt(chi^2/dof) where that exceeds 1 (the
//   slabs scatter beyond their errors) and never falls below the chute's
//   bulk errors (its stress ratio's relative error, its phi error), nor
//   below the bulk row's where the bulk is inside ED's range: the slabs
//   share the flow's slow fluctuations, which no scatter between them shows
//   (neighbours also share velocities through gammadot's central
//   difference); the bulk's block error does.
struct SlabEqualIRow {
  const ChuteRun* run = nullptr;
  int slabs = 0, inside = 0;  // bulk slabs read, and those inside ED's I range
  double I_lo = 0, I_hi = 0, phi_lo = 0, phi_hi = 0;
  Estimate mu;                // weighted mean of the slabs' stress ratios (error >= the bulk stress ratio's)
  double balance_chi2 = 0;    // sum over slabs of ((mu_k - tan theta) / err_k)^2
  Estimate mu_ratio, phi_diff;  // NaN without a slab inside ED's range
};
std::vector<SlabEqualIRow> slab_equal_i_rows(const Study& s);

// The verdict of DE against ED at equal I at k_n = 2e5 and 2e8 (in verdicts()).
Claim claim_equal_i(const Study& s);

// The k_n -> infinity limit of this ruler: mu DE/ED and phi DE - ED of the
// LAMMPS chutes inside ED's I range against each chute's own t_c gammadot
// (the contact time of its k_n and e_n times its bulk gammadot), pooled over
// the angles (at equal I the angle is no variable of the local rheology),
// fitted by a weighted line (fit_line) over t_c gammadot <= kEqualIMaxTcGd:
// the intercepts at t_c gammadot = 0, with their errors.
constexpr double kEqualIMaxTcGd = 1e-3;
struct EqualILimit {
  LinearFit mu_ratio, phi_diff;
  std::vector<const EqualIRow*> used;  // the rows fitted, in equal_i_rows' order
  std::vector<double> tc_gd;           // their t_c gammadot
  int beyond = 0;                      // rows inside ED's range but stiffness-softer than the fit's range
};
EqualILimit equal_i_limit(const std::vector<EqualIRow>& rows);

// "DE approaches ED as k_n -> infinity at equal I": held when both
// intercepts (mu DE/ED at 1, phi DE - ED at 0) are within the family-wise
// band of 2; the evidence names them with their fits' chi^2 per degree of
// freedom (no amplifier: at equal I mu and phi are read directly).
Claim claim_equal_i_limit(const Study& s);

}  // namespace bagnold::analysis
