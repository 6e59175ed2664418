#pragma once
// The rheology convention of the field (shared/SPEC.md, "Inertial number and
// mu(I)"): friction coefficient mu and volume fraction phi against the
// inertial number I = gammadot d / sqrt(P / rho_p), with P = sigma_yy.
//
// Units: m = d = 1, so rho_p = m / (pi d^3 / 6) = 6/pi. With P = B_yy
// gammadot^2 every route gives I = sqrt(rho_p / B_yy) (no time unit is left):
//   steady chute          mu = its measured bulk B_xy/B_yy at its bulk I
//                         (tan theta beside it: the momentum balance's check);
//                         slab by slab where its profile carries the slabs'
//                         errors (local_points)
//   homogeneous-shear ED  mu = B_xy / B_yy, one point per phi
//   theory (ED's g_c)     mu = B_xy / B_yy of the Kumaran coefficients
// Errors by the delta method: dI/I = (1/2) dB_yy/B_yy; B_xy/B_yy with the two
// errors taken as independent (analysis::ratio).
//
// Fits, weighted least squares with the errors of both coordinates
// (effective variance, Orear, Am. J. Phys. 50, 912, 1982: sigma^2 =
// sigma_y^2 + f'(x)^2 sigma_x^2, iterated with the fit), parameter errors
// from the covariance (J^T W J)^-1, scaled by chi^2/dof where that exceeds 1:
//   mu(I)  = mu_s + (mu_2 - mu_s) / (1 + I_0 / I)
//            (Jop, Forterre & Pouliquen, Nature 441, 727, 2006); >= 3 points
//   phi(I) = phi_c - b I
//            (GDR MiDi, Eur. Phys. J. E 14, 341, 2004; da Cruz et al.,
//            Phys. Rev. E 72, 021309, 2005); >= 2 points
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "bagnold/analysis/statistics.hpp"
#include "bagnold/analysis/study.hpp"

namespace bagnold::analysis {

// rho_p = m / (pi d^3 / 6) for m = d = 1.
inline constexpr double kParticleDensity = 1.9098593171027440;  // 6/pi

// I = sqrt(rho_p / B_yy) with error I/2 * dB_yy/B_yy; NaN unless B_yy > 0.
Estimate inertial_number(const Estimate& Byy);
// mu = B_xy / B_yy with independent errors; NaN unless B_yy > 0.
Estimate friction_coefficient(const Estimate& Bxy, const Estimate& Byy);

// One point of a curve y(x) with an error on each coordinate (a NaN error
// counts as 0). `share` is the point's share of the fit's degrees of
// freedom: 1 for an independent point; less for one of a set of correlated
// points that together carry fewer independent measurements than points.
struct DataPoint {
  Estimate x, y;
  double share = 1.0;
};

// A fit's outcome. `ok` false: `reason` says why there is no number (e.g.
// "not enough points (2; mu(I) needs 3)") and `params` are NaN.
struct Fit {
  bool ok = false;
  std::string reason;
  std::vector<std::string> names;  // mu_s, mu_2, I_0 or phi_c, b
  std::vector<Estimate> params;
  int points = 0;
  double chi2 = 0;       // with the effective variances
  double dof = 0;        // the points' shares (their number when independent) - parameters
  double error_scale = 1;  // sqrt(chi2/dof) where > 1, else 1
  std::string note;      // how the errors were made where not the plain way
  double x_lo = 0, x_hi = 0;  // the range of the fitted x
};

double mu_of_I(double I, double mu_s, double mu_2, double I_0);
Fit fit_mu_of_I(const std::vector<DataPoint>& points);
Fit fit_phi_of_I(const std::vector<DataPoint>& points);

// y at x.mean by linear interpolation between the two points of `curve`
// (any order) that bracket it in x; NaN outside [min x, max x] (never
// extrapolated). The error carries the bracketing points' y errors, and
// the x errors of x and of the two points through the local slope.
Estimate interpolate_in_x(const std::vector<DataPoint>& curve, const Estimate& x);

// --- The study's points, fits and equal-I comparison ---

enum class Route { de, ed, theory };
const char* to_string(Route r);

struct RheologyPoint {
  Route route = Route::de;
  std::string engine;    // DE: lammps or liggghts
  std::string geometry;  // DE: the chute preset
  double theta = 0, kn = 0;  // DE
  std::int64_t n = 0;        // ED and theory: the ED run's size
  Estimate phi, I, mu;
  Estimate stress_ratio;  // measured B_xy/B_yy (the chute's block ratio; = mu for ED and theory)
  const ChuteRun* chute = nullptr;
  const EdRun* ed = nullptr;
  double slab_y = std::numeric_limits<double>::quiet_NaN();  // a local point's slab centre; NaN: a bulk point
  // Shares of the fits' degrees of freedom (DataPoint::share) of mu and phi.
  double share_mu = 1.0, share_phi = 1.0;
};
// Every believed chute (each engine and stiffness), every usable sheared ED
// state (seeds combined), and theory at each of those states' collision g_c
// (its error from g_c's error, by a central difference).
std::vector<RheologyPoint> rheology_points(const Study& s);
// The local rheology: one point per bulk slab of each believed chute whose
// profile carries its slabs' errors (Slab::local()): the slab's measured
// stress ratio, I = sqrt(rho_p / B_yy) of the slab, and its phi, each with
// its block error. Neighbouring slabs share velocity samples through
// gammadot's central difference, so their errors are not independent.
std::vector<RheologyPoint> local_points(const Study& s);
// The points the fits use: rheology_points with each chute that has local
// points replaced by them, the other chutes by their bulk point. A chute's
// slabs share its slow fluctuations, so together they may carry no more
// than its bulk point: for each of I, mu and phi, with sigma_ind^2 =
// 1 / sum_k 1/sigma_k^2 (what the bulk's error would be were the slabs
// independent) and sigma_b the bulk point's block error, every slab's error
// is scaled by f = sqrt(max(1, sigma_b^2 / sigma_ind^2)), so that the slabs
// together weigh as the bulk point, and each slab's share of the degrees of
// freedom is 1/f^2 (the chute's effective number of independent slabs
// divided among them). Independent slabs keep their errors and count one
// each; wholly correlated ones count as one point.
std::vector<RheologyPoint> fit_points(const Study& s);

// One route's fits: DE per (engine, geometry, k_n); ED and theory per N.
struct RheologyFit {
  Route route = Route::de;
  std::string engine, geometry;
  double kn = 0;
  std::int64_t n = 0;
  std::string label;  // e.g. "DE lammps narrow k_n = 2e+05", "ED N = 500"
  Fit mu, phi;
  double I_lo = 0, I_hi = 0;  // the I range of its points
  int local_chutes = 0;       // chutes among its points read slab by slab
  int runs = 0;               // the runs its points come from (a chute read slab by slab is one)
};
std::vector<RheologyFit> rheology_fits(const std::vector<RheologyPoint>& points);

// mu_s of a DE fit against the angles where its chutes flow and stop: the
// lowest angle with a flowing chute (steady or accelerating) at that
// engine, geometry and k_n bounds theta_stop from above, the highest angle
// with a no-flow chute from below.
struct StopAngle {
  double lowest_flowing = 0;   // deg; NaN when none
  std::string lowest_flowing_status;
  double highest_no_flow = 0;  // deg; NaN when no no-flow run on disk
  double tan_flowing = 0, tan_no_flow = 0;  // their tangents
  double mu_s_above_flowing = 0;           // (mu_s - tan_flowing) / mu_s's error; NaN without both
};
StopAngle stop_angle(const Study& s, const RheologyFit& fit);

}  // namespace bagnold::analysis
