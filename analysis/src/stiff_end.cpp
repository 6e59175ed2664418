// The stiff end: coordination against the binary-collision estimate, and B as k_n grows.
#include "bagnold/analysis/stiff_end.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "bagnold/analysis/matched_phi.hpp"
#include "bagnold/theory/contact.hpp"

#include "ruler_support.hpp"

namespace bagnold::analysis {

using namespace detail;

namespace {

// The stiffest believed LAMMPS chute per angle.
std::map<double, const StiffnessRow*> stiffest_per_angle(const std::vector<StiffnessRow>& rows) {
  std::map<double, const StiffnessRow*> out;
  for (const auto& r : rows)
    if (!out.count(r.run->theta) || r.run->kn > out[r.run->theta]->run->kn) out[r.run->theta] = &r;
  return out;
}

}  // namespace

std::vector<StiffnessRow> stiffness_rows(const Study& s, bool with_unbelieved) {
  std::vector<StiffnessRow> rows;
  for (const auto& c : s.chute) {
    if (c.engine != "lammps") continue;
    const bool believed = c.believed();
    if (!believed && !(with_unbelieved && std::isfinite(c.Z.mean))) continue;
    StiffnessRow r;
    r.run = &c;
    r.believed = believed;
    r.t_c = theory::silbert_contact(c.kn, c.en, c.et).t_c;
    const Estimate per_gd = ed_at(s, c.phi.mean, [](const EdRun& e) { return e.collision_rate; });
    r.nu_ed = {per_gd.mean * c.gammadot.mean, per_gd.error * c.gammadot.mean};
    r.nu_chute = c.collision_rate;
    r.Z_binary_ed = {r.nu_ed.mean * r.t_c, r.nu_ed.error * r.t_c};
    r.Z_binary_chute = {r.nu_chute.mean * r.t_c, r.nu_chute.error * r.t_c};
    r.kn_crossover_ed = std::isfinite(r.nu_ed.mean) && r.nu_ed.mean > 0
                            ? theory::crossover_stiffness(r.nu_ed.mean, c.en)
                            : kNaN;
    r.kn_crossover_chute = std::isfinite(r.nu_chute.mean) && r.nu_chute.mean > 0
                               ? theory::crossover_stiffness(r.nu_chute.mean, c.en)
                               : kNaN;
    r.de_over_ed = {de_over_ed(s, c, &Bagnold::xx), de_over_ed(s, c, &Bagnold::yy), de_over_ed(s, c, &Bagnold::zz),
                    de_over_ed(s, c, &Bagnold::xy)};
    r.de_over_ed_slabs = {de_over_ed_slabs(s, c, &Slab::Pxx, &Bagnold::xx, c.Bxx),
                          de_over_ed_slabs(s, c, &Slab::Pyy, &Bagnold::yy, c.Byy, &r.slabs_used),
                          de_over_ed_slabs(s, c, &Slab::Pzz, &Bagnold::zz, c.Bzz),
                          de_over_ed_slabs(s, c, &Slab::Pxy, &Bagnold::xy, c.Bxy)};
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& slab : c.bulk_slabs) lo = std::min(lo, slab.phi), hi = std::max(hi, slab.phi);
    r.phi_spread = c.bulk_slabs.empty() ? kNaN : hi - lo;
    r.slabs_bulk = static_cast<int>(c.bulk_slabs.size());
    // Conditioning: the phi offset whose change of ED's B_yy equals the slab-by-slab ratio.
    r.dlnB_dphi = ed_interpolated(s, c.phi.mean, [](const EdRun& e) { return e.Byy; }).log_slope;
    const Estimate q = r.de_over_ed_slabs.yy;
    r.phi_offset = q.mean > 0 && std::isfinite(r.dlnB_dphi) && r.dlnB_dphi != 0
                       ? Estimate{std::log(q.mean) / r.dlnB_dphi, q.error / q.mean / std::fabs(r.dlnB_dphi)}
                       : Estimate{kNaN, kNaN};
    rows.push_back(r);
  }
  return rows;
}

// Z at the stiffest spring: below 1 above 21 deg, below 1.5 at 21 deg.
std::vector<BinaryHold> binary_holds(const std::vector<StiffnessRow>& rows) {
  std::map<double, std::vector<const StiffnessRow*>> by_angle;
  for (const auto& r : rows) by_angle[r.run->theta].push_back(&r);
  std::vector<BinaryHold> out;
  for (auto& [theta, list] : by_angle) {
    std::sort(list.begin(), list.end(), [](auto* a, auto* b) { return a->run->kn < b->run->kn; });
    for (const auto& [label, member] : {std::pair{"ED", &StiffnessRow::Z_binary_ed},
                                        std::pair{"chute", &StiffnessRow::Z_binary_chute}}) {
      BinaryHold h{theta, label, false, kNaN};
      for (auto it = list.rbegin(); it != list.rend(); ++it) {
        const Estimate zb = (*it)->*member;
        if (!std::isfinite(zb.mean)) break;
        h.measured = true;
        if (std::fabs((*it)->run->Z.mean / zb.mean - 1.0) > 0.25) break;
        h.from = (*it)->run->kn;
      }
      out.push_back(h);
    }
  }
  return out;
}

Claim claim_z_above_21(const Study& s) {
  const auto at = [](const ChuteRun& c) { return near_kn(c.kn, 2e8) && c.theta > 21.0; };
  return chute_claim("mean coordination number Z < 1 at k_n = 2e8 for theta > 21 deg",
                     without_steady(s, "no steady chute at k_n = 2e8, theta > 21 deg", at), believed_chutes(s, at),
                     [](const ChuteRun& r) { return r.Z.mean < 1.0; }, z_text);
}

Claim claim_z_at_21(const Study& s) {
  const auto at = [](const ChuteRun& c) { return near_kn(c.kn, 2e8) && std::fabs(c.theta - 21) < 1e-6; };
  return chute_claim("at theta = 21 deg, Z < 1.5 at k_n = 2e8",
                     without_steady(s, "no steady chute at k_n = 2e8, theta = 21 deg", at), believed_chutes(s, at),
                     [](const ChuteRun& r) { return r.Z.mean < 1.5; }, z_text);
}

// The binary-collision crossover stiffness per angle, against the published ones.
Claim claim_crossover(const std::vector<StiffnessRow>& rows) {
  // "near": within a factor 3 (half a decade) of the published stiffness.
  Claim c{"binary-collision crossover t_c nu_c = 1 near k_n = 1.5e4 at 25 deg and near 2e6 at 21 deg (within a factor 3; nu_c from ED at the chute's phi and gammadot, else the chute's own rate of new contacts)",
          Verdict::not_measured, "needs steady chutes at 21 and 25 deg with a collision rate (ED's at their phi, or their own)"};
  const auto stiff = stiffest_per_angle(rows);
  std::string ev;
  bool all = true;
  int found = 0;
  std::vector<const ChuteRun*> used;
  for (const auto& [theta, expected] : {std::pair{25.0, 1.5e4}, std::pair{21.0, 2e6}}) {
    const auto it = stiff.find(theta);
    if (it == stiff.end()) continue;
    const StiffnessRow& r = *it->second;
    // ED's rate where the chute's phi is inside the ED sweep (the hard-sphere
    // rate the crossover is defined with); the chute's own rate elsewhere.
    const bool ed = std::isfinite(r.kn_crossover_ed);
    const double k = ed ? r.kn_crossover_ed : r.kn_crossover_chute;
    if (!std::isfinite(k)) continue;
    ++found;
    used.push_back(r.run);
    all = all && k / expected < 3.0 && expected / k < 3.0;
    ev += "theta=" + fmt_g(theta) + ": k_n* = " + fmt_g(k, 3) + (ed ? " (ED rate" : " (the chute's rate") +
          (ed && std::isfinite(r.kn_crossover_chute) ? "; " + fmt_g(r.kn_crossover_chute, 3) + " with the chute's" : "") +
          "; published " + fmt_g(expected, 2) + ", from the k_n = " + fmt_g(r.run->kn, 2) + " run at phi " +
          fmt_g(r.run->phi.mean, 4) + "); ";
  }
  if (found == 2) {
    c.verdict = all ? Verdict::held : Verdict::not_held;
    c.evidence = geometries(used) + ev;
  } else if (found) {
    c.evidence = geometries(used) + ev + "the other angle not measured";
  }
  return c;
}

// B_ij between the softest and the stiffest spring, per angle.
Claim claim_b_vs_kn(const Study& s) {
  Claim c{"B_ij change by less than 20 % when k_n goes from 2e5 to 2e8", Verdict::not_measured,
          "needs steady chutes at 2e5 and 2e8 at one angle"};
  std::string ev;
  bool all = true;
  std::vector<const ChuteRun*> used;
  for (const auto* soft : believed_chutes(s, [](const ChuteRun& x) { return near_kn(x.kn, 2e5); }))
    for (const auto* hard : believed_chutes(s, [](const ChuteRun& x) { return near_kn(x.kn, 2e8); })) {
      if (hard->theta != soft->theta || hard->preset != soft->preset) continue;
      used.insert(used.end(), {soft, hard});
      ev += "theta=" + fmt_g(soft->theta) + ":";
      for (const auto& [name, m] : {std::pair{"Byy", &Bagnold::yy}, std::pair{"Bxy", &Bagnold::xy},
                                    std::pair{"Bxx", &Bagnold::xx}, std::pair{"Bzz", &Bagnold::zz}}) {
        const Estimate r = ratio(hard->B().*m, soft->B().*m);
        all = all && std::fabs(r.mean - 1.0) < 0.2;
        ev += std::string(" ") + name + " " + pm_text(r);
      }
      ev += "; ";
    }
  if (!used.empty()) {
    c.verdict = all ? Verdict::held : Verdict::not_held;
    c.evidence = geometries(used) + "B(2e8)/B(2e5) " + ev;
  }
  return c;
}

}  // namespace bagnold::analysis
