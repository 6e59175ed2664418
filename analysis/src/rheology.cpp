#include "bagnold/analysis/rheology.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <tuple>

#include "bagnold/schema/format.hpp"
#include "bagnold/theory/kinetic.hpp"
#include "bagnold/theory/pair_distribution.hpp"

namespace bagnold::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = 3.14159265358979323846;

double err0(double e) { return std::isfinite(e) ? e : 0.0; }

std::string fmt_g(double v, int digits = 3) { return schema::format_number(v, digits); }

Fit no_fit(std::vector<std::string> names, int points, std::string reason) {
  Fit f;
  f.names = std::move(names);
  f.params.assign(f.names.size(), Estimate{kNaN, kNaN});
  f.points = points;
  f.reason = std::move(reason);
  f.chi2 = kNaN;
  return f;
}

// The points' degrees of freedom: a sum of fractional shares (1/n of a
// chute's n slabs), snapped to the whole number it rounds to where it lies
// within 1e-9 of one, so that the dof tests (== 0, >= 1) see six sixths as 1.
double shares(const std::vector<DataPoint>& pts) {
  double n = 0;
  for (const auto& p : pts) n += p.share;
  const double whole = std::round(n);
  return std::fabs(n - whole) < 1e-9 ? whole : n;
}

int distinct_x(const std::vector<DataPoint>& pts) {
  std::vector<double> xs;
  for (const auto& p : pts) xs.push_back(p.x.mean);
  std::sort(xs.begin(), xs.end());
  return static_cast<int>(std::unique(xs.begin(), xs.end()) - xs.begin());
}

// The effective variances sigma_y^2 + f'(x)^2 sigma_x^2 at the current fit.
// All zero (no error anywhere): unit weights, and `unweighted` is set.
std::vector<double> effective_weights(const std::vector<DataPoint>& pts, const std::function<double(double)>& slope,
                                      bool& unweighted) {
  std::vector<double> var(pts.size());
  double smallest = INFINITY;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double s = slope(pts[i].x.mean);
    var[i] = std::pow(err0(pts[i].y.error), 2) + s * s * std::pow(err0(pts[i].x.error), 2);
    if (var[i] > 0) smallest = std::min(smallest, var[i]);
  }
  unweighted = !std::isfinite(smallest);
  std::vector<double> w(pts.size(), 1.0);
  // A point without any error of its own among points with errors takes the
  // smallest variance of the set (never an infinite weight).
  if (!unweighted)
    for (std::size_t i = 0; i < pts.size(); ++i) w[i] = 1.0 / (var[i] > 0 ? var[i] : smallest);
  return w;
}

// Weighted least squares of y = a + c g(x) (a linear model in two
// parameters); chi^2 through `chi2`.
Eigen::Vector2d linear_two(const std::vector<DataPoint>& pts, const std::vector<double>& w,
                           const std::function<double(double)>& g, double* chi2) {
  Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
  Eigen::Vector2d r = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Eigen::Vector2d j(1.0, g(pts[i].x.mean));
    A += w[i] * j * j.transpose();
    r += w[i] * pts[i].y.mean * j;
  }
  const Eigen::Vector2d p = A.ldlt().solve(r);
  if (chi2) {
    double c = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) c += w[i] * std::pow(pts[i].y.mean - p(0) - p(1) * g(pts[i].x.mean), 2);
    *chi2 = c;
  }
  return p;
}

// Parameter errors from the covariance (J^T W J)^-1, scaled by chi^2/dof
// where that exceeds 1; NaN errors when J^T W J is singular.
void set_errors(Fit& f, const Eigen::MatrixXd& J, const std::vector<double>& w, const Eigen::VectorXd& p,
                bool unweighted) {
  Eigen::MatrixXd JtWJ = Eigen::MatrixXd::Zero(J.cols(), J.cols());
  for (Eigen::Index i = 0; i < J.rows(); ++i) JtWJ += w[i] * J.row(i).transpose() * J.row(i);
  Eigen::FullPivLU<Eigen::MatrixXd> lu(JtWJ);
  f.params.clear();
  const double reduced = f.dof > 0 ? f.chi2 / f.dof : kNaN;
  f.error_scale = 1.0;
  if (unweighted) {
    // No error on any point: the scatter about the fit is the only scale.
    f.error_scale = f.dof > 0 ? std::sqrt(reduced) : kNaN;
    f.note = "no point has an error: unweighted, parameter errors from the scatter about the fit";
  } else if (f.dof >= 1 && reduced > 1) {
    // chi^2/dof estimates the error scale only from at least one degree of freedom.
    f.error_scale = std::sqrt(reduced);
  } else if (f.dof == 0) {
    f.note = "as many points as parameters: errors from the points' errors alone";
  } else if (f.dof > 0 && f.dof < 1) {
    f.note = "less than one independent point beyond the parameters (correlated slabs): errors from the points' "
             "errors alone";
  } else if (!(f.dof > 0)) {
    f.note = "fewer independent points than parameters (correlated slabs): errors from the points' errors alone";
  }
  if (lu.rank() < J.cols()) {
    for (Eigen::Index k = 0; k < p.size(); ++k) f.params.push_back({p(k), kNaN});
    f.note += std::string(f.note.empty() ? "" : "; ") + "singular covariance: the parameters are not all constrained";
    return;
  }
  const Eigen::MatrixXd C = lu.inverse();
  for (Eigen::Index k = 0; k < p.size(); ++k)
    f.params.push_back({p(k), std::sqrt(std::max(C(k, k), 0.0)) * f.error_scale});
}

constexpr int kMaxIterations = 200;

// The parameters of phi(I) = phi_c - b I and mu(I) = mu_s + (mu_2 - mu_s)/(1 + I_0/I), in fit order.
const std::vector<std::string>& phi_of_I_names() {
  static const std::vector<std::string> names = {"phi_c", "b"};
  return names;
}
const std::vector<std::string>& mu_of_I_names() {
  static const std::vector<std::string> names = {"mu_s", "mu_2", "I_0"};
  return names;
}

}  // namespace

Estimate inertial_number(const Estimate& Byy) {
  if (!(Byy.mean > 0)) return {kNaN, kNaN};
  const double I = std::sqrt(kParticleDensity / Byy.mean);
  return {I, 0.5 * I * Byy.error / Byy.mean};
}

Estimate friction_coefficient(const Estimate& Bxy, const Estimate& Byy) {
  if (!(Byy.mean > 0) || !std::isfinite(Bxy.mean)) return {kNaN, kNaN};
  return ratio(Bxy, Byy);
}

double mu_of_I(double I, double mu_s, double mu_2, double I_0) { return mu_s + (mu_2 - mu_s) / (1.0 + I_0 / I); }

Fit fit_phi_of_I(const std::vector<DataPoint>& in) {
  std::vector<DataPoint> pts;
  for (const auto& p : in)
    if (std::isfinite(p.x.mean) && std::isfinite(p.y.mean)) pts.push_back(p);
  const int n = static_cast<int>(pts.size());
  if (n < 2) return no_fit(phi_of_I_names(), n, "not enough points (" + std::to_string(n) + "; phi(I) needs 2)");
  if (distinct_x(pts) < 2) return no_fit(phi_of_I_names(), n, "not enough points (one value of I)");
  // phi = phi_c + c I with c = -b; the effective variance needs the slope,
  // so start unweighted and iterate the weights with the fit.
  const auto g = [](double x) { return x; };
  std::vector<double> w(pts.size(), 1.0);
  Eigen::Vector2d p = linear_two(pts, w, g, nullptr);
  bool unweighted = false, converged = false;
  double chi2 = 0;
  for (int it = 0; it < kMaxIterations && !converged; ++it) {
    const double c = p(1);
    w = effective_weights(pts, [c](double) { return c; }, unweighted);
    const Eigen::Vector2d next = linear_two(pts, w, g, &chi2);
    converged = (next - p).norm() <= 1e-12 * (1.0 + p.norm());
    p = next;
  }
  Fit f;
  f.ok = true;
  f.names = phi_of_I_names();
  f.points = n;
  f.chi2 = chi2;
  f.dof = shares(pts) - 2;
  Eigen::MatrixXd J(n, 2);
  for (int i = 0; i < n; ++i) J.row(i) << 1.0, -pts[i].x.mean;  // d phi / d(phi_c, b)
  Eigen::VectorXd q(2);
  q << p(0), -p(1);
  set_errors(f, J, w, q, unweighted);
  if (!converged) f.note += std::string(f.note.empty() ? "" : "; ") + "weights not converged";
  f.x_lo = INFINITY, f.x_hi = -INFINITY;
  for (const auto& pt : pts) f.x_lo = std::min(f.x_lo, pt.x.mean), f.x_hi = std::max(f.x_hi, pt.x.mean);
  return f;
}

Fit fit_mu_of_I(const std::vector<DataPoint>& in) {
  const std::vector<std::string>& names = mu_of_I_names();
  std::vector<DataPoint> pts;
  for (const auto& p : in)
    if (std::isfinite(p.x.mean) && p.x.mean > 0 && std::isfinite(p.y.mean)) pts.push_back(p);
  const int n = static_cast<int>(pts.size());
  if (n < 3) return no_fit(names, n, "not enough points (" + std::to_string(n) + "; mu(I) needs 3)");
  if (distinct_x(pts) < 3) return no_fit(names, n, "not enough points (fewer than 3 values of I)");
  // For a fixed I_0 the model is linear in (mu_s, mu_2 - mu_s): the best
  // (mu_s, mu_2) follow by weighted least squares, and chi^2 is a function of
  // I_0 alone (variable projection), minimised over ln I_0 on a grid and
  // then by golden section. A minimum at the edge of the grid means the data
  // do not constrain I_0 (mu linear in I, or flat): no numbers then.
  constexpr double kLnLo = -9.210340371976182;  // ln 1e-4
  constexpr double kLnHi = 6.907755278982137;   // ln 1e3
  constexpr int kGrid = 641;
  std::vector<double> w(pts.size(), 1.0);
  double I0 = 0, chi2 = 0;
  Eigen::Vector2d lin = Eigen::Vector2d::Zero();
  bool unweighted = false, converged = false, at_edge = false;
  auto best_for = [&](double ln_I0, double* c2) {
    const double i0 = std::exp(ln_I0);
    return linear_two(pts, w, [i0](double x) { return 1.0 / (1.0 + i0 / x); }, c2);
  };
  auto chi2_at = [&](double ln_I0) {
    double c2 = 0;
    best_for(ln_I0, &c2);
    return c2;
  };
  for (int it = 0; it < kMaxIterations && !converged; ++it) {
    int k_best = 0;
    double c_best = INFINITY;
    for (int k = 0; k < kGrid; ++k) {
      const double c2 = chi2_at(kLnLo + (kLnHi - kLnLo) * k / (kGrid - 1));
      if (c2 < c_best) c_best = c2, k_best = k;
    }
    // At the edge the weights still follow the edge value, so that a
    // minimum inside the range can appear once the data are weighted.
    at_edge = k_best == 0 || k_best == kGrid - 1;
    const double step = (kLnHi - kLnLo) / (kGrid - 1);
    double ln_I0 = kLnLo + step * k_best;
    if (!at_edge) {
      double a = kLnLo + step * (k_best - 1), b = kLnLo + step * (k_best + 1);
      const double r = 0.5 * (std::sqrt(5.0) - 1.0);
      double x1 = b - r * (b - a), x2 = a + r * (b - a), f1 = chi2_at(x1), f2 = chi2_at(x2);
      for (int g = 0; g < 200 && b - a > 1e-14; ++g) {
        if (f1 < f2) b = x2, x2 = x1, f2 = f1, x1 = b - r * (b - a), f1 = chi2_at(x1);
        else a = x1, x1 = x2, f1 = f2, x2 = a + r * (b - a), f2 = chi2_at(x2);
      }
      ln_I0 = 0.5 * (a + b);
    }
    const Eigen::Vector2d next = best_for(ln_I0, &chi2);
    const double next_I0 = std::exp(ln_I0);
    // chi^2 is flat to round-off over ~1e-8 of I_0 at its minimum: converged
    // is a change far below any parameter error, not round-off.
    converged = it > 0 && std::fabs(next_I0 - I0) <= 1e-7 * next_I0 && (next - lin).norm() <= 1e-9 * (1 + lin.norm());
    I0 = next_I0;
    lin = next;
    const double delta = lin(1);
    w = effective_weights(pts, [delta, I0](double x) { return delta * I0 / ((x + I0) * (x + I0)); }, unweighted);
  }
  if (at_edge)
    return no_fit(names, n,
                  "I_0 not constrained: the best fit lies at the edge of the search range 1e-4 <= I_0 <= 1e3 (mu "
                  "linear in I or flat over these points)");
  // chi^2 with the final weights.
  lin = best_for(std::log(I0), &chi2);
  const double mu_s = lin(0), delta = lin(1);
  Fit f;
  f.ok = true;
  f.names = names;
  f.points = n;
  f.chi2 = chi2;
  f.dof = shares(pts) - 3;
  Eigen::MatrixXd J(n, 3);
  for (int i = 0; i < n; ++i) {
    const double x = pts[i].x.mean, g = 1.0 / (1.0 + I0 / x);
    J.row(i) << 1.0 - g, g, -delta * x / ((x + I0) * (x + I0));
  }
  Eigen::VectorXd p(3);
  p << mu_s, mu_s + delta, I0;
  set_errors(f, J, w, p, unweighted);
  if (!converged) f.note += std::string(f.note.empty() ? "" : "; ") + "weights not converged";
  f.x_lo = INFINITY, f.x_hi = -INFINITY;
  for (const auto& pt : pts) f.x_lo = std::min(f.x_lo, pt.x.mean), f.x_hi = std::max(f.x_hi, pt.x.mean);
  return f;
}

Estimate interpolate_in_x(const std::vector<DataPoint>& in, const Estimate& x) {
  std::vector<DataPoint> c;
  for (const auto& p : in)
    if (std::isfinite(p.x.mean) && std::isfinite(p.y.mean)) c.push_back(p);
  std::sort(c.begin(), c.end(), [](const DataPoint& a, const DataPoint& b) { return a.x.mean < b.x.mean; });
  if (!std::isfinite(x.mean)) return {kNaN, kNaN};
  for (std::size_t i = 0; i + 1 < c.size(); ++i) {
    const DataPoint &a = c[i], &b = c[i + 1];
    if (x.mean < a.x.mean || x.mean > b.x.mean || b.x.mean == a.x.mean) continue;
    const double w = (x.mean - a.x.mean) / (b.x.mean - a.x.mean);
    const double slope = (b.y.mean - a.y.mean) / (b.x.mean - a.x.mean);
    const double y = (1 - w) * a.y.mean + w * b.y.mean;
    const double ey2 = std::pow((1 - w) * err0(a.y.error), 2) + std::pow(w * err0(b.y.error), 2);
    const double ex2 = std::pow(err0(x.error), 2) + std::pow((1 - w) * err0(a.x.error), 2) +
                       std::pow(w * err0(b.x.error), 2);
    return {y, std::sqrt(ey2 + slope * slope * ex2)};
  }
  return {kNaN, kNaN};
}

const char* to_string(Route r) {
  switch (r) {
    case Route::de: return "DE";
    case Route::ed: return "ED";
    case Route::theory: return "theory";
  }
  return "?";
}

namespace {
// A chute's point before its measurements: which run it is.
RheologyPoint de_point(const ChuteRun& c) {
  RheologyPoint p;
  p.route = Route::de;
  p.engine = c.engine;
  p.geometry = c.preset;
  p.theta = c.theta;
  p.kn = c.kn;
  p.chute = &c;
  return p;
}
}  // namespace

std::vector<RheologyPoint> rheology_points(const Study& s) {
  std::vector<RheologyPoint> out;
  for (const auto& c : s.chute) {
    if (!c.believed()) continue;
    RheologyPoint p = de_point(c);
    p.phi = c.phi;
    p.I = inertial_number(c.Byy);
    // mu is the measured stress ratio (SPEC: never set to tan theta, whose difference from it is how far
    // the flow is from steady; the report prints tan theta beside it as the check).
    p.stress_ratio = std::isfinite(c.stress_ratio.mean) ? c.stress_ratio : friction_coefficient(c.Bxy, c.Byy);
    p.mu = p.stress_ratio;
    if (std::isfinite(p.I.mean)) out.push_back(p);
  }
  for (const auto& e : s.ed) {
    if (!schema::usable(e.status) || !(e.shear > 0)) continue;
    RheologyPoint p;
    p.route = Route::ed;
    p.n = e.n;
    p.phi = {e.phi, 0.0};
    p.I = inertial_number(e.Byy);
    p.mu = ed_mu(e);
    p.stress_ratio = p.mu;
    p.ed = &e;
    if (std::isfinite(p.I.mean)) out.push_back(p);
    // Theory at this state's collision-rate g_c; mu and I move together with
    // g_c, so their errors come from g_c's by a central difference.
    const double gc = e.gc_collision.mean;
    if (!(e.en < 1.0) || !(gc > 0) || !(e.phi > 0 && e.phi < theory::kPhiRandomClose)) continue;
    const auto at = [&](double chi) {
      const auto b = theory::bagnold_coefficients(e.phi, chi, e.en, e.et);
      return std::pair{std::sqrt(kParticleDensity / b.Byy), b.Bxy / b.Byy};
    };
    const auto [I, mu] = at(gc);
    double dI = 0, dmu = 0;
    const double egc = err0(e.gc_collision.error);
    if (egc > 0) {
      const double h = 1e-4 * gc;
      const auto hi = at(gc + h), lo = at(gc - h);
      dI = std::fabs(hi.first - lo.first) / (2 * h) * egc;
      dmu = std::fabs(hi.second - lo.second) / (2 * h) * egc;
    }
    RheologyPoint t;
    t.route = Route::theory;
    t.n = e.n;
    t.phi = {e.phi, 0.0};
    t.I = {I, dI};
    t.mu = {mu, dmu};
    t.stress_ratio = t.mu;
    t.ed = &e;
    out.push_back(t);
  }
  return out;
}

std::vector<RheologyPoint> local_points(const Study& s) {
  std::vector<RheologyPoint> out;
  for (const auto& c : s.chute) {
    if (!c.believed()) continue;
    for (const auto& sl : c.bulk_slabs) {
      if (!sl.local()) continue;
      RheologyPoint p = de_point(c);
      p.phi = {sl.phi, sl.phi_err};
      p.I = inertial_number({sl.Byy, sl.Byy_err});
      p.mu = {sl.mu, sl.mu_err};
      p.stress_ratio = p.mu;
      p.slab_y = sl.y;
      if (std::isfinite(p.I.mean)) out.push_back(p);
    }
  }
  return out;
}

std::vector<RheologyPoint> fit_points(const Study& s) {
  auto local = local_points(s);
  std::vector<RheologyPoint> out;
  std::map<const ChuteRun*, const RheologyPoint*> bulk;
  const auto all = rheology_points(s);
  for (const auto& p : all) {
    const bool has_local =
        p.chute != nullptr && std::any_of(local.begin(), local.end(), [&](const RheologyPoint& l) { return l.chute == p.chute; });
    if (has_local) bulk[p.chute] = &p;
    else out.push_back(p);
  }
  // Per coordinate over a chute's slabs: f^2 = sigma_b^2 / sigma_ind^2 (at
  // least 1), and the slabs with an error, n. Each slab's error is scaled by
  // f, so the slabs together weigh as the bulk point; each counts 1/min(f^2, n)
  // of a point, so the chute counts at least the one point its bulk is. A
  // chute without a bulk point, or whose bulk or slabs carry no error, takes
  // f^2 = n: its slabs weigh as one of them.
  struct Inflation {
    double f2 = 1, n = 0;
  };
  const auto inflation = [&](const ChuteRun* c, const RheologyPoint* b, Estimate RheologyPoint::*field) {
    Inflation x;
    double inverse = 0;
    for (const auto& p : local)
      if (p.chute == c && (p.*field).error > 0) inverse += 1.0 / ((p.*field).error * (p.*field).error), x.n += 1;
    const double be = b != nullptr ? err0((b->*field).error) : 0.0;
    if (b == nullptr || !(be > 0) || !(inverse > 0)) x.f2 = std::max(1.0, x.n);
    else x.f2 = std::max(1.0, be * be * inverse);
    return x;
  };
  std::map<const ChuteRun*, std::array<Inflation, 3>> f2;
  for (const auto& p : local) {
    if (f2.count(p.chute)) continue;
    const auto b = bulk.find(p.chute);
    const RheologyPoint* bp = b == bulk.end() ? nullptr : b->second;
    f2[p.chute] = {inflation(p.chute, bp, &RheologyPoint::I), inflation(p.chute, bp, &RheologyPoint::mu),
                   inflation(p.chute, bp, &RheologyPoint::phi)};
  }
  const auto share = [](const Inflation& x) { return 1.0 / std::max(1.0, std::min(x.f2, x.n)); };
  for (auto& p : local) {
    const auto& [fI, fmu, fphi] = f2.at(p.chute);
    p.I.error *= std::sqrt(fI.f2);
    p.mu.error *= std::sqrt(fmu.f2);
    p.stress_ratio.error *= std::sqrt(fmu.f2);
    p.phi.error *= std::sqrt(fphi.f2);
    p.share_mu = share(fmu);
    p.share_phi = share(fphi);
  }
  out.insert(out.end(), local.begin(), local.end());
  return out;
}

std::vector<RheologyFit> rheology_fits(const std::vector<RheologyPoint>& points) {
  using Key = std::tuple<int, std::string, std::string, double, std::int64_t>;
  std::map<Key, std::vector<const RheologyPoint*>> groups;
  for (const auto& p : points) {
    const Key k = p.route == Route::de ? Key{0, p.engine, p.geometry, p.kn, 0}
                                       : Key{p.route == Route::ed ? 1 : 2, "", "", 0.0, p.n};
    groups[k].push_back(&p);
  }
  std::vector<RheologyFit> out;
  for (const auto& [k, list] : groups) {
    RheologyFit f;
    f.route = list.front()->route;
    f.engine = std::get<1>(k);
    f.geometry = std::get<2>(k);
    f.kn = std::get<3>(k);
    f.n = std::get<4>(k);
    // An ED chute (engine "ed") is a chute of hard spheres: its k_n names its TC duration.
    f.label = f.route == Route::de ? (f.engine == "ed" ? "ED chute " + (f.geometry.empty() ? "?" : f.geometry) +
                                                             " TC of k_n = " + fmt_g(f.kn, 3)
                                                       : "DE " + f.engine + " " + (f.geometry.empty() ? "?" : f.geometry) +
                                                             " k_n = " + fmt_g(f.kn, 3))
              : f.route == Route::ed ? "ED N = " + std::to_string(f.n)
                                     : "theory (ED g_c) N = " + std::to_string(f.n);
    std::vector<DataPoint> mu, phi;
    f.I_lo = INFINITY, f.I_hi = -INFINITY;
    std::vector<const ChuteRun*> local;
    int bulk_points = 0;
    for (const auto* p : list) {
      if (std::isfinite(p->slab_y)) {
        if (std::find(local.begin(), local.end(), p->chute) == local.end()) local.push_back(p->chute);
      } else {
        ++bulk_points;
      }
      f.I_lo = std::min(f.I_lo, p->I.mean), f.I_hi = std::max(f.I_hi, p->I.mean);
      mu.push_back({p->I, p->mu, p->share_mu});
      phi.push_back({p->I, p->phi, p->share_phi});
    }
    f.local_chutes = static_cast<int>(local.size());
    f.runs = bulk_points + f.local_chutes;
    // The slabs of one chute span a range of I but sit at one angle: a curve
    // needs as many runs as parameters, whatever their slabs. (Without local
    // points every point is a run, and the fit's own count says so.)
    const auto too_few = [&](int need) { return f.local_chutes > 0 && f.runs < need; };
    const auto runs_note = [&](int need, const char* what) {
      return "not enough runs (" + std::to_string(f.runs) + ", " + std::to_string(f.local_chutes) +
             " of them slab by slab; " + what + " needs " + std::to_string(need) + ")";
    };
    f.mu = too_few(3) ? no_fit(mu_of_I_names(), static_cast<int>(mu.size()), runs_note(3, "mu(I)"))
                      : fit_mu_of_I(mu);
    f.phi = too_few(2) ? no_fit(phi_of_I_names(), static_cast<int>(phi.size()), runs_note(2, "phi(I)"))
                       : fit_phi_of_I(phi);
    out.push_back(f);
  }
  return out;
}

StopAngle stop_angle(const Study& s, const RheologyFit& fit) {
  StopAngle a{kNaN, "", kNaN, kNaN, kNaN, kNaN};
  if (fit.route != Route::de) return a;
  for (const auto& c : s.chute) {
    if (c.engine != fit.engine || c.preset != fit.geometry || c.kn != fit.kn) continue;
    if (c.status == schema::Status::no_flow) {
      if (!(a.highest_no_flow >= c.theta)) a.highest_no_flow = c.theta;
    } else if (c.status == schema::Status::steady || c.status == schema::Status::accelerating) {
      if (!(a.lowest_flowing <= c.theta)) a.lowest_flowing = c.theta, a.lowest_flowing_status = schema::to_string(c.status);
    }
  }
  a.tan_flowing = std::tan(a.lowest_flowing * M_PI / 180.0);
  a.tan_no_flow = std::tan(a.highest_no_flow * M_PI / 180.0);
  const Estimate ms = fit.mu.ok ? fit.mu.params[0] : Estimate{kNaN, kNaN};
  a.mu_s_above_flowing = fit.mu.ok && std::isfinite(a.tan_flowing) && ms.error > 0 ? (ms.mean - a.tan_flowing) / ms.error : kNaN;
  return a;
}

}  // namespace bagnold::analysis
