// The published claims that are not one ruler's, and the list of every verdict in the report's order.
#include "bagnold/analysis/claims.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "bagnold/analysis/equal_i.hpp"
#include "bagnold/analysis/engine_check.hpp"
#include "bagnold/analysis/like_for_like.hpp"
#include "bagnold/analysis/matched_phi.hpp"
#include "bagnold/analysis/shear_ruler.hpp"
#include "bagnold/analysis/starts.hpp"
#include "bagnold/theory/pair_distribution.hpp"

#include "ruler_support.hpp"

namespace bagnold::analysis {

using namespace detail;

namespace {

std::vector<const EdRun*> sheared_runs(const Study& s) {
  std::vector<const EdRun*> sheared;
  for (const auto& e : s.ed)
    if (schema::usable(e.status) && e.en < 1.0 && e.shear > 0) sheared.push_back(&e);
  return sheared;
}

// Sheared g_c against the equilibrium (Torquato) value.
Claim claim_gc_vs_equilibrium(const std::vector<const EdRun*>& sheared) {
  Claim c{"sheared g_c is 10-100x the equilibrium (Torquato) value", Verdict::not_measured, "no complete ED run"};
  double lo = INFINITY, hi = 0;
  for (const auto* e : sheared) {
    if (!(e->gc_collision.mean > 0)) continue;
    const double r = e->gc_collision.mean / theory::gc_torquato(e->phi);
    lo = std::min(lo, r);
    hi = std::max(hi, r);
  }
  if (hi > 0) {
    c.verdict = lo >= 10 && hi <= 100 ? Verdict::held : Verdict::not_held;
    c.evidence = "g_c(ED collisions)/g_c(Torquato) from " + fmt_g(lo, 3) + " to " + fmt_g(hi, 3);
  }
  return c;
}

// The two g_c estimates of the study.
Claim claim_gc_estimates(const std::vector<const EdRun*>& sheared) {
  // The study's two estimates: the collision rate (Enskog's chi) and g(r)
  // extrapolated to contact from 60 bins on d < r < 3d. The structural pair
  // of shared/SPEC.md (fine histogram, flux) is reported beside it.
  Claim c{"the two g_c estimates agree within 10 % (the study's: collision rate vs g(r) at contact from 60 bins)",
          Verdict::not_measured, "no complete ED run"};
  bool all = true;
  std::string ev;
  for (const auto* e : sheared) {
    if (!(e->gc_collision.mean > 0) || !std::isfinite(e->gc_rdf.mean)) continue;
    const double r = e->gc_collision.mean / e->gc_rdf.mean;
    all = all && std::fabs(r - 1) <= 0.1;
    ev += "phi=" + fmt_g(e->phi, 3) + " N=" + std::to_string(e->n) + ": collision/g(r) " + fmt_g(r, 3);
    if (std::isfinite(e->gc_flux.mean) && std::isfinite(e->gc_rdf_fine.mean))
      ev += ", structural: fine histogram/flux " + fmt_g(e->gc_rdf_fine.mean / e->gc_flux.mean, 3) +
            (std::fabs(e->gc_rdf_fine.mean / e->gc_flux.mean - 1) <= 0.1 ? " (agree)" : " (histogram does not resolve the peak)") +
            ", collision/flux " + fmt_g(e->gc_collision.mean / e->gc_flux.mean, 3);
    ev += "; ";
  }
  if (!ev.empty()) {
    c.verdict = all ? Verdict::held : Verdict::not_held;
    c.evidence = ev;
  }
  return c;
}

// ED normal stress differences.
Claim claim_normal_stresses(const Study& s) {
  Claim c{"B_xx = B_yy within 1 % (or within the errors: 95 % family-wise) and B_zz < B_yy (ED)",
          Verdict::not_measured, "no complete ED run"};
  std::vector<const EdRun*> runs;
  for (const auto& e : s.ed)
    if (schema::usable(e.status) && std::isfinite(e.Bxx.mean)) runs.push_back(&e);
  if (!runs.empty()) {
    const double z = familywise_z(static_cast<int>(runs.size()));
    bool all = true;
    double worst = 0, worst_sigma = 0;
    for (const auto* e : runs) {
      // The run's own block ratio where it has one (correlated errors);
      // else B_xx/B_yy with the two errors taken as independent.
      const bool own = std::isfinite(e->Bxx_over_Byy.mean) && std::isfinite(e->Bxx_over_Byy.error);
      const auto r = own ? e->Bxx_over_Byy : ratio(e->Bxx, e->Byy);
      const double dev = std::fabs(r.mean - 1.0);
      if (dev > worst) worst = dev, worst_sigma = dev / r.error;
      all = all && (dev <= 0.01 || dev <= z * r.error) && e->Bzz.mean < e->Byy.mean;
    }
    c.verdict = all ? Verdict::held : Verdict::not_held;
    c.evidence = "largest |B_xx/B_yy - 1| = " + fmt_g(100 * worst, 3) + " % (" + fmt_g(worst_sigma, 3) +
                 " sigma) over " + std::to_string(runs.size()) + " runs (errors band " + fmt_g(z, 3) + " sigma)";
  }
  return c;
}

// Order parameters and system size of the sheared ED states.
Claim claim_random_and_size(const std::vector<const EdRun*>& sheared) {
  Claim c{"the sheared states are random (Q6 < 0.05, in-plane q6 < 0.01) and N = 2048 agrees with N = 500 within 2 %",
          Verdict::not_measured, "no complete ED run"};
  if (!sheared.empty()) {
    double q6max = 0, Q6max = 0;
    for (const auto* e : sheared) Q6max = std::max(Q6max, e->Q6), q6max = std::max(q6max, e->q6);
    bool sizes = false, sizes_ok = true;
    std::string ev = "largest Q6 " + fmt_g(Q6max, 3) + ", largest q6 " + fmt_g(q6max, 3) + "; ";
    for (const auto* big : sheared)
      for (const auto* small : sheared)
        if (big->n == 2048 && small->n == 500 && std::fabs(big->phi - small->phi) < 1e-9) {
          sizes = true;
          const Estimate r = ratio(big->Byy, small->Byy);
          sizes_ok = sizes_ok && (std::fabs(r.mean - 1) <= 0.02 || std::fabs(r.mean - 1) <= 1.96 * r.error);
          ev += "phi=" + fmt_g(big->phi, 3) + ": B_yy(2048)/B_yy(500) " + pm_text(r) + "; ";
        }
    if (!sizes) ev += "no N = 2048 run beside an N = 500 one";
    c.verdict = Q6max < 0.05 && q6max < 0.01 && sizes && sizes_ok ? Verdict::held : Verdict::not_held;
    if (Q6max < 0.05 && q6max < 0.01 && !sizes) c.verdict = Verdict::not_measured;
    c.evidence = ev;
  }
  return c;
}

// Where ED fails and how dense DE gets.
Claim claim_ed_fails(const Study& s) {
  Claim c{"ED fails (overlaps or collapse) above phi = 0.58 while DE reaches phi ~0.59",
          Verdict::not_measured, "no ED run at phi >= 0.58 or no steady chute"};
  bool ed_fails = true, any_dense = false, below_ok = true;
  std::string ev;
  for (const auto& e : s.ed) {
    if (!(e.shear > 0) || e.tc_model()) continue;
    if (e.phi >= 0.58 - 1e-9) {
      any_dense = true;
      const bool failed = e.status == Status::collapsed || e.overlaps > 0;
      ed_fails = ed_fails && failed;
      ev += "ED phi=" + fmt_g(e.phi, 3) + " N=" + std::to_string(e.n) + ": " + schema::to_string(e.status) + "; ";
    } else {
      below_ok = below_ok && schema::usable(e.status);
    }
  }
  double de_max = 0;
  const ChuteRun* densest = nullptr;
  for (const auto* r : believed_chutes(s, [](const ChuteRun&) { return true; }))
    if (r->phi.mean > de_max) de_max = r->phi.mean, densest = r;
  if (any_dense && densest) {
    c.verdict = ed_fails && below_ok && de_max >= 0.585 ? Verdict::held : Verdict::not_held;
    c.evidence = ev + (below_ok ? "every ED run below 0.58 usable; " : "an ED run below 0.58 failed too; ") +
                 geometries({densest}) + "densest steady chute phi " + fmt_g(de_max, 4) + " (theta=" +
                 fmt_g(densest->theta) + ", kn=" + fmt_g(densest->kn, 2) + ")";
  }
  return c;
}

}  // namespace

// The force ratio at 2e5.
Claim claim_force_ratio(const Study& s) {
  // "~0.2": read as 0.15 <= ratio <= 0.25 (a quarter either side).
  const auto runs = believed_chutes(s, [](const ChuteRun& c) { return near_kn(c.kn, 2e5); });
  // The seed's Fig. 6 gives k_t = k_n = 2e5 with e_t = 0.9, which a linear
  // tangential spring cannot reach (bagnold contact --kt-ratio 1 names the
  // reachable range): the runs use k_t = (2/7) k_n, which gives e_t = e_n.
  Claim c = chute_claim("force ratio (2nd largest / largest contact force) ~0.2 at k_n = 2e5, even at 21 deg (0.15-0.25; "
                        "k_t = 2/7 k_n: the seed's k_t = k_n cannot give e_t = 0.9)",
                        "no steady chute at k_n = 2e5", runs,
                        [](const ChuteRun& r) { return r.force_ratio.mean >= 0.15 && r.force_ratio.mean <= 0.25; },
                        [](const ChuteRun& r) { return pm_text(r.force_ratio); });
  // "Even at 21 deg" is part of the claim: without a 21 deg run it is not measured.
  if (!runs.empty() && std::none_of(runs.begin(), runs.end(), [](auto* r) { return std::fabs(r->theta - 21) < 1e-6; })) {
    c.verdict = Verdict::not_measured;
    c.evidence += "(no 21 deg run)";
  }
  return c;
}

// Momentum balance of every steady chute.
Claim claim_tan_theta(const Study& s) {
  std::vector<const ChuteRun*> runs;
  for (const auto& run : s.chute)
    if (run.engine == "lammps" && (usable(run.status) || run.status == schema::Status::transient))
      runs.push_back(&run);
  Claim c{"B_xy/B_yy = tan(theta) in every chute its fix calls steady (within the errors: 95 % family-wise; a miss "
          "beyond max(3 sigma, 1 %) makes the chute transient)",
          Verdict::not_measured,
          "no steady chute"};
  if (!runs.empty()) {
    const double z = familywise_z(static_cast<int>(runs.size()));
    bool all = true;
    std::string ev = geometries(runs) + "band " + fmt_g(z, 3) + " sigma over " + std::to_string(runs.size()) + " runs; ";
    for (const auto* r : runs) {
      all = all && std::fabs(r->tan_theta_check.mean - 1.0) <= z * r->tan_theta_check.error;
      ev += "theta=" + fmt_g(r->theta) + " kn=" + fmt_g(r->kn) + ": " + fmt_g(r->tan_theta_check.mean, 4) + "+-" +
            fmt_g(r->tan_theta_check.error, 2) + "; ";
    }
    c.verdict = all ? Verdict::held : Verdict::not_held;
    c.evidence = ev;
  }
  return c;
}

// One function per claim of the study; the report lists them in this order.
std::vector<Claim> verdicts(const Study& s) {
  const auto rows = stiffness_rows(s);
  const auto sheared = sheared_runs(s);
  return {claim_z_above_21(s),           claim_z_at_21(s),
          claim_crossover(rows),         claim_b_vs_kn(s),
          claim_de_ed_theory(s, rows),   claim_like_for_like(s), claim_equal_i(s), claim_equal_i_limit(s),
          claim_force_ratio(s),
          claim_theory_vs_ed(s),         claim_gc_vs_equilibrium(sheared),
          claim_gc_estimates(sheared),   claim_normal_stresses(s),
          claim_random_and_size(sheared), claim_ed_fails(s),
          claim_engines_agree(s),        claim_shear_limit(s),
          claim_two_starts(s),           claim_tan_theta(s)};
}

}  // namespace bagnold::analysis
