// The like-for-like ruler: the DE chute against the ED chute of the same angle.
#include "bagnold/analysis/like_for_like.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "bagnold/analysis/rheology.hpp"

#include "ruler_support.hpp"

namespace bagnold::analysis {

using namespace detail;

namespace {
// How well an ED chute serves as the reference of its (geometry, theta):
// lower is better; ties go to the shortest TC duration (the largest k_n, no
// TC at all first), the closest to plain hard spheres.
int reference_rank(const ChuteRun& e) { return (e.believed() ? 0 : 2) + (e.from_state ? 1 : 0); }
double tc_stiffness(const ChuteRun& e) { return e.kn > 0 ? e.kn : INFINITY; }
// How far from steady: |(B_xy/B_yy)/tan theta - 1| in its errors (then the
// steadier of two starts of the same chute is the reference).
double unsteadiness(const ChuteRun& e) {
  const auto& t = e.tan_theta_check;
  return std::isfinite(t.mean) && t.error > 0 ? std::fabs(t.mean - 1.0) / t.error : INFINITY;
}
}  // namespace

namespace {

// d mu / d I of ED at I: the slope between the two ED states (of the ED
// curve) whose I bracket it; NaN outside them.
double ed_mu_slope(const Study& s, double I) {
  std::vector<std::pair<double, double>> pts;
  for (const auto* e : ed_curve(s)) {
    const double i = inertial_number(e->Byy).mean, m = ed_mu(*e).mean;
    if (std::isfinite(i) && std::isfinite(m)) pts.push_back({i, m});
  }
  std::sort(pts.begin(), pts.end());
  for (std::size_t k = 0; k + 1 < pts.size(); ++k)
    if (I >= pts[k].first && I <= pts[k + 1].first && pts[k + 1].first > pts[k].first)
      return (pts[k + 1].second - pts[k].second) / (pts[k + 1].first - pts[k].first);
  return kNaN;
}

}  // namespace

std::vector<LikeRow> like_for_like(const Study& s) {
  std::vector<LikeRow> rows;
  for (const auto& d : s.chute) {
    if (d.engine != "lammps" || !d.believed()) continue;
    const ChuteRun* best = nullptr;
    for (const auto& e : s.chute) {
      // A transient ED chute may stand as the reference marked not believed (it enters no verdict).
      if (e.engine != "ed" || e.preset != d.preset || std::fabs(e.theta - d.theta) > 1e-6 ||
          !(schema::usable(e.status) || e.status == schema::Status::transient))
        continue;
      const bool same_rank = best && reference_rank(e) == reference_rank(*best);
      if (!best || reference_rank(e) < reference_rank(*best) ||
          (same_rank && tc_stiffness(e) > tc_stiffness(*best)) ||
          (same_rank && tc_stiffness(e) == tc_stiffness(*best) && unsteadiness(e) < unsteadiness(*best)))
        best = &e;
    }
    if (!best) continue;
    LikeRow r;
    r.de = &d;
    r.ed = best;
    r.ed_believed = best->believed();
    r.byy = ratio(d.Byy, best->Byy);
    r.bxy = ratio(d.Bxy, best->Bxy);
    r.gammadot = ratio(d.gammadot, best->gammadot);
    r.dphi = {d.phi.mean - best->phi.mean, std::hypot(d.phi.error, best->phi.error)};
    // Conditioning: at a fixed angle tan theta = mu(I) and B_yy = rho_p / I^2, so a B_yy ratio r is an
    // I offset -I ln(r) / 2 and a mu offset mu'(I) times that, mu'(I) from the ED states bracketing the
    // DE chute's I (SPEC: d ln B_yy / d mu = -2 / (I mu'(I))).
    r.I = inertial_number(d.Byy).mean;
    r.dmu_dI = ed_mu_slope(s, r.I);
    r.mu_offset = r.byy.mean > 0 && std::isfinite(r.dmu_dI)
                      ? Estimate{-r.dmu_dI * r.I * std::log(r.byy.mean) / 2,
                                 std::fabs(r.dmu_dI) * r.I * r.byy.error / r.byy.mean / 2}
                      : Estimate{kNaN, kNaN};
    rows.push_back(r);
  }
  return rows;
}

std::vector<LocalRheologyRow> local_rheology(const Study& s) {
  std::vector<LocalRheologyRow> rows;
  for (const auto& c : s.chute) {
    if (c.engine != "ed" || !schema::usable(c.status) || c.bulk_slabs.empty()) continue;
    const double phi = c.phi.mean;
    const Estimate byy = ed_at(s, phi, [](const EdRun& e) { return e.Byy; });
    const Estimate bxy = ed_at(s, phi, [](const EdRun& e) { return e.Bxy; });
    const Estimate t = ed_at(s, phi, [](const EdRun& e) { return e.T; });
    if (!std::isfinite(byy.mean)) continue;
    LocalRheologyRow r;
    r.chute = &c;
    r.byy = ratio(c.Byy, byy);
    r.bxy = ratio(c.Bxy, bxy);
    double t_sum = 0, g2 = 0;
    for (const auto& sl : c.bulk_slabs) t_sum += sl.T, g2 += sl.gammadot * sl.gammadot;
    r.t_chute = g2 > 0 ? t_sum / g2 : kNaN;
    r.t_shear = t;
    r.t_over_gd2 = ratio({r.t_chute, 0.0}, t);
    r.mu_chute = c.Bxy.mean / c.Byy.mean;
    r.mu_shear = ratio(Estimate{c.Bxy.mean / r.bxy.mean, 0.0}, Estimate{c.Byy.mean / r.byy.mean, 0.0}).mean;
    rows.push_back(r);
  }
  return rows;
}

// The same claim measured like for like: DE against the hard-sphere chute
// of the same geometry and angle, no phi matching.
Claim claim_like_for_like(const Study& s) {
  Claim c{"like for like: DE (k_n = 2e5 and 2e8) and the ED chute of the same angle, base and depth agree in the "
          "dense region (within 40 % normal, 20 % shear)",
          Verdict::not_measured, "needs steady DE chutes at 2e5 and 2e8 and a steady ED chute (B_xy/B_yy = tan theta) at one angle"};
  std::string ev;
  bool all = true, soft = false, hard = false, unbelieved = false;
  for (const auto& r : like_for_like(s)) {
    const bool is_soft = near_kn(r.de->kn, 2e5), is_hard = near_kn(r.de->kn, 2e8);
    if (!(is_soft || is_hard)) continue;
    if (!r.ed_believed) {
      unbelieved = true;
      continue;
    }
    soft = soft || is_soft;
    hard = hard || is_hard;
    all = all && std::fabs(r.byy.mean - 1) <= 0.4 && std::fabs(r.bxy.mean - 1) <= 0.2;
    ev += "theta=" + fmt_g(r.de->theta) + " kn=" + fmt_g(r.de->kn, 2) + ": DE/ED Byy " + pm_text(r.byy) + ", Bxy " +
          pm_text(r.bxy) + ", phi DE-ED " + pm_text(r.dphi) + "; ";
  }
  if (soft && hard) {
    c.verdict = all ? Verdict::held : Verdict::not_held;
    c.evidence = ev;
  } else if (!ev.empty()) {
    c.evidence = ev + (soft ? "no 2e8 run" : "no 2e5 run") + " beside a steady ED chute";
  }
  if (unbelieved) c.evidence += (c.evidence.empty() ? "" : " ") + std::string("(ED chutes not steady at some angles: not used)");
  return c;
}

}  // namespace bagnold::analysis
