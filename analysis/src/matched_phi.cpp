// The matched-phi ruler: DE (and theory) against ED at the chute's phi.
#include "bagnold/analysis/matched_phi.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "bagnold/theory/kinetic.hpp"
#include "bagnold/theory/pair_distribution.hpp"

#include "ruler_support.hpp"

namespace bagnold::analysis {

using namespace detail;

// DE / ED at the chute's bulk phi, the ED error including the chute's phi
// error carried through the ED curve's slope.
Estimate de_over_ed(const Study& s, const ChuteRun& c, Estimate Bagnold::*component) {
  const auto ed = ed_interpolated(s, c.phi.mean, [component](const EdRun& e) { return e.B().*component; });
  if (!std::isfinite(ed.value.mean)) return {kNaN, kNaN};
  const double phi_term = std::isfinite(c.phi.error) ? ed.log_slope * c.phi.error : 0.0;
  const Estimate ed_with_phi{ed.value.mean, ed.value.mean * std::hypot(ed.value.error / ed.value.mean, phi_term)};
  return ratio(c.B().*component, ed_with_phi);
}

// Slab by slab over the bulk slabs inside the ED sweep: sum of P_slab over the
// sum of B_ED(phi_slab) gammadot_slab^2. NaN unless at least half the bulk
// slabs lie inside the sweep. Its error is the bulk ratio's relative error
// (slabs of one run are not independent samples).
Estimate de_over_ed_slabs(const Study& s, const ChuteRun& c, double Slab::*stress, Estimate Bagnold::*component,
                          const Estimate& bulk, int* used) {
  double num = 0, den = 0;
  int n = 0;
  for (const auto& slab : c.bulk_slabs) {
    const auto ed = ed_interpolated(s, slab.phi, [component](const EdRun& e) { return e.B().*component; });
    if (!std::isfinite(ed.value.mean) || !std::isfinite(slab.*stress) || !std::isfinite(slab.gammadot)) continue;
    num += slab.*stress;
    den += ed.value.mean * slab.gammadot * slab.gammadot;
    ++n;
  }
  if (used) *used = n;
  if (n == 0 || !(den > 0) || 2 * n < static_cast<int>(c.bulk_slabs.size()) || !std::isfinite(bulk.mean))
    return {kNaN, kNaN};
  const double m = num / den;
  return {m, m * bulk.error / bulk.mean};
}


std::vector<TheoryRow> theory_rows(const Study& s) {
  std::vector<TheoryRow> rows;
  auto add = [&](double phi, double gc, const char* source, double en, double et) {
    if (!(std::isfinite(gc) && gc > 0 && phi > 0 && phi < theory::kPhiRandomClose)) return;
    const auto b = theory::bagnold_coefficients(phi, gc, en, et);
    rows.push_back({phi, gc, source, b.T, b.Bxx, b.Byy, b.Bzz, b.Bxy});
  };
  for (const auto& e : s.ed) {
    if (!schema::usable(e.status) || !(e.en < 1.0)) continue;
    add(e.phi, e.gc_collision.mean, "ed-collision", e.en, e.et);
    add(e.phi, e.gc_rdf.mean, "ed-rdf", e.en, e.et);
    add(e.phi, theory::gc_torquato(e.phi), "torquato", e.en, e.et);
  }
  return rows;
}

std::vector<Agreement> agreements(const Study& s) {
  std::vector<Agreement> out;
  const std::pair<const char*, Estimate Bagnold::*> components[] = {
      {"Bxx", &Bagnold::xx}, {"Byy", &Bagnold::yy}, {"Bzz", &Bagnold::zz}, {"Bxy", &Bagnold::xy}};
  // theory (with the ED collision-rate g_c) / ED
  for (const auto& e : s.ed) {
    if (!schema::usable(e.status) || !(e.en < 1.0) || !(e.gc_collision.mean > 0)) continue;
    const auto b = theory::bagnold_coefficients(e.phi, e.gc_collision.mean, e.en, e.et);
    const double th[] = {b.Bxx, b.Byy, b.Bzz, b.Bxy};
    for (int k = 0; k < 4; ++k)
      out.push_back({"theory/ED", "phi=" + fmt_g(e.phi) + " N=" + std::to_string(e.n), components[k].first,
                     ratio({th[k], 0.0}, e.B().*components[k].second)});
  }
  // DE / ED at the chute's bulk phi
  for (const auto& c : s.chute) {
    if (c.engine != "lammps" || !c.believed()) continue;
    for (const auto& [name, member] : components) {
      const Estimate r = de_over_ed(s, c, member);
      if (!std::isfinite(r.mean)) continue;
      out.push_back({"DE/ED", "theta=" + fmt_g(c.theta) + " kn=" + fmt_g(c.kn) + " phi=" + fmt_g(c.phi.mean), name, r});
    }
  }
  // LIGGGHTS / LAMMPS at equal theta, kn, both started directly, each on
  // its own random base (the runs from one state: engine_rows)
  for (const auto& lg : s.chute) {
    if (lg.engine != "liggghts" || !lg.believed()) continue;
    for (const auto& lm : s.chute) {
      if (lm.engine != "lammps" || !lm.believed() || lm.continued() || lm.theta != lg.theta || lm.kn != lg.kn)
        continue;
      const std::string at = "theta=" + fmt_g(lg.theta) + " kn=" + fmt_g(lg.kn) + " (own bases)";
      for (const auto& [name, member] : components) out.push_back({"LIGGGHTS/LAMMPS", at, name, ratio(lg.B().*member, lm.B().*member)});
      out.push_back({"LIGGGHTS/LAMMPS", at, "Z", ratio(lg.Z, lm.Z)});
    }
  }
  // Stiffness continuation / direct start at equal theta, kn: the error
  // continuation introduces.
  for (const auto& ct : s.chute) {
    if (ct.engine != "lammps" || !ct.continued() || !ct.believed()) continue;
    for (const auto& d : s.chute) {
      if (d.engine != "lammps" || d.continued() || !d.believed() || d.theta != ct.theta || d.kn != ct.kn) continue;
      const std::string at = "theta=" + fmt_g(ct.theta) + " kn=" + fmt_g(ct.kn) + " from kn=" + fmt_g(ct.kn_start);
      for (const auto& [name, member] : components) out.push_back({"continued/direct", at, name, ratio(ct.B().*member, d.B().*member)});
      out.push_back({"continued/direct", at, "Z", ratio(ct.Z, d.Z)});
      out.push_back({"continued/direct", at, "phi", ratio({ct.phi.mean, 0.0}, {d.phi.mean, 0.0})});
    }
  }
  return out;
}

// DE against ED slab by slab at 2e5 and 2e8, and theory against DE.
Claim claim_de_ed_theory(const Study& s, const std::vector<StiffnessRow>& rows) {
  Claim c{"DE (k_n = 2e5 and 2e8) and ED agree in the dense region, and theory with both (within 40 % normal, 20 % shear; DE/ED slab by slab at the chute's phi)",
          Verdict::not_measured, "needs steady chutes at 2e5 and 2e8 inside the ED phi range"};
  std::string ev;
  bool all = true, soft = false, hard = false;
  std::vector<const ChuteRun*> used;
  for (const auto& r : rows) {
    const bool is_soft = near_kn(r.run->kn, 2e5), is_hard = near_kn(r.run->kn, 2e8);
    if (!(is_soft || is_hard) || !std::isfinite(r.de_over_ed_slabs.yy.mean)) continue;
    soft = soft || is_soft;
    hard = hard || is_hard;
    used.push_back(r.run);
    const Estimate yy = r.de_over_ed_slabs.yy, xy = r.de_over_ed_slabs.xy;
    all = all && std::fabs(yy.mean - 1) <= 0.4 && std::fabs(xy.mean - 1) <= 0.2;
    ev += "theta=" + fmt_g(r.run->theta) + " kn=" + fmt_g(r.run->kn, 2) + ": DE/ED Byy " + pm_text(yy) + ", Bxy " +
          pm_text(xy) + "; ";
    // Theory needs ED's g_c at the bulk phi, which the slabs' comparison
    // does not: a bulk mean outside the ED sweep has none.
    const Estimate gc = ed_at(s, r.run->phi.mean, [](const EdRun& e) { return Estimate{e.gc_collision.mean, 0.0}; });
    if (std::isfinite(gc.mean) && gc.mean > 0) {
      const auto th = theory::bagnold_coefficients(r.run->phi.mean, gc.mean, r.run->en, r.run->et);
      const double th_de_yy = th.Byy / r.run->Byy.mean, th_de_xy = th.Bxy / r.run->Bxy.mean;
      all = all && std::fabs(th_de_yy - 1) <= 0.4 && std::fabs(th_de_xy - 1) <= 0.2;
      ev += "theory/DE Byy " + fmt_g(th_de_yy, 3) + ", Bxy " + fmt_g(th_de_xy, 3) + "; ";
    } else {
      ev += "theory/DE not measured (bulk phi " + fmt_g(r.run->phi.mean, 4) + " outside the ED sweep); ";
    }
  }
  if (soft && hard) {
    c.verdict = all ? Verdict::held : Verdict::not_held;
    c.evidence = geometries(used) + ev;
  } else if (!used.empty()) {
    c.evidence = geometries(used) + ev + (soft ? "no 2e8 run" : "no 2e5 run") + " inside the ED phi range";
  }
  return c;
}

// Theory with the measured g_c against ED.
Claim claim_theory_vs_ed(const Study& s) {
  Claim c{"theory with the measured g_c within 40 % (normal) and 20 % (shear) of ED",
          Verdict::not_measured, "no complete ED run"};
  double worst_normal = 0, worst_shear = 0;
  int count = 0;
  for (const auto& a : agreements(s)) {
    if (a.comparison != "theory/ED" || !std::isfinite(a.ratio.mean)) continue;
    ++count;
    double& worst = a.quantity == "Bxy" ? worst_shear : worst_normal;
    worst = std::max(worst, std::fabs(a.ratio.mean - 1.0));
  }
  if (count) {
    c.verdict = worst_normal <= 0.4 && worst_shear <= 0.2 ? Verdict::held : Verdict::not_held;
    c.evidence = "largest deviation: normal " + fmt_g(100 * worst_normal, 3) + " %, shear " +
                 fmt_g(100 * worst_shear, 3) + " % over " + std::to_string(count / 4) + " ED runs";
  }
  return c;
}

}  // namespace bagnold::analysis
