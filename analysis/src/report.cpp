#include "bagnold/analysis/report.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "bagnold/analysis/result_file.hpp"
#include "bagnold/analysis/rheology.hpp"
#include "bagnold/analysis/seeds.hpp"
#include "bagnold/analysis/rulers.hpp"
#include "report_format.hpp"
#include "bagnold/schema/atomic_file.hpp"
#include "bagnold/schema/format.hpp"
#include "bagnold/theory/pair_distribution.hpp"

namespace bagnold::analysis {

namespace fs = std::filesystem;

void write_file_atomically(const std::string& path, const std::string& content) {
  schema::write_file_atomically(path, content);
}

namespace {

using namespace detail;

// The first two cells of a chute's row: its angle and stiffness, marked when
// the stiffness was reached by the ladder.
std::string angle_stiffness_cells(const ChuteRun& c) {
  return "| " + num(c.theta) + " | " + num(c.kn, 3) + (c.continued() ? " (ladder)" : "") + " | ";
}



std::string stiff_end_section(const std::vector<StiffnessRow>& rows) {
  std::ostringstream o;
  o << "\n## The stiff end: coordination, collision rate and DE/ED as k_n grows\n\n";
  if (rows.empty()) {
    o << "No steady LAMMPS chute.\n";
    return o.str();
  }
  o << "| theta | k_n | geometry | phi (spread over the bulk) | Z | t_c | nu_c chute | nu_c ED | Z ~ nu_c t_c (chute) | "
       "Z ~ nu_c t_c (ED) | k_n* (t_c nu_c = 1, ED) | k_n* (chute) | DE/ED B_yy (slabs) | DE/ED B_xy (slabs) | "
       "DE/ED B_yy (bulk phi) | phi offset of B_yy (slabs) |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    const ChuteRun& c = *r.run;
    o << angle_stiffness_cells(c) << c.preset
      << " | " << num(c.phi.mean, 4) << " ± " << num(c.phi.error, 1) << " (" << num(r.phi_spread, 2) << ") | " << pm(c.Z, 3)
      << " | " << num(r.t_c, 3) << " | " << pm(r.nu_chute, 3) << " | " << pm(r.nu_ed, 3) << " | "
      << pm(r.Z_binary_chute, 3) << " | " << pm(r.Z_binary_ed, 3) << " | " << num(r.kn_crossover_ed, 3) << " | "
      << num(r.kn_crossover_chute, 3) << " | "
      << percent(r.de_over_ed_slabs.yy) << " (" << r.slabs_used << "/" << r.slabs_bulk << " slabs) | "
      << percent(r.de_over_ed_slabs.xy) << " | " << percent(r.de_over_ed.yy) << " | " << pm(r.phi_offset, 2) << " |\n";
  }
  o << "\nWhere the binary estimate holds (Z within 25 % of nu_c t_c for this and every stiffer run of the angle):\n\n";
  for (const auto& h : binary_holds(rows))
    o << "- theta = " << num(h.theta) << " deg, nu_c from " << h.source << ": "
      << (!h.measured ? std::string("not measured")
                      : std::isfinite(h.from) ? "from k_n = " + num(h.from, 3) + " on"
                                              : std::string("not at the stiffest run measured"))
      << "\n";
  o << "\nnu_c: new contacts per particle per tau; the chute's own count where the run measured it, and ED's "
       "collision rate per 1/gammadot at the chute's bulk phi times the chute's gammadot. DE/ED (slabs) is the mean "
       "over the bulk slabs inside the ED sweep (used/all in brackets; at least half needed) of B_slab / B_ED(phi_slab), "
       "so the variation of phi across the bulk enters slab by slab; "
       "(bulk phi) compares with ED at the bulk mean phi. Both errors carry the DE and ED block errors and the chute's "
       "phi error through the slope of the ED curve (B rises ~2.4x per 0.01 of phi). Conditioning: the last column "
       "is the phi offset ln(ratio) / (d ln B_yy / d phi of ED) that gives the slab-by-slab B_yy ratio; a phi "
       "error of 0.002 moves B by ~20 %.\n";
  return o.str();
}

// Route over route, one row per (comparison, where), one column per quantity.
std::string agreement_section(const std::vector<Agreement>& agree) {
  std::ostringstream o;
  o << "\n## Agreement between routes (first route over second, in percent, ± one standard error)\n\n";
  if (agree.empty()) return o.str() + "No pair of routes measured at matching conditions.\n";
  o << "| comparison | at | B_xx | B_yy | B_zz | B_xy | Z |\n|---|---|---|---|---|---|---|\n";
  std::map<std::pair<std::string, std::string>, std::map<std::string, Estimate>> grid;
  std::vector<std::pair<std::string, std::string>> order;
  for (const auto& a : agree) {
    auto key = std::make_pair(a.comparison, a.at);
    if (!grid.count(key)) order.push_back(key);
    grid[key][a.quantity] = a.ratio;
  }
  for (const auto& key : order) {
    o << "| " << key.first << " | " << key.second;
    for (const char* q : {"Bxx", "Byy", "Bzz", "Bxy", "Z"}) {
      auto& m = grid[key];
      o << " | " << (m.count(q) ? percent(m[q]) : "—");
    }
    o << " |\n";
  }
  o << "\n+14 % means the first route's value is 1.14 times the second's. Theory uses the ED collision-rate g_c; "
       "DE/ED interpolates ED in (phi, ln B) to the chute's bulk phi (blank where the chute phi lies outside the "
       "ED sweep); continued/direct compares a run continued from a softer stiffness with one started directly.\n";
  return o.str();
}

// The engine cross-check: LIGGGHTS against LAMMPS from one state, and why
// runs on their own bases differ.
std::string engine_section(const Study& s) {
  const auto rows = engine_rows(s);
  const bool own = std::any_of(s.chute.begin(), s.chute.end(), [](const ChuteRun& c) { return c.engine == "liggghts"; });
  if (rows.empty() && !own && s.from_state.empty()) return "";
  std::ostringstream o;
  o << "\n## LIGGGHTS against LAMMPS from one state\n\n"
       "Both engines read the same state, the final spheres of the LAMMPS chute of the same angle and k_n "
       "(positions, velocities, spins; the same base), each from the same data file with no contact history "
       "(`bagnold chute --state-in`, inputs/<engine>/chute_from_state.*), and measure the same interval after it "
       "with the same styles: the LAMMPS run beside the LIGGGHTS one is that twin, not the chute the state came "
       "from (which kept its contact history and measured an earlier interval). LIGGGHTS - LAMMPS, with the "
       "combined block error sqrt(e_1^2 + e_2^2):\n\n";
  // Runs from a state that found no partner (failed, another state or interval) are named, not dropped.
  std::string alone;
  for (const auto* c : unpaired_from_state(s, rows))
    alone += (alone.empty() ? "" : ", ") + c->file + " (" + schema::to_string(c->status) +
             (c->reason.empty() ? "" : ": " + c->reason) + ")";
  if (!alone.empty()) o << "Runs from a state without a partner of the other engine (same state, chute and interval): " << alone << ".\n\n";
  if (rows.empty()) {
    o << "No LIGGGHTS and LAMMPS chute from the same state.\n";
  } else {
    const double z = engine_band(rows);
    o << "| theta | k_n | geometry | from state | status LIGGGHTS / LAMMPS | quantity | LIGGGHTS | LAMMPS | "
         "difference | / combined error |\n|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& r : rows) {
      const ChuteRun &a = *r.liggghts, &b = *r.lammps;
      const std::string head = "| " + num(a.theta) + " | " + num(a.kn, 3) + " | " + a.preset + " | " +
                               num(a.time_sampled, 3) + " tau | " + schema::to_string(a.status) + " / " +
                               schema::to_string(b.status) + " | ";
      for (const auto& [name, d, x, y] : {std::tuple{"B_yy", r.byy, a.Byy, b.Byy}, std::tuple{"B_xy", r.bxy, a.Bxy, b.Bxy},
                                          std::tuple{"Z", r.z, a.Z, b.Z}, std::tuple{"phi", r.phi, a.phi, b.phi}})
        o << head << name << " | " << pm(x) << " | " << pm(y) << " | " << pm(d, 3) << " | "
          << (d.error > 0 ? num(d.mean / d.error, 3) : std::string("—")) << " |\n";
    }
    o << "\nVerdict band: " << num(z, 3) << " combined errors (95 % family-wise over " << 4 * rows.size()
      << " differences; 2 errors each would fail a correct pair one time in six).\n";
    // For scale, one engine against itself: the LAMMPS twin against the chute
    // whose final state both started from (the interval before theirs).
    auto sig = [](double v) { return std::isfinite(v) ? num(v, 3) : std::string("—"); };
    for (const auto& t : self_twins(s, rows))
      o << "\nFor scale, LAMMPS against itself: the twin " << t.twin->file << " minus " << t.source->file
        << " (the interval before, whose end is the state) in combined errors: B_yy " << sig(t.byy) << ", B_xy "
        << sig(t.bxy) << ", Z " << sig(t.z) << ", phi " << sig(t.phi) << ".\n";
  }
  o << "\nWhy not chutes on their own bases" << (own ? " (the \"own bases\" LIGGGHTS/LAMMPS row above)" : "")
    << ": each engine builds its own random base and start, and the LIGGGHTS quick-geometry flow has not finished "
       "its transient after the deck's equilibration (docs/liggghts.md, \"The production decks are not one state\"), "
       "so such runs differ by more than their errors without the engines differing (the measured differences are "
       "there).\n";
  return o.str();
}

// "## title", then the table of items (header with its separator line, one
// row each), or "None.".
template <class T, class Row>
std::string table_section(const char* title, const std::vector<T>& items, const char* header, Row row) {
  std::ostringstream o;
  o << "\n## " << title << "\n\n";
  if (items.empty()) return o.str() + "None.\n";
  o << header;
  for (const auto& x : items) o << row(x);
  return o.str();
}

// How the ED error bars include the run-to-run scatter, and the scatter the
// study's own seeds show (states with two seeds or more).
std::string ed_errors_section(const Study& s) {
  std::ostringstream o;
  o << "\n## ED error bars and the seed scatter\n\n"
       "An ED error is the run's block error times the factor measured for its size by the seed study "
       "(studies/ed-seeds: ";
  const auto& measured = measured_size_factors();
  for (std::size_t i = 0; i < measured.size(); ++i)
    o << (i ? ", " : "") << num(measured[i].factor, 3) << " at N = " << measured[i].n;
  o << "; docs/accuracy.md). The seeds of one state are one point: their mean, with the larger of the seeds' "
       "standard error and the factor times the block error over sqrt(seeds).\n";
  const auto scatter = seed_scatter(s.ed_runs);
  if (scatter.empty()) return o.str();
  o << "\nThe seeds of this study (SD / block error: 1 when a run's block error covers the scatter):\n\n"
       "| phi | N | seeds | quantity | mean | seed SD (%) | mean block error (%) | SD / block error |\n"
       "|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : scatter)
    o << "| " << num(r.phi, 4) << " | " << r.n << " | " << r.seeds << " | " << r.quantity << " | " << num(r.mean, 4)
      << " | " << num(100 * r.sd_rel, 3) << " | " << num(100 * r.block_rel, 3) << " | " << num(r.ratio(), 3) << " |\n";
  o << "\nPer state, the root mean square of SD / block error over these quantities:\n\n"
       "| phi | N | seeds | factor |\n|---|---|---|---|\n";
  for (const auto& f : state_factors(scatter))
    o << "| " << num(f.phi, 4) << " | " << f.n << " | " << f.seeds << " | " << num(f.factor, 3) << " |\n";
  return o.str();
}

std::string runs_sections(const Study& s, const std::vector<TheoryRow>& th) {
  const std::string ed = table_section(
      "Event-driven runs", s.ed,
      "| file | phi | N | seeds | status | T | B_xx | B_yy | B_zz | B_xy | g_c (collisions) | g_c (g(r)) | g_c Torquato "
      "| Q6 |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
      [](const EdRun& e) {
        std::ostringstream o;
        o << "| " << e.file << " | " << num(e.phi, 4) << " | " << e.n << " | " << e.seeds << " | "
          << schema::to_string(e.status) << " | "
          << num(e.T.mean, 4) << " | " << pm(e.Bxx) << " | " << pm(e.Byy) << " | " << pm(e.Bzz) << " | " << pm(e.Bxy)
          << " | " << num(e.gc_collision.mean, 4) << " | " << pm(e.gc_rdf) << " | "
          << (e.phi < theory::kPhiRandomClose ? num(theory::gc_torquato(e.phi), 4) : "—") << " | " << num(e.Q6, 3)
          << " |\n";
        return o.str();
      });
  const std::string theory = table_section(
      "Theory (Kumaran 2006) at the ED volume fractions", th,
      "| phi | g_c | g_c from | T/gammadot^2 | B_xx=B_yy | B_zz | B_xy |\n|---|---|---|---|---|---|---|\n",
      [](const TheoryRow& r) {
        return "| " + num(r.phi, 4) + " | " + num(r.gc, 4) + " | " + r.gc_source + " | " + num(r.T, 4) + " | " +
               num(r.Byy, 4) + " | " + num(r.Bzz, 4) + " | " + num(r.Bxy, 4) + " |\n";
      });
  const std::string chute = table_section(
      "Chute runs (DE)", s.chute,
      "| file | engine | theta | k_n | status | phi | gammadot | B_xx | B_yy | B_zz | B_xy | Z | force ratio | "
      "(B_xy/B_yy)/tan theta |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
      [](const ChuteRun& c) {
        return "| " + c.file + " | " + c.engine + " | " + num(c.theta) + " | " + num(c.kn, 3) + " | " +
               schema::to_string(c.status) + " | " + num(c.phi.mean, 4) + " | " + num(c.gammadot.mean, 4) + " | " +
               pm(c.Bxx) + " | " + pm(c.Byy) + " | " + pm(c.Bzz) + " | " + pm(c.Bxy) + " | " + pm(c.Z, 3) + " | " +
               pm(c.force_ratio, 3) + " | " + pm(c.tan_theta_check, 4) + " |\n";
      });
  return ed + ed_errors_section(s) + theory + chute;
}

std::string unusable_section(const Study& s) {
  std::string unfinished;
  for (const auto& e : s.ed)
    if (e.status != Status::complete)
      unfinished += "| " + e.file + " | " + schema::to_string(e.status) + " | " + e.reason + " |\n";
  for (const auto& c : s.chute)
    if (!c.believed())
      unfinished += "| " + c.file + " | " + schema::to_string(c.status) + " | " +
                    (c.reason.empty() ? c.rejection() : c.reason) + " |\n";
  if (unfinished.empty()) return "";
  return "\n## Runs without a usable result (left out of every comparison)\n\n| file | status | reason |\n|---|---|---|\n" +
         unfinished;
}

// A fit's parameter k, or why there is none.
std::string fit_cell(const Fit& f, std::size_t k) { return f.ok ? pm(f.params[k], 4) : std::string("—"); }

// The first parameter's cell: its value, or "not enough points" / "no fit" (the reason in the notes).
std::string first_cell(const Fit& f) {
  if (f.ok) return fit_cell(f, 0);
  return f.reason.rfind("not enough points", 0) == 0 ? "not enough points" : "no fit";
}

std::string chi2_cell(const Fit& f) {
  if (!f.ok) return "—";
  return f.dof > 0 ? num(f.chi2 / f.dof, 3) : "— (dof " + num(f.dof, 2) + ")";
}

std::string fit_note(const char* what, const Fit& f) {
  if (!f.ok) return std::string(what) + ": " + f.reason;
  return f.note.empty() ? "" : std::string(what) + ": " + f.note;
}

std::string rheology_section(const Study& s) {
  std::ostringstream o;
  const auto points = rheology_points(s);
  o << "\n## Inertial number: mu(I) and phi(I)\n\n"
       "The field's convention: I = gammadot d / sqrt(P / rho_p) with P = sigma_yy = B_yy gammadot^2 and rho_p = 6/pi "
       "m/d^3 (m = d = 1), so I = sqrt(rho_p / B_yy) for every route. A chute's mu is its measured bulk B_xy/B_yy at its "
       "bulk I (tan theta beside it: a steady chute has mu = tan theta); a sheared ED state mu = B_xy/B_yy; theory mu = B_xy/B_yy of Kumaran's "
       "coefficients with the ED state's collision-rate g_c (errors from g_c's error). Errors by the delta method: "
       "dI/I = dB_yy/(2 B_yy); B_xy/B_yy with the two errors independent (for ED an upper bound: both stresses come "
       "from the same collisions). Believed chutes only (steady, B_xy/B_yy = tan theta).\n\n";
  if (points.empty()) return o.str() + "No steady chute and no usable ED run.\n";
  o << "| route | at | phi | I | mu (measured B_xy/B_yy) | tan theta (a chute's check) |\n|---|---|---|---|---|---|\n";
  for (const auto& p : points) {
    std::string at;
    if (p.route == Route::de)
      at = p.engine + " " + p.geometry + " theta=" + num(p.theta) + " kn=" + num(p.kn, 3) +
           (p.chute && p.chute->continued() ? " (ladder)" : "");
    else
      at = "phi=" + num(p.phi.mean, 4) + " N=" + std::to_string(p.n);
    o << "| " << to_string(p.route) << " | " << at << " | " << pm(p.phi, 4) << " | " << pm(p.I, 4) << " | "
      << pm(p.mu, 4) << " | "
      << (p.route == Route::de ? num(std::tan(p.theta * M_PI / 180.0), 4) : std::string("—")) << " |\n";
  }
  const auto fits = rheology_fits(fit_points(s));
  o << "\n### Fits\n\n"
       "mu(I) = mu_s + (mu_2 - mu_s)/(1 + I_0/I) (Jop, Forterre & Pouliquen, Nature 441, 727, 2006; at least 3 "
       "points) and phi(I) = phi_c - b I (GDR MiDi, Eur. Phys. J. E 14, 341, 2004; da Cruz et al., PRE 72, 021309, "
       "2005; at least 2 points), by route: DE per engine, geometry and k_n, ED and theory per N. Weighted least "
       "squares with the errors of both coordinates (effective variance sigma_y^2 + f'(I)^2 sigma_I^2, iterated); "
       "a chute whose profile carries its slabs' errors enters slab by slab (the local rheology, below: the "
       "points column counts its slabs), any other chute by its bulk point. A chute's slabs share its slow "
       "fluctuations: their errors are scaled so that together they weigh as its bulk point, and they count in "
       "chi^2/dof as its effective number of independent slabs (its bulk error against what independent slabs "
       "would give, and at least one point); a fit needs as many runs as parameters, a chute read slab by slab "
       "being one run. Parameter errors from the covariance, times sqrt(chi^2/dof) where chi^2/dof > 1 over at "
       "least one degree of freedom.\n\n"
       "| route | I range | points | mu_s | mu_2 | I_0 | chi^2/dof (mu) | phi_c | b | chi^2/dof (phi) | notes |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& f : fits) {
    const double lo = f.I_lo, hi = f.I_hi;
    std::string notes = fit_note("mu(I)", f.mu);
    const std::string pn = fit_note("phi(I)", f.phi);
    if (!pn.empty()) notes += (notes.empty() ? "" : "; ") + pn;
    if (f.local_chutes > 0)
      notes += (notes.empty() ? "" : "; ") + std::to_string(f.local_chutes) + " chute" + (f.local_chutes > 1 ? "s" : "") +
               " slab by slab";
    o << "| " << f.label << " | " << num(lo, 3) << "-" << num(hi, 3) << " | " << f.mu.points << " | "
      << first_cell(f.mu) << " | " << fit_cell(f.mu, 1) << " | "
      << fit_cell(f.mu, 2) << " | " << chi2_cell(f.mu) << " | " << first_cell(f.phi)
      << " | " << fit_cell(f.phi, 1) << " | " << chi2_cell(f.phi) << " | " << notes << " |\n";
  }
  o << "\n";
  bool any_de = false;
  for (const auto& f : fits) any_de = any_de || f.route == Route::de;
  if (any_de) {
    o << "### mu_s and the angle where the chutes stop\n\n"
         "The lowest angle at which a chute of the same engine, geometry and k_n flows (status steady or "
         "accelerating: creeping counts as flowing) bounds the stopping angle from above, the highest angle with a "
         "no-flow chute from below: mu_s should not exceed the tan of the first. Read from the result files on "
         "disk (the published repose angle, 20 deg, is not a run here).\n\n"
         "| route | mu_s | lowest flowing angle | tan | (mu_s - tan) / error | highest no-flow angle | tan |\n"
         "|---|---|---|---|---|---|---|\n";
    for (const auto& f : fits) {
      if (f.route != Route::de) continue;
      const auto a = stop_angle(s, f);
      const double t_flow = a.tan_flowing, t_stop = a.tan_no_flow;
      const Estimate ms = f.mu.ok ? f.mu.params[0] : Estimate{NAN, NAN};
      o << "| " << f.label << " | " << (f.mu.ok ? pm(ms, 4) : f.mu.reason) << " | "
        << (std::isfinite(a.lowest_flowing) ? num(a.lowest_flowing) + " deg (" + a.lowest_flowing_status + ")" : "—")
        << " | " << num(t_flow, 4) << " | "
        << (std::isfinite(a.mu_s_above_flowing) ? num(a.mu_s_above_flowing, 3) : "—") << " | "
        << (std::isfinite(a.highest_no_flow) ? num(a.highest_no_flow) + " deg" : "no no-flow run on disk") << " | "
        << (std::isfinite(a.highest_no_flow) ? num(t_stop, 4) : "—") << " |\n";
    }
  }
  const auto rows = equal_i_rows(s);
  const auto range = ed_I_range(s);
  o << "\n### DE against ED at equal I (no phi matching)\n\n"
       "ED's mu and phi at the chute's own I, interpolated linearly in I between the two ED states that bracket it "
       "(the ED curve of the other comparisons: N = 500 where present), not the ED fit; a chute beyond ED's I range ("
    << (std::isfinite(range.first) ? num(range.first, 4) + "-" + num(range.second, 4)
                                   : std::string("none here: fewer than two usable ED states"))
    << ") is \"outside ED range\", never extrapolated. The ED errors carry the ED states' mu errors and the I "
       "errors of the chute and of the ED states through the local slope. At equal I the two have the same B_yy, so "
       "mu DE/ED is their B_xy ratio at equal normal stress, and phi DE - ED is the phi shift between them; the "
       "tolerance is the shift that moves ED's B_yy by 40 % (ln 1.4 over ED's d ln B_yy / d phi there).\n\n";
  if (rows.empty()) return o.str() + "No steady chute.\n";
  o << "| theta | k_n | engine, geometry | I | mu_DE (measured) | tan theta | mu_ED(I) | mu DE/ED | phi_DE | "
       "phi_ED(I) | phi DE - ED | tolerance |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  auto sorted = rows;
  std::stable_sort(sorted.begin(), sorted.end(), [](const EqualIRow& a, const EqualIRow& b) {
    return std::tie(a.run->engine, a.run->theta, a.run->kn) < std::tie(b.run->engine, b.run->theta, b.run->kn);
  });
  for (const auto& r : sorted) {
    const ChuteRun& c = *r.run;
    o << angle_stiffness_cells(c) << c.engine
      << ", " << c.preset << " | " << pm(r.I, 4) << " | " << pm(r.mu_de, 4) << " | "
      << num(std::tan(c.theta * M_PI / 180.0), 4) << " | ";
    if (!r.inside) {
      o << "outside ED range | — | " << pm(r.phi_de, 4) << " | outside ED range | — | — |\n";
      continue;
    }
    o << pm(r.mu_ed, 4) << " | " << percent(r.mu_ratio) << " | " << pm(r.phi_de, 4) << " | " << pm(r.phi_ed, 4)
      << " | " << pm(r.phi_diff, 2) << " | " << num(r.phi_tolerance, 2) << " |\n";
  }
  const auto slab_rows = slab_equal_i_rows(s);
  o << "\n### Local rheology slab by slab\n\n";
  if (slab_rows.empty()) {
    o << "No steady chute's profile carries its slabs' block errors: files written before the profile had them are "
         "read by their bulk only.\n";
  } else {
    o << "Each bulk slab of a chute whose profile carries its slabs' block errors: its measured stress ratio "
         "-P_xy/P_yy, I = sqrt(rho_p / B_yy) and phi. The momentum balance holds slab by slab in a steady chute "
         "uniform in x (-P_xy/P_yy = tan theta at every height): chi^2 of the slabs' stress ratios against tan "
         "theta, per slab. DE/ED at each slab's own I (ED interpolated in I as above) where inside ED's range, "
         "as weighted means over those slabs; neighbouring slabs share velocities through gammadot's central "
         "difference, so each mean's error is scaled by sqrt(chi^2/dof) where that exceeds 1. It is never below "
         "the chute's own bulk errors (its stress ratio's relative error, its phi error), nor below the bulk row's "
         "where the bulk is inside ED's range: the slabs share the flow's slow fluctuations, which no scatter "
         "between them shows. These chutes enter the mu(I) and phi(I) fits slab by slab.\n\n"
         "| theta | k_n | engine, geometry | slabs | I range | phi range | mu (slabs) | tan theta | balance chi^2/slab | "
         "slabs in ED range | mu DE/ED | phi DE - ED |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& r : slab_rows) {
      const ChuteRun& c = *r.run;
      o << angle_stiffness_cells(c) << c.engine
        << ", " << c.preset << " | " << r.slabs << " | " << num(r.I_lo, 3) << "-" << num(r.I_hi, 3) << " | "
        << num(r.phi_lo, 4) << "-" << num(r.phi_hi, 4) << " | " << pm(r.mu, 4) << " | "
        << num(std::tan(c.theta * M_PI / 180.0), 4) << " | " << num(r.balance_chi2 / r.slabs, 3) << " | "
        << r.inside << " | " << (r.inside ? percent(r.mu_ratio) : std::string("—")) << " | "
        << (r.inside ? pm(r.phi_diff, 2) : std::string("—")) << " |\n";
    }
  }
  const EqualILimit lim = equal_i_limit(rows);
  o << "\nThe k_n -> infinity limit: mu DE/ED and phi DE - ED of the LAMMPS chutes above, each against its own t_c "
       "gammadot (the contact time of its k_n times its bulk gammadot), pooled over the angles and fitted by a "
       "weighted line over t_c gammadot <= "
    << num(kEqualIMaxTcGd, 2) << " (as the homogeneous-shear ruler's: softer chutes have enduring contacts). ";
  if (!(lim.mu_ratio.ok && lim.phi_diff.ok)) {
    o << "Not measured: " << lim.used.size() << " chutes in range (a line needs 3)"
      << (lim.beyond ? ", " + std::to_string(lim.beyond) + " softer beyond it" : std::string()) << ".\n";
    return o.str();
  }
  o << "Conditioning: none beyond the fit, mu and phi are read directly; the phi intercept is the offset a "
       "matched-phi ruler would have to resolve.\n\n"
       "| quantity | intercept (k_n -> inf) | slope per unit t_c gammadot | chi^2/dof | chutes |\n|---|---|---|---|---|\n"
    << "| mu DE/ED | " << pm(lim.mu_ratio.intercept, 3) << " | " << pm(lim.mu_ratio.slope, 2) << " | "
    << num(lim.mu_ratio.chi2_dof, 2) << " | " << lim.mu_ratio.points << " |\n"
    << "| phi DE - ED | " << pm(lim.phi_diff.intercept, 2) << " | " << pm(lim.phi_diff.slope, 2) << " | "
    << num(lim.phi_diff.chi2_dof, 2) << " | " << lim.phi_diff.points << " |\n";
  return o.str();
}

// The homogeneous-shear ruler (shear_ruler.hpp): every DE shear point beside
// its ED state, then the hard limit of each phi.
std::string shear_section(const Study& s) {
  if (s.shear.empty()) return "";
  std::ostringstream o;
  const auto rows = shear_comparisons(s);
  o << "\n## Homogeneous shear: soft against hard spheres at equal phi\n\n"
       "Soft spheres (`bagnold shear --engine lammps`: the Silbert contact in a Lees-Edwards box, N spheres at a "
       "fixed phi) against hard spheres (`bagnold ed`) at the same phi, N and restitution, as t_c gammadot falls. No "
       "base, gravity or mu(I) between them: the only amplifier is ED's B(phi), and each B_yy ratio is stated as the "
       "phi offset it equals (ln ratio / (d ln B_yy / d phi)). k_n chute: the chute stiffness (mg/d) of the same "
       "t_c gammadot at the stated chute gammadot.\n\n"
       "| file | phi | N | t_c gammadot | k_n chute (at gammadot) | status | B_yy DE | B_yy ED | DE/ED B_yy | DE/ED "
       "B_xy | DE/ED mu | DE/ED T | Z | contacts | phi offset of B_yy |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& d : s.shear) {
    const ShearComparison* c = nullptr;
    for (const auto& r : rows)
      if (r.de == &d) c = &r;
    o << "| " << d.file << " | " << num(d.phi, 4) << " | " << d.n << " | " << num(d.tc_gd, 3) << " | "
      << num(d.kn_chute, 3) << " (" << num(d.chute_gammadot, 3) << ") | " << schema::to_string(d.status) << " | "
      << pm(d.Byy, 4) << " | ";
    if (c == nullptr) {
      o << "no ED at this phi | — | — | — | — | " << pm(d.Z, 3) << " | " << (d.binary ? "binary" : "enduring")
        << " | — |\n";
      continue;
    }
    o << pm(c->ed->Byy, 4) << " | " << percent(c->byy) << " | " << percent(c->bxy) << " | " << percent(c->mu) << " | "
      << percent(c->T) << " | " << pm(d.Z, 3) << " | " << (d.binary ? "binary" : "enduring") << " | "
      << pm(c->phi_offset, 2) << " |\n";
  }
  const auto limits = shear_limits(rows);
  o << "\nThe hard limit: each ratio fitted linearly in t_c gammadot over the points whose contacts are binary and t_c gammadot <= "
    << num(kMaxFitTcGd, 2)
    << " (weighted by their errors; enduring contacts are no sum of collisions), and its intercept at t_c gammadot = 0; chi^2/dof of the B_yy fit; the phi "
       "offset the B_yy intercept equals.\n\n"
       "| phi | points | B_yy | B_xy | mu | T | chi^2/dof | d ln B_yy / d phi (ED) | phi offset |\n"
       "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& l : limits) {
    auto cell = [](const LinearFit& f) { return f.ok ? pm(f.intercept, 4) : std::string("—"); };
    o << "| " << num(l.phi, 4) << " | " << l.byy.points << " | " << cell(l.byy) << " | " << cell(l.bxy) << " | "
      << cell(l.mu) << " | " << cell(l.T) << " | " << (l.byy.ok ? num(l.byy.chi2_dof, 3) : std::string("—")) << " | "
      << num(l.dlnB_dphi, 3) << " | " << pm(l.phi_offset, 2) << " |\n";
  }
  return o.str();
}

// Two starts (starts.hpp): every chute run until steady, grouped by its
// flow, each start's last window, and whether the starts meet.
std::string starts_section(const Study& s) {
  const auto groups = start_groups(s);
  if (groups.empty()) return "";
  std::ostringstream o;
  o << "\n## Two starts: one flow or two branches\n\n"
       "Chutes run until steady (`bagnold chute --until-steady`) from different starts, one row per start: its "
       "latest (or deciding) window. Two steady starts meet when their B_yy, phi and mu agree within "
    << (groups.front().z > 0 ? num(groups.front().z, 3) + " combined errors" : std::string("the band"))
    << " (95 % family-wise over the compared groups' quantities); a group that does not meet has two "
       "branches, or a start still settling (see its windows in `<run>.windows/`). Conditioning: at a fixed angle "
       "B_yy = rho_p / I^2 amplifies a small mu difference (section \"Like for like\"): the mu row is the direct "
       "one.\n\n"
       "| engine | theta | k_n | start | window | flow (tau) | status | u_x | phi | B_yy | mu | Z |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& g : groups)
    for (const auto* r : g.runs)
      o << "| " << g.engine << " | " << num(g.theta) << " | " << num(g.kn, 3) << " | " << r->start << " | "
        << r->window << " | " << num(r->flow_tau, 4) << " | "
        << (r->believed() ? std::string("steady") : schema::to_string(r->status)) << " | " << pm(r->ux, 4) << " | "
        << pm(r->phi, 4) << " | " << pm(r->Byy, 4) << " | " << pm(r->stress_ratio, 4) << " | " << pm(r->Z, 3)
        << " |\n";
  o << "\n| engine | theta | k_n | fast - slow: B_yy | phi | mu | verdict |\n|---|---|---|---|---|---|---|\n";
  for (const auto& g : groups) {
    o << "| " << g.engine << " | " << num(g.theta) << " | " << num(g.kn, 3) << " | ";
    if (!g.compared) {
      o << "— | — | — | not both steady yet |\n";
      continue;
    }
    o << percent({g.byy.mean + 1, g.byy.error}) << " | " << pm(g.phi, 2) << " | " << pm(g.mu, 2) << " | "
      << (g.meet ? "meet" : "two branches") << " |\n";
  }
  return o.str();
}

// Like for like: every ED chute, then DE over the ED chute of its angle as
// k_n grows.
std::string like_for_like_section(const Study& s) {
  std::ostringstream o;
  std::vector<const ChuteRun*> eds;
  for (const auto& c : s.chute)
    if (c.engine == "ed") eds.push_back(&c);
  if (eds.empty()) return "";
  std::stable_sort(eds.begin(), eds.end(), [](auto* a, auto* b) {
    return std::tie(a->preset, a->theta, a->from_state, a->kn) < std::tie(b->preset, b->theta, b->from_state, b->kn);
  });
  o << "\n## Like for like: DE against the hard-sphere (ED) chute\n\n"
       "The k_n -> infinity limit of the DE chute is a chute of hard spheres: the event-driven chute "
       "(`bagnold chute --engine ed`, docs/ed.md) of the same geometry, angle, base construction and depth, measured "
       "by the same slabs, bulk and blocks. Its k_n is the stiffness whose DE contact time is its TC duration (0: no "
       "TC); its Z is nu_c t_c. Started from its own packing, or from the final state of the DE chute (\"DE state\").\n\n"
       "| file | theta | TC of k_n | start | status | phi | gammadot | B_yy | B_xy | (B_xy/B_yy)/tan theta | nu_c t_c | "
       "believed |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto* e : eds)
    o << "| " << e->file << " | " << num(e->theta) << " | " << (e->kn > 0 ? num(e->kn, 3) : std::string("none")) << " | "
      << (e->from_state ? "DE state" : "own") << " | " << schema::to_string(e->status) << " | " << pm(e->phi, 4) << " | "
      << pm(e->gammadot, 3) << " | " << pm(e->Byy, 3) << " | " << pm(e->Bxy, 3) << " | " << pm(e->tan_theta_check, 3)
      << " | " << pm(e->Z, 2) << " | " << (e->believed() ? "yes" : e->rejection()) << " |\n";
  const auto local = local_rheology(s);
  o << "\nLocal rheology on hard spheres alone: each ED chute's bulk against homogeneous-shear ED (Lees-Edwards, no "
       "gravity, no TC) at the chute's own bulk phi, interpolated between the ED states as every DE/ED comparison; "
       "T from the bulk slabs' kinetic stress (tr P_kin / 3n), over the bulk gammadot^2:\n\n";
  if (local.empty()) {
    o << "No ED chute with its bulk phi inside the ED sweep.\n";
  } else {
    o << "| file | phi | chute/shear B_yy | chute/shear B_xy | T/gammadot^2 chute | T/gammadot^2 shear | chute/shear T | "
         "mu chute | mu shear |\n|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& r : local) {
      const ChuteRun& c = *r.chute;
      o << "| " << c.file << " | " << pm(c.phi, 4) << " | " << percent(r.byy) << " | " << percent(r.bxy) << " | "
        << num(r.t_chute, 4) << " | " << pm(r.t_shear, 3) << " | " << percent(r.t_over_gd2) << " | "
        << num(r.mu_chute, 4) << " | " << num(r.mu_shear, 4) << " |\n";
    }
  }
  const auto rows = like_for_like(s);
  o << "\nDE over the ED chute of the same angle (the believed ED chute from its own start with the shortest TC "
       "duration, the closest to plain hard spheres; a reference that is not believed is marked, and its rows enter no "
       "verdict):\n\n";
  if (rows.empty()) return o.str() + "No steady DE chute beside a steady ED chute.\n";
  o << "| theta | k_n | ED reference | DE/ED B_yy | DE/ED B_xy | DE/ED gammadot | phi DE - ED | I (DE) | mu'(I) (ED) "
       "| mu offset it equals |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows)
    o << angle_stiffness_cells(*r.de) << r.ed->file << (r.ed_believed ? "" : " (not believed)") << " | " << percent(r.byy) << " | " << percent(r.bxy)
      << " | " << percent(r.gammadot) << " | " << pm(r.dphi, 2) << " | " << num(r.I, 3) << " | " << num(r.dmu_dI, 3)
      << " | " << pm(r.mu_offset, 2) << " |\n";
  o << "\nConditioning: at a fixed angle tan theta = mu(I) and B_yy = rho_p / I^2, so d ln B_yy / d mu = -2 / (I "
       "mu'(I)): with ED's mu'(I) ~ 0.3 near I = 0.1-0.2 a 1 % offset of mu moves B_yy by ~25 %. The last column is "
       "the mu offset (-mu'(I) I ln(DE/ED B_yy) / 2) that gives each B_yy ratio: the ratio is a consequence of a mu "
       "difference that small, not a ruler of its own; the equal-I and homogeneous-shear sections read mu and B "
       "directly.\n";
  return o.str();
}

std::string markdown(const Study& s, const std::vector<TheoryRow>& th, const std::vector<Agreement>& agree,
                     const std::vector<Claim>& claims, const ReportFiles& files) {
  std::ostringstream o;
  const auto prov = current_provenance();
  o << "# bagnold report: " << fs::path(s.dir).filename().string() << "\n\n";
  o << "Rebuilt by `bagnold report` " << prov.code_version << " (" << prov.git_commit << ") on " << prov.created
    << " from " << (s.ed_runs.size() + s.chute.size() + s.from_state.size() + s.shear.size()) << " result files. Every number below is read from those files.\n\n";
  o << "## Verdicts of the published study\n\n| claim | verdict | deciding number |\n|---|---|---|\n";
  for (const auto& c : claims)
    o << "| " << c.statement << " | **" << to_string(c.verdict) << "** | " << deciding_clause(c) << " |\n";
  o << "\n### The evidence of each verdict\n\n| claim | evidence |\n|---|---|\n";
  for (const auto& c : claims) o << "| " << c.statement << " | " << c.evidence << " |\n";
  o << agreement_section(agree) << engine_section(s) << stiff_end_section(stiffness_rows(s)) << like_for_like_section(s) << starts_section(s) << shear_section(s)
    << rheology_section(s)
    << runs_sections(s, th)
    << unusable_section(s);
  o << "\n## Figures\n\n";
  if (!files.figure_warning.empty()) o << "Figures not drawn: " << files.figure_warning << "\n";
  // Each steady chute's profiles beside its snapshot, one row a chute; the study's figures before them.
  const auto per_chute = [](const std::string& f) {
    const std::string name = fs::path(f).filename().string();
    return name.rfind("fig_profile_", 0) == 0 || name.rfind("fig_snapshot_", 0) == 0;
  };
  for (const auto& f : files.figures)
    if (!per_chute(f)) o << "![" << fs::path(f).stem().string() << "](" << fs::path(f).filename().string() << ")\n\n";
  bool header = false;
  for (const auto& f : files.figures) {
    const std::string name = fs::path(f).filename().string();
    if (name.rfind("fig_profile_", 0) != 0) continue;
    const std::string id = fs::path(name).stem().string().substr(12);
    if (!header)
      o << "### Profiles and snapshots of the steady chutes\n\n| profiles | side view (from the dump) |\n|---|---|\n";
    header = true;
    const std::string snap = "fig_snapshot_" + id + ".png";
    const bool drawn = std::any_of(files.figures.begin(), files.figures.end(),
                                   [&](const std::string& g) { return fs::path(g).filename().string() == snap; });
    o << "| ![" << id << "](" << name << ") | " << (drawn ? "![" + id + " snapshot](" + snap + ")" : "no dump") << " |\n";
  }
  if (header) o << "\n";
  if (!s.skipped.empty()) {
    o << "\n## Files not used\n\n";
    for (const auto& f : s.skipped) o << "- " << f << "\n";
  }
  return o.str();
}

}  // namespace

ReportFiles write_report(const ReportOptions& options) {
  return write_report(options, load_study(options.dir, options.with));
}

ReportFiles write_report(const ReportOptions& options, const Study& s) {
  const auto th = theory_rows(s);
  const auto agree = agreements(s);
  const auto claims = verdicts(s);
  const auto points = rheology_points(s);
  ReportFiles files;
  const fs::path dir(options.dir);
  files.summary_csv = (dir / "summary.csv").string();
  files.summary_h5 = (dir / "summary.h5").string();
  files.report_md = (dir / "report.md").string();

  write_file_atomically(files.summary_csv, csv_summary(s));
  write_summary_tables(files.summary_h5, fs::absolute(dir).string(), s, th, points, claims);
  if (!options.figures) files.figure_warning = "disabled (--no-figures)";
  else if (!options.draw_figures) files.figure_warning = "no figure drawer given";
  else files.figure_warning = options.draw_figures(files.summary_h5, options.dir, files.figures);
  write_file_atomically(files.report_md, markdown(s, th, agree, claims, files));
  return files;
}

}  // namespace bagnold::analysis
