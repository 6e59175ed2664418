// bagnold ed's unsheared box (elastic equilibrium and homogeneous cooling)
// against its closed forms, and the ED result file every mode writes.
#include "ed_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <string>

#include <fmt/core.h>

#include "bagnold/schema/format.hpp"
#include "bagnold/theory/pair_distribution.hpp"

namespace bagnold::apps {

// Writes a JSON summary as the HDF5 summary, key for key (result_file.hpp),
// so the two can never disagree; null estimates are left out.
void write_json_summary(analysis::ResultWriter& w, const nlohmann::json& summary) {
  for (const auto& [key, value] : summary.items()) {
    if (key == "status" || key == "reason" || value.is_null()) continue;
    if (value.is_boolean()) w.summary(key, static_cast<std::int64_t>(value.get<bool>()));
    else if (value.is_number_integer()) w.summary(key, value.get<std::int64_t>());
    else if (value.is_number()) w.summary(key, value.get<double>());
    else if (value.is_string()) w.summary(key, value.get<std::string>());
  }
}

namespace {


nlohmann::json finite_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

// The keys an unsheared run's summary starts with (equilibrium and cooling alike).
struct RunHeader {
  const char* mode;
  schema::Status status;
  const std::string& reason;
  double phi;
  std::size_t n;
  double en, et, shear;
  std::uint64_t seed;
  double equilibrate, average;
  std::uint64_t collisions;
  double collisions_per_s, cpu_collisions_per_s, time;
};

nlohmann::json header_json(const RunHeader& h) {
  nlohmann::json j = {{"mode", h.mode},
                      {"status", schema::to_string(h.status)},
                      {"phi", h.phi},
                      {"n", h.n},
                      {"en", h.en},
                      {"et", h.et},
                      {"shear", h.shear},
                      {"seed", h.seed},
                      {"equilibrate", h.equilibrate},
                      {"average", h.average},
                      {"collisions", h.collisions},
                      {"collisions_per_s", h.collisions_per_s},
                      {"cpu_collisions_per_s", h.cpu_collisions_per_s},
                      {"time", h.time}};
  if (!h.reason.empty()) j["reason"] = h.reason;
  return j;
}

// Sets <name> and <name>_err of an estimate in j: null without a value (no
// completed block or segment) and the error null without a spread (one).
auto estimate_setter(nlohmann::json& j, bool any, bool spread) {
  return [&j, any, spread](const std::string& name, const ed::Estimate& e) {
    j[name] = any ? finite_or_null(e.mean) : nlohmann::json(nullptr);
    j[name + "_err"] = spread ? finite_or_null(e.error) : nlohmann::json(nullptr);
  };
}

// The ratio of an estimate to an exact reference value.
ed::Estimate over(const ed::Estimate& e, double reference) { return {e.mean / reference, e.error / reference}; }

// ----- elastic equilibrium (unsheared, e_n = 1, e_t = +-1) -----
//
// Carnahan & Starling (J. Chem. Phys. 51, 635 (1969)): g_CS = (1 - phi/2)/(1 - phi)^3
// and Z = p/(nT) = 1 + 4 phi g_CS; Enskog's collision rate per particle
// 4 n d^2 g_c sqrt(pi T/m) (shared/SPEC.md).
struct EquilibriumReference {
  double gc_cs, Z_cs, collision_rate;
};

EquilibriumReference equilibrium_reference(const ed::RunSummary& s) {
  const double phi = s.config.phi, gc = theory::gc_carnahan_starling(phi);
  const double n_density = 6.0 * phi / M_PI;
  return {gc, 1.0 + 4.0 * phi * gc, 4.0 * n_density * gc * std::sqrt(M_PI * s.T.mean)};
}

}  // namespace


nlohmann::json equilibrium_json(const ed::RunSummary& s) {
  const auto& c = s.config;
  const auto ref = equilibrium_reference(s);
  const bool rough = c.et == 1.0;
  nlohmann::json j = header_json({"equilibrium", s.status, s.reason, c.phi, c.n, c.en, c.et, c.shear, c.seed,
                                  c.equilibrate, c.average, static_cast<std::uint64_t>(s.collisions),
                                  s.collisions_per_s, s.cpu_collisions_per_s, s.time});
  const auto est = estimate_setter(j, s.blocks > 0, s.blocks > 1);
  est("T", s.T);
  if (rough) est("Trot", s.Trot);
  est("pressure", s.pressure);
  est("Z", s.Z);
  j["Z_cs"] = ref.Z_cs;
  est("Z_over_cs", over(s.Z, ref.Z_cs));
  est("collision_rate", s.collision_rate);
  j["collision_rate_enskog"] = s.blocks > 0 ? finite_or_null(ref.collision_rate) : nlohmann::json(nullptr);
  est("collision_rate_over_enskog", over(s.collision_rate, ref.collision_rate));
  j["gc_cs"] = ref.gc_cs;
  est("gc_collision", s.gc_collision);
  est("gc_collision_over_cs", over(s.gc_collision, ref.gc_cs));
  for (const auto& [name, e] : {std::pair{"gc_rdf", &s.gc_rdf}, std::pair{"gc_rdf_fine", &s.gc_rdf_fine},
                                std::pair{"gc_rdf_quadratic", &s.gc_rdf_quadratic}, std::pair{"gc_flux", &s.gc_flux},
                                std::pair{"contact_speed_ratio", &s.contact_speed_ratio},
                                std::pair{"contact_approaching", &s.contact_approaching}}) {
    est(name, *e);
    if (!c.rdf) j[name] = j[std::string(name) + "_err"] = nullptr;
  }
  if (c.rdf) est("gc_rdf_quadratic_over_cs", over(s.gc_rdf_quadratic, ref.gc_cs));
  j["blocks"] = s.blocks;
  j["Q6"] = s.Q6;
  j["q6"] = s.q6;
  j["ordered"] = s.ordered;
  j["overlaps"] = s.overlaps;
  j["max_overlap"] = s.max_overlap;
  return j;
}

void print_equilibrium(const ed::RunSummary& s) {
  const auto& c = s.config;
  const auto ref = equilibrium_reference(s);
  fmt::print("# bagnold ed, unsheared elastic equilibrium: N = {}, phi = {}, e_n = {}, e_t = {} ({}), seed = {}\n", c.n,
             c.phi, c.en, c.et, c.et == 1.0 ? "perfectly rough" : "smooth", c.seed);
  fmt::print("status          {}{}\n", schema::to_string(s.status), s.reason.empty() ? "" : "  (" + s.reason + ")");
  fmt::print("collisions      {}  ({:.3g} per second, {:.3g} per CPU second)\n", s.collisions, s.collisions_per_s,
             s.cpu_collisions_per_s);
  if (s.blocks == 0) return;
  fmt::print("T               {:.5f} +- {:.5f}{}   (d = m = 1; velocities drawn at T = 1)\n", s.T.mean, s.T.error,
             c.et == 1.0 ? fmt::format("   Trot {:.5f} +- {:.5f}", s.Trot.mean, s.Trot.error) : "");
  auto line = [](const char* label, const ed::Estimate& e, const char* reference, double r) {
    fmt::print("{:<15} {:.4f} +- {:.4f}   {} {:.4f}   ratio {:.4f} +- {:.4f}\n", label, e.mean, e.error, reference,
               r, e.mean / r, e.error / r);
  };
  line("Z = p/(nT)", s.Z, "Carnahan-Starling", ref.Z_cs);
  line("collision rate", s.collision_rate, "Enskog (g_CS)", ref.collision_rate);
  line("g_c collisions", s.gc_collision, "Carnahan-Starling", ref.gc_cs);
  if (c.rdf) {
    fmt::print("g_c from g(r)   {:.4f} +- {:.4f} (60 bins, exponential)   {:.4f} +- {:.4f} (60 bins, quadratic)   "
               "{:.4f} +- {:.4f} (d/1000 bins)\n",
               s.gc_rdf.mean, s.gc_rdf.error, s.gc_rdf_quadratic.mean, s.gc_rdf_quadratic.error, s.gc_rdf_fine.mean,
               s.gc_rdf_fine.error);
    fmt::print("contact speeds  {:.4f} +- {:.4f} of Maxwellian (1 in equilibrium; gc_flux {:.4f} +- {:.4f}), {:.4f} "
               "approaching (1/2)\n",
               s.contact_speed_ratio.mean, s.contact_speed_ratio.error, s.gc_flux.mean, s.gc_flux.error,
               s.contact_approaching.mean);
  }
  fmt::print("order           Q6 = {:.4f}, q6 = {:.4f}{}\n", s.Q6, s.q6,
             s.ordered ? "  ORDERED: not the fluid Carnahan-Starling describes" : "");
  fmt::print("overlaps        {} (max {:.3g})\n", s.overlaps, s.max_overlap);
}

// One ED result file: the run's parameters, its summary (written by
// `write_summary`), the time series and the g(r) tables. `kind` names the mode
// ("ed" sheared, "ed-equilibrium"); t_c is a parameter only where the mode has one.
void write_run_file(const std::string& path, const char* kind, const ed::RunSummary& s, bool with_tc,
                    const std::function<void(analysis::ResultWriter&)>& write_summary) {
  analysis::ResultWriter w(path, kind);
  const auto& c = s.config;
  w.parameter("phi", c.phi);
  w.parameter("n", static_cast<std::int64_t>(c.n));
  w.parameter("en", c.en);
  w.parameter("et", c.et);
  w.parameter("shear", c.shear);
  if (with_tc) w.parameter("tc", c.tc);
  w.parameter("seed", static_cast<std::int64_t>(c.seed));
  w.parameter("equilibrate", c.equilibrate);
  w.parameter("average", c.average);
  w.parameter("blocks", static_cast<std::int64_t>(c.blocks));
  w.parameter("box_x", s.box.x);
  w.parameter("box_y", s.box.y);
  w.parameter("box_z", s.box.z);
  write_summary(w);
  w.matrix("time_series", s.series.size() / 4, 4, s.series, "time,collisions_per_particle,T,Trot");
  std::vector<double> rdf;
  for (std::size_t k = 0; k < s.rdf_r.size(); ++k) rdf.insert(rdf.end(), {s.rdf_r[k], s.rdf_g[k]});
  w.matrix("rdf", s.rdf_r.size(), 2, rdf, "r,g");
  std::vector<double> fine;
  for (std::size_t k = 0; k < s.rdf_fine_r.size(); ++k)
    fine.insert(fine.end(), {s.rdf_fine_r[k], s.rdf_fine_g[k], s.rdf_fine_approaching[k], s.rdf_fine_approach_speed[k]});
  w.matrix("rdf_contact", s.rdf_fine_r.size(), 4, fine, "r,g,approaching_fraction,approach_speed");
  w.commit();
}

void write_equilibrium(const std::string& path, const ed::RunSummary& s) {
  write_run_file(path, "ed-equilibrium", s, false, [&](analysis::ResultWriter& w) {
    write_json_summary(w, equilibrium_json(s));
    w.set_status(s.status, s.reason);
  });
}

namespace {


// ----- homogeneous cooling (unsheared, dissipative) -----
//
// Enskog with molecular chaos (Haff, J. Fluid Mech. 134, 401 (1983);
// Brilliantov & Poeschel, "Kinetic theory of granular gases" (2004); rough
// spheres: Huthmann & Zippelius, PRE 56, R6275 (1997)): dT/dt = -zeta T^{3/2},
// zeta = zeta_enskog_per_gc x g_c (docs/ed.md "Homogeneous cooling"). Compared
// with g_CS and with the run's own collision-rate g_c.
struct CoolingReference {
  double gc_cs, zeta_cs, zeta_own, Trot_over_T_hz;
};

// Huthmann & Zippelius' long-time T_rot/T_tr: B R^2 + (C - A) R - B = 0 with
// the coefficients of docs/ed.md.
double hz_ratio(double en, double et) {
  const double q = 0.4, eta = q * (1 + et) / (2 * (1 + q));
  const double A = (1 - en * en) / 4 + eta * (1 - eta), B = eta * eta / q, C = eta / q * (1 - eta / q);
  return ((A - C) + std::sqrt((A - C) * (A - C) + 4 * B * B)) / (2 * B);
}

CoolingReference cooling_reference(const ed::CoolingSummary& s) {
  const double gc = theory::gc_carnahan_starling(s.config.phi);
  return {gc, s.zeta_enskog_per_gc * gc, s.zeta_enskog_per_gc * s.gc_collision.mean,
          s.config.et > -1.0 ? hz_ratio(s.config.en, s.config.et) : 0.0};
}

}  // namespace


nlohmann::json cooling_json(const ed::CoolingSummary& s) {
  const auto& c = s.config;
  const auto ref = cooling_reference(s);
  const bool rough = c.et > -1.0;
  nlohmann::json j = header_json({"cooling", s.status, s.reason, c.phi, c.n, c.en, c.et, 0.0, c.seed, c.equilibrate,
                                  c.cool, s.collisions, s.collisions_per_s, s.cpu_collisions_per_s, s.time});
  const bool any = s.segments_done > 0;
  const auto est = estimate_setter(j, any, s.segments_done > 1);
  auto val = [&](const std::string& name, double x) { j[name] = any ? finite_or_null(x) : nlohmann::json(nullptr); };
  val("T0", s.T0);
  val("T_end", s.T_end);
  if (rough) {
    val("Trot0", s.Trot0);
    val("Trot_end", s.Trot_end);
  }
  est("zeta", s.zeta);
  val("t0", s.t0);
  val("haff_max_deviation", s.haff_max_deviation);
  est("zeta_first_half", s.zeta_first_half);
  est("zeta_second_half", s.zeta_second_half);
  j["homogeneous"] = s.homogeneous;
  j["gc_cs"] = ref.gc_cs;
  est("gc_collision", s.gc_collision);
  est("gc_collision_over_cs", over(s.gc_collision, ref.gc_cs));
  val("zeta_enskog_per_gc", s.zeta_enskog_per_gc);
  val("zeta_enskog_cs", ref.zeta_cs);
  est("zeta_over_enskog_cs", over(s.zeta, ref.zeta_cs));
  val("zeta_enskog_own_gc", ref.zeta_own);
  // Independent errors of zeta and g_c (they are positively correlated, so
  // this overstates the error of the ratio slightly).
  const double r_own = s.zeta.mean / ref.zeta_own;
  est("zeta_over_enskog_own_gc",
      {r_own, r_own * std::hypot(s.zeta.error / s.zeta.mean, s.gc_collision.error / s.gc_collision.mean)});
  if (rough) {
    est("Trot_over_T_end", s.Trot_over_T_end);
    j["Trot_over_T_hz"] = ref.Trot_over_T_hz;
  }
  j["segments"] = s.segments_done;
  j["overlaps"] = s.overlaps;
  j["max_overlap"] = s.max_overlap;
  return j;
}

void print_cooling(const ed::CoolingSummary& s) {
  const auto& c = s.config;
  const auto ref = cooling_reference(s);
  const bool rough = c.et > -1.0;
  fmt::print("# bagnold ed, unsheared homogeneous cooling: N = {}, phi = {}, e_n = {}, e_t = {}{}, seed = {}; {:g} "
             "elastic smooth then {:g} cooling collisions per particle\n",
             c.n, c.phi, c.en, c.et, rough ? "" : " (smooth)", c.seed, c.equilibrate, c.cool);
  fmt::print("status          {}{}\n", schema::to_string(s.status), s.reason.empty() ? "" : "  (" + s.reason + ")");
  fmt::print("collisions      {} cooling, over t = {:.4g}  ({:.3g} per second, {:.3g} per CPU second)\n", s.collisions,
             s.time, s.collisions_per_s, s.cpu_collisions_per_s);
  if (s.segments_done == 0) return;
  fmt::print("T               {:.5f} -> {:.5f}{}   (d = m = 1; velocities drawn at T = 1)\n", s.T0, s.T_end,
             rough ? fmt::format("   Trot {:.5f} -> {:.5f}", s.Trot0, s.Trot_end) : "");
  fmt::print("Haff rate       zeta = {:.4f} +- {:.4f}  (dT/dt = -zeta T^3/2; t0 = {:.4g}; T(t) within {:.2f} % of "
             "T0/(1 + t/t0)^2)\n",
             s.zeta.mean, s.zeta.error, s.t0, 100 * s.haff_max_deviation);
  const char* theory_name = rough ? "Enskog-HZ" : "Enskog";
  fmt::print("{:<15} zeta = {:.4f} with g_CS = {:.4f}   measured/{} {:.4f} +- {:.4f}\n", theory_name, ref.zeta_cs,
             ref.gc_cs, theory_name, s.zeta.mean / ref.zeta_cs, s.zeta.error / ref.zeta_cs);
  const double r_own = s.zeta.mean / ref.zeta_own;
  fmt::print("{:<15} zeta = {:.4f} with the collision-rate g_c = {:.4f} +- {:.4f} ({:.4f} of g_CS)   measured/{} "
             "{:.4f} +- {:.4f}\n",
             theory_name, ref.zeta_own, s.gc_collision.mean, s.gc_collision.error, s.gc_collision.mean / ref.gc_cs,
             theory_name, r_own,
             r_own * std::hypot(s.zeta.error / s.zeta.mean, s.gc_collision.error / s.gc_collision.mean));
  fmt::print("halves          zeta {:.4f} +- {:.4f} then {:.4f} +- {:.4f}{}\n", s.zeta_first_half.mean,
             s.zeta_first_half.error, s.zeta_second_half.mean, s.zeta_second_half.error,
             s.homogeneous ? "  (homogeneous)"
                           : "  NOT HOMOGENEOUS: the cooling rate drifts (clustering?); shorten --average");
  if (rough)
    fmt::print("Trot/T          {:.4f} +- {:.4f} over the second half   Huthmann-Zippelius {:.4f}\n",
               s.Trot_over_T_end.mean, s.Trot_over_T_end.error, ref.Trot_over_T_hz);
  fmt::print("overlaps        {} (max {:.3g})\n", s.overlaps, s.max_overlap);
}

void write_cooling(const std::string& path, const ed::CoolingSummary& s) {
  analysis::ResultWriter w(path, "ed-cooling");
  w.set_status(s.status, s.reason);
  const auto& c = s.config;
  w.parameter("phi", c.phi);
  w.parameter("n", static_cast<std::int64_t>(c.n));
  w.parameter("en", c.en);
  w.parameter("et", c.et);
  w.parameter("shear", 0.0);
  w.parameter("seed", static_cast<std::int64_t>(c.seed));
  w.parameter("equilibrate", c.equilibrate);
  w.parameter("average", c.cool);
  w.parameter("segments", static_cast<std::int64_t>(c.segments));
  w.parameter("box_x", s.box.x);
  w.parameter("box_y", s.box.y);
  w.parameter("box_z", s.box.z);
  write_json_summary(w, cooling_json(s));
  w.matrix("time_series", s.series.size() / 4, 4, s.series, "time,collisions_per_particle,T,Trot");
  w.matrix("segments", s.segment_table.size() / 7, 7, s.segment_table, "t_start,t_end,T_start,T_end,collisions,zeta,gc");
  w.commit();
}

}  // namespace bagnold::apps
