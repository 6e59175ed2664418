#pragma once
// The homogeneous-shear ruler: soft spheres (bagnold shear --engine lammps)
// against hard spheres (bagnold ed) at the same phi, N and restitution, as
// the stiffness t_c gammadot falls (shared/SPEC.md "DE homogeneous shear",
// "Steady chutes, and how well each comparison is conditioned"). No base, no
// gravity, no mu(I) in between: B at equal phi is read directly, and its only
// amplifier is the steepness of B(phi), stated as the phi offset each ratio
// equals.
#include <functional>
#include <string>
#include <vector>

#include "bagnold/analysis/statistics.hpp"
#include "bagnold/analysis/study.hpp"
#include "bagnold/analysis/verdict.hpp"

namespace bagnold::analysis {

// Errors that hold for a DE shear summary: B_xx, B_yy, B_zz, B_xy, T and mu
// (from the B_xy/B_yy blocks) raised by hold_error over their blocks after
// the transient, which `blocks(key)` gives; returns the names it raised,
// comma-separated ("" none).
std::string hold_shear_errors(schema::ShearSummary& s,
                              const std::function<std::vector<double>(const std::string&)>& blocks);

// One DE shear point against the ED state of its phi.
struct ShearComparison {
  const ShearRun* de = nullptr;
  const EdRun* ed = nullptr;
  Estimate byy, bxy, mu, T;  // DE/ED
  // Conditioning: ED's d ln B_yy / d phi at this phi (from the neighbouring
  // ED states), and the phi offset whose B_yy change equals the B_yy ratio,
  // ln(ratio) / slope: the DE/ED difference stated as a phi error.
  double dlnB_dphi = 0;
  Estimate phi_offset;
};
std::vector<ShearComparison> shear_comparisons(const Study& s);

// The hard limit of one phi: each DE/ED ratio fitted linearly in t_c gammadot
// (the leading soft-sphere correction is of order nu t_c), weighted by the
// ratios' errors, over the points with t_c gammadot <= kMaxFitTcGd;
// the intercept at t_c gammadot = 0 with its error and the fit's chi^2 per
// degree of freedom. ok = at least 3 points.
constexpr double kMaxFitTcGd = 1e-3;
LinearFit fit_to_hard_limit(const std::vector<std::pair<double, Estimate>>& points);

// Each phi's fit takes only the points whose contacts are binary (the run's
// lifetimes: mean <= 1.2 t_c): where contacts endure, the stress is no longer
// a sum of collisions and the linear correction in t_c gammadot does not hold
// (dense phi stay enduring down to 6.3e-5).
struct ShearLimit {
  double phi = 0;
  LinearFit byy, bxy, mu, T;
  Estimate phi_offset;  // of the B_yy intercept (ln(intercept) / dlnB_dphi)
  double dlnB_dphi = 0;
};
std::vector<ShearLimit> shear_limits(const std::vector<ShearComparison>& rows);

// "DE approaches ED as k_n -> infinity" on this ruler: held when, at every phi
// with a fit, the intercepts of DE/ED of B_yy and of mu are within the
// family-wise band (familywise_z over the 2 intercepts of each phi) of 1;
// the evidence names each intercept and the phi offset the B_yy one equals.
Claim claim_shear_limit(const Study& s);

}  // namespace bagnold::analysis
