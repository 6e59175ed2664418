// The equal-I ruler: DE against ED at the chute's own I.
#include "bagnold/analysis/equal_i.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "bagnold/schema/format.hpp"
#include "bagnold/theory/contact.hpp"

namespace bagnold::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double err0(double e) { return std::isfinite(e) ? e : 0.0; }

// Evidence digits of the rheology rulers: three.
std::string fmt_g(double v, int digits = 3) { return schema::format_number(v, digits); }

}  // namespace

namespace {

struct EdCurves {
  std::vector<DataPoint> mu, phi, log_byy_vs_phi;  // x = I for mu and phi
  double I_lo = kNaN, I_hi = kNaN;
};

EdCurves ed_curves(const Study& s) {
  EdCurves c;
  double lo = INFINITY, hi = -INFINITY;
  for (const EdRun* e : ed_curve(s)) {
    const Estimate I = inertial_number(e->Byy);
    const Estimate mu = ed_mu(*e);
    if (!std::isfinite(I.mean) || !std::isfinite(mu.mean)) continue;
    c.mu.push_back({I, mu});
    c.phi.push_back({I, {e->phi, 0.0}});
    c.log_byy_vs_phi.push_back({{e->phi, 0.0}, {std::log(e->Byy.mean), 0.0}});
    lo = std::min(lo, I.mean), hi = std::max(hi, I.mean);
  }
  if (c.mu.size() >= 2) c.I_lo = lo, c.I_hi = hi;
  return c;
}

// d ln B_yy / d phi of ED between the two states that bracket phi.
double ed_log_slope(const EdCurves& c, double phi) {
  auto pts = c.log_byy_vs_phi;
  std::sort(pts.begin(), pts.end(), [](auto& a, auto& b) { return a.x.mean < b.x.mean; });
  for (std::size_t i = 0; i + 1 < pts.size(); ++i)
    if (phi >= pts[i].x.mean && phi <= pts[i + 1].x.mean && pts[i + 1].x.mean > pts[i].x.mean)
      return (pts[i + 1].y.mean - pts[i].y.mean) / (pts[i + 1].x.mean - pts[i].x.mean);
  return kNaN;
}

bool near_kn(double kn, double target) { return std::fabs(kn / target - 1.0) < 1e-3; }

}  // namespace

std::pair<double, double> ed_I_range(const Study& s) {
  const auto c = ed_curves(s);
  return {c.I_lo, c.I_hi};
}

std::vector<EqualIRow> equal_i_rows(const Study& s) {
  const EdCurves ed = ed_curves(s);
  std::vector<EqualIRow> rows;
  for (const auto& p : rheology_points(s)) {
    if (p.route != Route::de) continue;
    EqualIRow r;
    r.run = p.chute;
    r.I = p.I;
    r.mu_de = p.mu;
    r.stress_ratio = p.stress_ratio;
    r.phi_de = p.phi;
    r.mu_ed = interpolate_in_x(ed.mu, p.I);
    r.phi_ed = interpolate_in_x(ed.phi, p.I);
    r.inside = std::isfinite(r.mu_ed.mean) && std::isfinite(r.phi_ed.mean);
    if (r.inside) {
      r.mu_ratio = ratio(r.mu_de, r.mu_ed);
      r.phi_diff = {r.phi_de.mean - r.phi_ed.mean, std::hypot(err0(r.phi_de.error), err0(r.phi_ed.error))};
      const double slope = ed_log_slope(ed, r.phi_ed.mean);
      r.phi_tolerance = std::isfinite(slope) && slope != 0 ? std::log(1.4) / std::fabs(slope) : kNaN;
    } else {
      r.mu_ed = r.phi_ed = r.mu_ratio = r.phi_diff = {kNaN, kNaN};
      r.phi_tolerance = kNaN;
    }
    rows.push_back(r);
  }
  return rows;
}

std::vector<SlabEqualIRow> slab_equal_i_rows(const Study& s) {
  const EdCurves ed = ed_curves(s);
  const auto bulk = equal_i_rows(s);
  const auto local = local_points(s);
  std::vector<SlabEqualIRow> rows;
  for (const auto& c : s.chute) {
    SlabEqualIRow r;
    r.run = &c;
    r.I_lo = r.phi_lo = INFINITY;
    r.I_hi = r.phi_hi = -INFINITY;
    const double t = std::tan(c.theta * M_PI / 180.0);
    std::vector<Estimate> mus, ratios, diffs;
    for (const auto& p : local) {
      if (p.chute != &c) continue;
      ++r.slabs;
      r.I_lo = std::min(r.I_lo, p.I.mean), r.I_hi = std::max(r.I_hi, p.I.mean);
      r.phi_lo = std::min(r.phi_lo, p.phi.mean), r.phi_hi = std::max(r.phi_hi, p.phi.mean);
      mus.push_back(p.mu);
      if (p.mu.error > 0) r.balance_chi2 += std::pow((p.mu.mean - t) / p.mu.error, 2);
      const Estimate mu_ed = interpolate_in_x(ed.mu, p.I), phi_ed = interpolate_in_x(ed.phi, p.I);
      if (!std::isfinite(mu_ed.mean) || !std::isfinite(phi_ed.mean)) continue;
      ++r.inside;
      ratios.push_back(ratio(p.mu, mu_ed));
      diffs.push_back({p.phi.mean - phi_ed.mean, std::hypot(err0(p.phi.error), err0(phi_ed.error))});
    }
    if (r.slabs == 0) continue;
    r.mu = weighted_mean(mus);
    r.mu.error = std::max(r.mu.error, err0(c.stress_ratio.error));
    r.mu_ratio = weighted_mean(ratios);
    r.phi_diff = weighted_mean(diffs);
    // The slabs share the chute's slow fluctuations: no mean over them is
    // known better than the chute's bulk, whose block errors see those
    // fluctuations (its relative error of the stress ratio, its phi error),
    // nor better than the bulk row against ED where the bulk is in ED's range.
    if (c.stress_ratio.mean != 0 && std::isfinite(c.stress_ratio.mean))
      r.mu_ratio.error =
          std::max(r.mu_ratio.error, std::fabs(r.mu_ratio.mean) * err0(c.stress_ratio.error) / std::fabs(c.stress_ratio.mean));
    r.phi_diff.error = std::max(r.phi_diff.error, err0(c.phi.error));
    for (const auto& b : bulk) {
      if (b.run != &c || !b.inside) continue;
      r.mu_ratio.error = std::max(r.mu_ratio.error, err0(b.mu_ratio.error));
      r.phi_diff.error = std::max(r.phi_diff.error, err0(b.phi_diff.error));
    }
    rows.push_back(r);
  }
  return rows;
}

Claim claim_equal_i(const Study& s) {
  Claim c{"DE and ED agree at equal inertial number I at k_n = 2e5 and 2e8, free of phi matching (mu_DE, its measured B_xy/B_yy, "
          "within 20 % of ED's mu(I_DE), the shear tolerance; phi_DE - phi_ED(I_DE) within the phi shift that moves "
          "ED's B_yy by 40 %, the normal one; ED interpolated linearly in I between its states, never extrapolated)",
          Verdict::not_measured, "needs steady LAMMPS chutes at 2e5 and 2e8 inside ED's I range"};
  const auto range = ed_I_range(s);
  if (!std::isfinite(range.first)) {
    c.evidence = "no ED curve (two usable sheared ED states) to compare with";
    return c;
  }
  std::string ev = "ED I " + fmt_g(range.first, 3) + "-" + fmt_g(range.second, 3) + "; ";
  std::string outside;
  bool all = true, soft = false, hard = false;
  for (const auto& r : equal_i_rows(s)) {
    const ChuteRun& run = *r.run;
    const bool is_soft = near_kn(run.kn, 2e5), is_hard = near_kn(run.kn, 2e8);
    if (run.engine != "lammps" || !(is_soft || is_hard)) continue;
    const std::string at = "theta=" + fmt_g(run.theta, 3) + " kn=" + fmt_g(run.kn, 2);
    if (!r.inside) {
      outside += (outside.empty() ? "" : ", ") + at + " (I " + fmt_g(r.I.mean, 3) + ")";
      continue;
    }
    soft = soft || is_soft;
    hard = hard || is_hard;
    const bool mu_ok = std::fabs(r.mu_ratio.mean - 1.0) <= 0.2;
    const bool phi_ok = std::isfinite(r.phi_tolerance) && std::fabs(r.phi_diff.mean) <= r.phi_tolerance;
    all = all && mu_ok && phi_ok;
    ev += at + ": I " + fmt_g(r.I.mean, 3) + ", mu DE/ED " + fmt_g(r.mu_ratio.mean, 3) + "+-" +
          fmt_g(r.mu_ratio.error, 2) + ", phi DE-ED " + fmt_g(r.phi_diff.mean, 2) + "+-" + fmt_g(r.phi_diff.error, 2) +
          " (tolerance " + fmt_g(r.phi_tolerance, 2) + ")" + (mu_ok && phi_ok ? "" : mu_ok ? " phi off" : " mu off") +
          "; ";
  }
  if (!outside.empty()) ev += "outside ED range: " + outside + "; ";
  if (soft && hard) {
    c.verdict = all ? Verdict::held : Verdict::not_held;
    c.evidence = ev;
  } else {
    c.evidence = ev + (soft ? "no 2e8 chute" : hard ? "no 2e5 chute" : "no 2e5 or 2e8 chute") + " inside ED's I range";
  }
  return c;
}

EqualILimit equal_i_limit(const std::vector<EqualIRow>& rows) {
  EqualILimit l;
  std::vector<std::pair<double, Estimate>> mu, phi;
  for (const auto& r : rows) {
    const ChuteRun& c = *r.run;
    if (!r.inside || c.engine != "lammps" || !(c.kn > 0)) continue;
    const double x = theory::contact_duration(c.kn, theory::normal_damping(c.kn, c.en)) * c.gammadot.mean;
    if (!(x <= kEqualIMaxTcGd)) {
      ++l.beyond;
      continue;
    }
    l.used.push_back(&r);
    l.tc_gd.push_back(x);
    mu.push_back({x, r.mu_ratio});
    phi.push_back({x, r.phi_diff});
  }
  l.mu_ratio = fit_line(mu, kEqualIMaxTcGd);
  l.phi_diff = fit_line(phi, kEqualIMaxTcGd);
  return l;
}

Claim claim_equal_i_limit(const Study& s) {
  Claim c{"soft-sphere chutes approach hard spheres as k_n -> infinity at equal I: the intercepts at t_c gammadot -> 0 "
          "of mu DE/ED (measured B_xy/B_yy against ED's mu(I)) and of phi DE - ED are 1 and 0 within their errors",
          Verdict::not_measured,
          "needs >= 3 steady LAMMPS chutes inside ED's I range with t_c gammadot <= 1e-3 (k_n >~ 2e6 mg/d)"};
  const auto rows = equal_i_rows(s);
  const EqualILimit l = equal_i_limit(rows);
  auto text = [](const Estimate& e) { return fmt_g(e.mean, 4) + " +- " + fmt_g(e.error, 2); };
  if (!(l.mu_ratio.ok && l.phi_diff.ok)) {
    c.evidence += "; has " + std::to_string(l.used.size()) + (l.beyond ? " (and " + std::to_string(l.beyond) +
                                                                              " softer, beyond the fit's range)"
                                                                        : std::string());
    return c;
  }
  const double z = familywise_z(2);
  const bool ok_mu = std::fabs(l.mu_ratio.intercept.mean - 1) <= z * l.mu_ratio.intercept.error;
  const bool ok_phi = std::fabs(l.phi_diff.intercept.mean) <= z * l.phi_diff.intercept.error;
  c.verdict = ok_mu && ok_phi ? Verdict::held : Verdict::not_held;
  c.evidence = "mu DE/ED " + text(l.mu_ratio.intercept) + ", phi DE - ED " + text(l.phi_diff.intercept) + " at k_n -> inf over " +
               std::to_string(l.mu_ratio.points) + " chutes (chi^2/dof " + fmt_g(l.mu_ratio.chi2_dof, 2) + " and " +
               fmt_g(l.phi_diff.chi2_dof, 2) + "); band " + fmt_g(z, 3) + " sigma (family-wise over 2)";
  return c;
}

}  // namespace bagnold::analysis
