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
#include "bagnold/analysis/shear_ruler.hpp"
#include "bagnold/schema/atomic_file.hpp"
#include "bagnold/schema/format.hpp"
#include "bagnold/theory/pair_distribution.hpp"

namespace bagnold::analysis {

namespace fs = std::filesystem;

void write_file_atomically(const std::string& path, const std::string& content) {
  schema::write_file_atomically(path, content);
}

namespace {

// A table cell: empty where nothing was measured.
std::string num(double v, int digits = 5) { return std::isfinite(v) ? schema::format_number(v, digits) : ""; }

std::string pm(const Estimate& e, int digits = 4) {
  if (!std::isfinite(e.mean)) return "—";
  if (!std::isfinite(e.error)) return num(e.mean, digits);
  return num(e.mean, digits) + " ± " + num(e.error, 2);
}

// A ratio as its deviation from 1 in percent: 1.14 +- 0.06 -> "+14 ± 6 %".
std::string percent(const Estimate& e) {
  if (!std::isfinite(e.mean)) return "—";
  char buf[64];
  if (!std::isfinite(e.error)) std::snprintf(buf, sizeof buf, "%+.1f %%", 100.0 * (e.mean - 1.0));
  else std::snprintf(buf, sizeof buf, "%+.1f ± %.1f %%", 100.0 * (e.mean - 1.0), 100.0 * e.error);
  return buf;
}

struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::vector<double> flat() const {
    std::vector<double> f;
    for (const auto& r : rows) f.insert(f.end(), r.begin(), r.end());
    return f;
  }
  std::string column_list() const {
    std::string s;
    for (const auto& c : columns) s += (s.empty() ? "" : ",") + c;
    return s;
  }
};

// Numeric status for the HDF5 tables (the figures script colours by it).
double status_code(Status s) {
  switch (s) {
    case Status::complete:
    case Status::steady: return 0;
    case Status::no_flow: return 1;
    case Status::accelerating:
    case Status::no_steady_state:
    case Status::transient: return 2;
    case Status::collapsed: return 3;
    case Status::failed:
    case Status::running: return 4;
  }
  return 4;
}

// engine 0 LAMMPS, 1 LIGGGHTS, 2 the event-driven chute.
double engine_code(const std::string& e) { return e == "liggghts" ? 1.0 : e == "ed" ? 2.0 : 0.0; }

double geometry_code(const std::string& g) { return g == "quick" ? 0 : g == "narrow" ? 1 : g == "paper" ? 2 : 3; }

Table ed_table(const Study& s) {
  Table t{{"phi", "n", "en", "et", "status", "T", "Bxx", "Bxx_err", "Byy", "Byy_err", "Bzz", "Bzz_err", "Bxy",
           "Bxy_err", "gc_collision", "gc_collision_err", "gc_rdf", "gc_rdf_err", "gc_torquato", "Q6", "q6",
           "overlaps", "seeds", "error_factor"}, {}};
  for (const auto& e : s.ed)
    t.rows.push_back({e.phi, double(e.n), e.en, e.et, status_code(e.status), e.T.mean, e.Bxx.mean, e.Bxx.error,
                      e.Byy.mean, e.Byy.error, e.Bzz.mean, e.Bzz.error, e.Bxy.mean, e.Bxy.error,
                      e.gc_collision.mean, e.gc_collision.error, e.gc_rdf.mean, e.gc_rdf.error,
                      e.phi < theory::kPhiRandomClose ? theory::gc_torquato(e.phi) : NAN, e.Q6, e.q6,
                      static_cast<double>(e.overlaps), double(e.seeds), e.scatter_factor});
  return t;
}

Table chute_table(const Study& s) {
  Table t{{"engine", "theta", "kn", "kn_start", "status", "phi", "gammadot", "Bxx", "Bxx_err", "Byy", "Byy_err", "Bzz",
           "Bzz_err", "Bxy", "Bxy_err", "Z", "Z_err", "force_ratio", "force_ratio_err", "tan_theta_check",
           "tan_theta_check_err", "geometry"}, {}};
  for (const auto& c : s.chute)
    // Status code 5: steady by its own test, but B_xy/B_yy != tan(theta) (not believed).
    t.rows.push_back({engine_code(c.engine), c.theta, c.kn, c.kn_start,
                      c.believed() || !(c.status == Status::steady) ? status_code(c.status) : 5.0, c.phi.mean,
                      c.gammadot.mean, c.Bxx.mean, c.Bxx.error, c.Byy.mean, c.Byy.error, c.Bzz.mean, c.Bzz.error,
                      c.Bxy.mean, c.Bxy.error, c.Z.mean, c.Z.error, c.force_ratio.mean, c.force_ratio.error,
                      c.tan_theta_check.mean, c.tan_theta_check.error, geometry_code(c.preset)});
  return t;
}

// The stiff end per LAMMPS chute (figures: Z, B and DE/ED vs k_n); the
// `believed` column marks the runs that are not steady, which only the Z
// figure draws (hollow).
Table stiffness_table(const std::vector<StiffnessRow>& rows) {
  Table t{{"theta", "kn", "geometry", "phi", "phi_err", "phi_spread", "gammadot", "Z", "Z_err", "t_c", "nu_chute",
           "nu_chute_err", "nu_ed", "nu_ed_err", "Z_binary_chute", "Z_binary_chute_err", "Z_binary_ed",
           "Z_binary_ed_err", "kn_crossover_ed", "Byy", "Byy_err", "Bxy", "Bxy_err", "de_ed_Byy", "de_ed_Byy_err",
           "de_ed_Bxy", "de_ed_Bxy_err", "de_ed_slab_Byy", "de_ed_slab_Byy_err", "de_ed_slab_Bxy",
           "de_ed_slab_Bxy_err", "continued", "believed", "kn_crossover_chute"}, {}};
  for (const auto& r : rows) {
    const ChuteRun& c = *r.run;
    t.rows.push_back({c.theta, c.kn, geometry_code(c.preset), c.phi.mean, c.phi.error, r.phi_spread, c.gammadot.mean,
                      c.Z.mean, c.Z.error, r.t_c, r.nu_chute.mean, r.nu_chute.error, r.nu_ed.mean, r.nu_ed.error,
                      r.Z_binary_chute.mean, r.Z_binary_chute.error, r.Z_binary_ed.mean, r.Z_binary_ed.error,
                      r.kn_crossover_ed, c.Byy.mean, c.Byy.error, c.Bxy.mean, c.Bxy.error, r.de_over_ed.yy.mean,
                      r.de_over_ed.yy.error, r.de_over_ed.xy.mean, r.de_over_ed.xy.error, r.de_over_ed_slabs.yy.mean,
                      r.de_over_ed_slabs.yy.error, r.de_over_ed_slabs.xy.mean, r.de_over_ed_slabs.xy.error,
                      c.continued() ? 1.0 : 0.0, r.believed ? 1.0 : 0.0, r.kn_crossover_chute});
  }
  return t;
}

// Every chute's slab profile (figures fig_profiles_de_ed, fig_profile_<id>):
// one row a slab; `chute` is the row of the chute table; T the temperature
// per component, Pyy and Pxy compression- and shear-positive (Slab); the
// chute's free surface and bulk on every row of it.
Table profiles_table(const Study& s) {
  Table t{{"chute", "engine", "theta", "kn", "from_state", "geometry", "believed", "y", "phi", "ux", "gammadot", "T",
           "Pyy", "Pxy", "surface", "bulk_lo", "bulk_hi"},
          {}};
  for (std::size_t k = 0; k < s.chute.size(); ++k) {
    const ChuteRun& c = s.chute[k];
    for (const auto& sl : c.profile)
      t.rows.push_back({double(k), engine_code(c.engine), c.theta, c.kn, c.from_state ? 1.0 : 0.0,
                        geometry_code(c.preset), c.believed() ? 1.0 : 0.0, sl.y, sl.phi, sl.ux, sl.gammadot, sl.T,
                        sl.Pyy, sl.Pxy, c.surface, c.bulk_lo, c.bulk_hi});
  }
  return t;
}

// The chute result files by name, one a line, in the order of the chute
// table's rows: figures.py finds each run's dump (<stem>.dump) beside it.
std::string chute_files(const Study& s) {
  std::string out;
  for (const auto& c : s.chute) out += c.file + "\n";
  return out;
}

double route_code(Route r) { return r == Route::de ? 0 : r == Route::ed ? 1 : 2; }

// mu(I), phi(I) per route (figure fig_mu_phi_of_I): route 0 DE, 1 ED, 2 theory;
// engine 0 LAMMPS, 1 LIGGGHTS (NaN off DE).
Table rheology_table(const std::vector<RheologyPoint>& points) {
  Table t{{"route", "engine", "theta", "kn", "n", "geometry", "phi", "phi_err", "I", "I_err", "mu", "mu_err",
           "stress_ratio", "stress_ratio_err"}, {}};
  for (const auto& p : points) {
    const bool de = p.route == Route::de;
    t.rows.push_back({route_code(p.route), de ? engine_code(p.engine) : NAN, de ? p.theta : NAN,
                      de ? p.kn : NAN, de ? NAN : double(p.n), de ? geometry_code(p.geometry) : NAN, p.phi.mean,
                      p.phi.error, p.I.mean, p.I.error, p.mu.mean, p.mu.error, p.stress_ratio.mean,
                      p.stress_ratio.error});
  }
  return t;
}

// The fits, NaN where there is no fit; I_lo, I_hi the fitted range of each.
Table rheology_fit_table(const std::vector<RheologyFit>& fits) {
  Table t{{"route", "engine", "kn", "n", "geometry", "mu_points", "mu_s", "mu_s_err", "mu_2", "mu_2_err", "I_0",
           "I_0_err", "mu_I_lo", "mu_I_hi", "phi_points", "phi_c", "phi_c_err", "b", "b_err", "phi_I_lo", "phi_I_hi"},
          {}};
  for (const auto& f : fits) {
    const bool de = f.route == Route::de;
    auto p = [](const Fit& fit, std::size_t k) { return fit.ok ? fit.params[k] : Estimate{NAN, NAN}; };
    t.rows.push_back({route_code(f.route), de ? engine_code(f.engine) : NAN, de ? f.kn : NAN,
                      de ? NAN : double(f.n), de ? geometry_code(f.geometry) : NAN, double(f.mu.points),
                      p(f.mu, 0).mean, p(f.mu, 0).error, p(f.mu, 1).mean, p(f.mu, 1).error, p(f.mu, 2).mean,
                      p(f.mu, 2).error, f.mu.ok ? f.mu.x_lo : NAN, f.mu.ok ? f.mu.x_hi : NAN, double(f.phi.points),
                      p(f.phi, 0).mean, p(f.phi, 0).error, p(f.phi, 1).mean, p(f.phi, 1).error,
                      f.phi.ok ? f.phi.x_lo : NAN, f.phi.ok ? f.phi.x_hi : NAN});
  }
  return t;
}

// The DE shear points with their DE/ED ratios (NaN without an ED state at
// their phi), and the hard limit of each phi (shear_ruler.hpp).
Table shear_table(const Study& s) {
  Table t{{"phi", "n", "tc_gd", "kn_chute", "status", "T", "T_err", "Byy", "Byy_err", "Bzz", "Bzz_err", "Bxy", "Bxy_err", "mu", "mu_err",
           "Z", "Z_err", "binary", "r_Byy", "r_Byy_err", "r_Bxy", "r_Bxy_err", "r_mu", "r_mu_err", "r_T", "r_T_err",
           "phi_offset", "phi_offset_err"}, {}};
  const auto rows = shear_comparisons(s);
  for (const auto& d : s.shear) {
    const ShearComparison* c = nullptr;
    for (const auto& r : rows)
      if (r.de == &d) c = &r;
    const Estimate none{NAN, NAN};
    const Estimate rb = c ? c->byy : none, rx = c ? c->bxy : none, rm = c ? c->mu : none, rt = c ? c->T : none,
                   po = c ? c->phi_offset : none;
    t.rows.push_back({d.phi, double(d.n), d.tc_gd, d.kn_chute, status_code(d.status), d.T.mean, d.T.error, d.Byy.mean,
                      d.Byy.error, d.Bzz.mean, d.Bzz.error, d.Bxy.mean, d.Bxy.error, d.mu.mean, d.mu.error, d.Z.mean, d.Z.error,
                      d.binary ? 1.0 : 0.0, rb.mean, rb.error, rx.mean, rx.error, rm.mean, rm.error, rt.mean, rt.error,
                      po.mean, po.error});
  }
  return t;
}

Table shear_limit_table(const Study& s) {
  Table t{{"phi", "points", "Byy0", "Byy0_err", "Byy_slope", "Bxy0", "Bxy0_err", "Bxy_slope", "mu0", "mu0_err",
           "mu_slope", "T0", "T0_err", "T_slope"}, {}};
  for (const auto& l : shear_limits(shear_comparisons(s))) {
    std::vector<double> row = {l.phi, double(l.byy.points)};
    for (const LinearFit* f : {&l.byy, &l.bxy, &l.mu, &l.T})
      row.insert(row.end(), {f->intercept.mean, f->intercept.error, f->slope.mean});
    t.rows.push_back(row);
  }
  return t;
}

Table theory_table(const std::vector<TheoryRow>& rows) {
  Table t{{"phi", "gc", "source", "T", "Bxx", "Byy", "Bzz", "Bxy"}, {}};
  for (const auto& r : rows) {
    const double src = r.gc_source == "ed-collision" ? 0 : r.gc_source == "ed-rdf" ? 1 : 2;
    t.rows.push_back({r.phi, r.gc, src, r.T, r.Bxx, r.Byy, r.Bzz, r.Bxy});
  }
  return t;
}

// summary.csv: one row per run, ED, chute and DE shear runs in one table; a
// column a route does not measure is empty in its rows.
struct CsvColumn {
  std::string name;
  std::function<std::string(const EdRun&)> ed;
  std::function<std::string(const ChuteRun&)> chute;
  std::function<std::string(const ShearRun&)> shear = [](const ShearRun&) { return std::string(); };
};

std::string none_ed(const EdRun&) { return ""; }
std::string none_chute(const ChuteRun&) { return ""; }

// A Bagnold coefficient of both routes: <name>, <name>_err.
void add_bagnold(std::vector<CsvColumn>& columns, const std::string& name, Estimate schema::EdSummary::*ed,
                 Estimate schema::ChuteSummary::*chute) {
  columns.push_back({name, [ed](const EdRun& e) { return num((e.*ed).mean); },
                     [chute](const ChuteRun& c) { return num((c.*chute).mean); }});
  columns.push_back({name + "_err", [ed](const EdRun& e) { return num((e.*ed).error); },
                     [chute](const ChuteRun& c) { return num((c.*chute).error); }});
}

std::vector<CsvColumn> make_csv_columns() {
  std::vector<CsvColumn> columns = {
      {"file", [](const EdRun& e) { return e.file; }, [](const ChuteRun& c) { return c.file; }},
      {"kind", [](const EdRun&) { return std::string("ed"); }, [](const ChuteRun&) { return std::string("chute"); }},
      {"engine", [](const EdRun&) { return std::string("ed"); }, [](const ChuteRun& c) { return c.engine; }},
      {"status", [](const EdRun& e) { return std::string(schema::to_string(e.status)); },
       [](const ChuteRun& c) { return std::string(schema::to_string(c.status)); }},
      {"phi", [](const EdRun& e) { return num(e.phi); }, [](const ChuteRun& c) { return num(c.phi.mean); }},
      {"n", [](const EdRun& e) { return std::to_string(e.n); }, none_chute},
      {"en", [](const EdRun& e) { return num(e.en); }, none_chute},
      {"et", [](const EdRun& e) { return num(e.et); }, none_chute},
      {"theta", none_ed, [](const ChuteRun& c) { return num(c.theta); }},
      {"kn", none_ed, [](const ChuteRun& c) { return num(c.kn); }},
      // An ED run's shear rate, a chute's bulk one.
      {"gammadot", [](const EdRun& e) { return num(e.shear); }, [](const ChuteRun& c) { return num(c.gammadot.mean); }},
      {"T", [](const EdRun& e) { return num(e.T.mean); }, none_chute}};
  add_bagnold(columns, "Bxx", &schema::EdSummary::Bxx, &schema::ChuteSummary::Bxx);
  add_bagnold(columns, "Byy", &schema::EdSummary::Byy, &schema::ChuteSummary::Byy);
  add_bagnold(columns, "Bzz", &schema::EdSummary::Bzz, &schema::ChuteSummary::Bzz);
  add_bagnold(columns, "Bxy", &schema::EdSummary::Bxy, &schema::ChuteSummary::Bxy);
  const std::vector<CsvColumn> rest = {
      {"gc_collision", [](const EdRun& e) { return num(e.gc_collision.mean); }, none_chute},
      {"gc_rdf", [](const EdRun& e) { return num(e.gc_rdf.mean); }, none_chute},
      {"gc_rdf_err", [](const EdRun& e) { return num(e.gc_rdf.error); }, none_chute},
      {"gc_torquato",
       [](const EdRun& e) { return e.phi < theory::kPhiRandomClose ? num(theory::gc_torquato(e.phi)) : std::string(); },
       none_chute},
      {"Q6", [](const EdRun& e) { return num(e.Q6); }, none_chute},
      {"q6", [](const EdRun& e) { return num(e.q6); }, none_chute},
      {"overlaps", [](const EdRun& e) { return num(static_cast<double>(e.overlaps)); }, none_chute},
      {"Z", none_ed, [](const ChuteRun& c) { return num(c.Z.mean); }},
      {"Z_err", none_ed, [](const ChuteRun& c) { return num(c.Z.error); }},
      {"force_ratio", none_ed, [](const ChuteRun& c) { return num(c.force_ratio.mean); }},
      {"force_ratio_err", none_ed, [](const ChuteRun& c) { return num(c.force_ratio.error); }},
      {"tan_theta_check", none_ed, [](const ChuteRun& c) { return num(c.tan_theta_check.mean); }},
      {"tan_theta_check_err", none_ed, [](const ChuteRun& c) { return num(c.tan_theta_check.error); }},
      // How an ED row's errors include the seed scatter (seeds.hpp).
      {"seeds", [](const EdRun& e) { return std::to_string(e.seeds); }, none_chute},
      {"error_factor", [](const EdRun& e) { return num(e.scatter_factor); }, none_chute},
      // The field's convention (rheology.hpp): I = sqrt(rho_p / B_yy), rho_p = 6/pi; mu the measured
      // B_xy/B_yy of every route (a chute's: its bulk stress ratio; empty for a chute not believed).
      {"I", [](const EdRun& e) { return num(inertial_number(e.Byy).mean); },
       [](const ChuteRun& c) { return num(inertial_number(c.Byy).mean); }},
      {"I_err", [](const EdRun& e) { return num(inertial_number(e.Byy).error); },
       [](const ChuteRun& c) { return num(inertial_number(c.Byy).error); }},
      {"mu", [](const EdRun& e) { return num(ed_mu(e).mean); },
       [](const ChuteRun& c) {
         return c.believed() ? num(std::isfinite(c.stress_ratio.mean) ? c.stress_ratio.mean
                                                                      : friction_coefficient(c.Bxy, c.Byy).mean)
                             : std::string();
       }},
      {"mu_err", [](const EdRun& e) { return num(ed_mu(e).error); },
       [](const ChuteRun& c) {
         return c.believed() ? num(std::isfinite(c.stress_ratio.mean) ? c.stress_ratio.error
                                                                      : friction_coefficient(c.Bxy, c.Byy).error)
                             : std::string();
       }},
      {"stress_ratio", [](const EdRun& e) { return num(ed_mu(e).mean); },
       [](const ChuteRun& c) {
         return num(std::isfinite(c.stress_ratio.mean) ? c.stress_ratio.mean : friction_coefficient(c.Bxy, c.Byy).mean);
       }},
      {"stress_ratio_err", [](const EdRun& e) { return num(ed_mu(e).error); },
       [](const ChuteRun& c) {
         return num(std::isfinite(c.stress_ratio.mean) ? c.stress_ratio.error : friction_coefficient(c.Bxy, c.Byy).error);
       }},
  };
  columns.insert(columns.end(), rest.begin(), rest.end());
  // The stiffness of a DE shear row as the flow feels it (its kn is in m gammadot^2/d).
  columns.push_back({"tc_gd", none_ed, none_chute});
  // A DE shear run's cells, by column: what it measures as ED does.
  using S = const ShearRun&;
  const std::map<std::string, std::function<std::string(S)>> shear = {
      {"file", [](S r) { return r.file; }},
      {"kind", [](S) { return std::string("shear"); }},
      {"engine", [](S r) { return r.engine; }},
      {"status", [](S r) { return std::string(schema::to_string(r.status)); }},
      {"phi", [](S r) { return num(r.phi); }},
      {"n", [](S r) { return std::to_string(r.n); }},
      {"en", [](S r) { return num(r.en); }},
      {"et", [](S r) { return num(r.et); }},
      {"kn", [](S r) { return num(r.kn); }},
      {"gammadot", [](S r) { return num(r.gammadot_measured.mean); }},
      {"T", [](S r) { return num(r.T.mean); }},
      {"Bxx", [](S r) { return num(r.Bxx.mean); }},
      {"Bxx_err", [](S r) { return num(r.Bxx.error); }},
      {"Byy", [](S r) { return num(r.Byy.mean); }},
      {"Byy_err", [](S r) { return num(r.Byy.error); }},
      {"Bzz", [](S r) { return num(r.Bzz.mean); }},
      {"Bzz_err", [](S r) { return num(r.Bzz.error); }},
      {"Bxy", [](S r) { return num(r.Bxy.mean); }},
      {"Bxy_err", [](S r) { return num(r.Bxy.error); }},
      {"gc_collision", [](S r) { return num(r.gc_collision.mean); }},
      {"Z", [](S r) { return num(r.Z.mean); }},
      {"Z_err", [](S r) { return num(r.Z.error); }},
      {"I", [](S r) { return num(r.I.mean); }},
      {"I_err", [](S r) { return num(r.I.error); }},
      {"mu", [](S r) { return num(r.mu.mean); }},
      {"mu_err", [](S r) { return num(r.mu.error); }},
      {"stress_ratio", [](S r) { return num(r.mu.mean); }},
      {"stress_ratio_err", [](S r) { return num(r.mu.error); }},
      {"tc_gd", [](S r) { return num(r.tc_gd); }},
  };
  for (auto& c : columns)
    if (const auto it = shear.find(c.name); it != shear.end()) c.shear = it->second;
  return columns;
}

std::string csv_summary(const Study& s) {
  static const std::vector<CsvColumn> columns = make_csv_columns();
  std::string out;
  for (std::size_t k = 0; k < columns.size(); ++k) out += (k ? "," : "") + columns[k].name;
  out += "\n";
  auto row = [&](auto cell) {
    for (std::size_t k = 0; k < columns.size(); ++k) out += (k ? "," : "") + cell(columns[k]);
    out += "\n";
  };
  for (const auto& e : s.ed) row([&](const CsvColumn& c) { return c.ed(e); });
  for (const auto& c : s.chute) row([&](const CsvColumn& col) { return col.chute(c); });
  for (const auto& r : s.shear) row([&](const CsvColumn& col) { return col.shear(r); });
  return out;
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
    o << "| " << num(c.theta) << " | " << num(c.kn, 3) << (c.continued() ? " (ladder)" : "") << " | " << c.preset
      << " | " << num(c.phi.mean, 4) << " ± " << num(c.phi.error, 1) << " (" << num(r.phi_spread, 2) << ") | " << pm(c.Z, 3)
      << " | " << num(r.t_c, 3) << " | " << pm(r.nu_chute, 3) << " | " << pm(r.nu_ed, 3) << " | "
      << pm(r.Z_binary_chute, 3) << " | " << pm(r.Z_binary_ed, 3) << " | " << num(r.kn_crossover_ed, 3) << " | "
      << num(r.kn_crossover_chute, 3) << " | "
      << percent(r.de_over_ed_slabs.yy) << " (" << r.slabs_used << "/" << r.slabs_bulk << " slabs) | "
      << percent(r.de_over_ed_slabs.xy) << " | " << percent(r.de_over_ed.yy) << " | " << pm(r.phi_offset, 2) << " |\n";
  }
  // Per angle: the stiffness from which on Z matches the binary estimate.
  std::map<double, std::vector<const StiffnessRow*>> by_angle;
  for (const auto& r : rows) by_angle[r.run->theta].push_back(&r);
  o << "\nWhere the binary estimate holds (Z within 25 % of nu_c t_c for this and every stiffer run of the angle):\n\n";
  for (auto& [theta, list] : by_angle) {
    std::sort(list.begin(), list.end(), [](auto* a, auto* b) { return a->run->kn < b->run->kn; });
    for (const auto& [label, member] : {std::pair{"ED", &StiffnessRow::Z_binary_ed},
                                        std::pair{"chute", &StiffnessRow::Z_binary_chute}}) {
      double from = NAN;
      bool measured = false;
      for (auto it = list.rbegin(); it != list.rend(); ++it) {
        const Estimate zb = (*it)->*member;
        if (!std::isfinite(zb.mean)) break;
        measured = true;
        if (std::fabs((*it)->run->Z.mean / zb.mean - 1.0) > 0.25) break;
        from = (*it)->run->kn;
      }
      o << "- theta = " << num(theta) << " deg, nu_c from " << label << ": "
        << (!measured ? std::string("not measured")
                      : std::isfinite(from) ? "from k_n = " + num(from, 3) + " on"
                                            : std::string("not at the stiffest run measured"))
        << "\n";
    }
  }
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
  for (const auto& c : s.from_state)
    if (std::none_of(rows.begin(), rows.end(), [&](const EngineRow& r) { return r.liggghts == &c || r.lammps == &c; }))
      alone += (alone.empty() ? "" : ", ") + c.file + " (" + schema::to_string(c.status) +
               (c.reason.empty() ? "" : ": " + c.reason) + ")";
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
    for (const auto& r : rows)
      for (const auto& src : s.chute) {
        const ChuteRun& b = *r.lammps;
        if (src.engine != "lammps" || src.continued() || src.preset != b.preset || src.theta != b.theta || src.kn != b.kn)
          continue;
        auto sig = [](const Estimate& x, const Estimate& y) {
          const double e = std::hypot(x.error, y.error);
          return e > 0 ? num((x.mean - y.mean) / e, 3) : std::string("—");
        };
        o << "\nFor scale, LAMMPS against itself: the twin " << b.file << " minus " << src.file
          << " (the interval before, whose end is the state) in combined errors: B_yy " << sig(b.Byy, src.Byy)
          << ", B_xy " << sig(b.Bxy, src.Bxy) << ", Z " << sig(b.Z, src.Z) << ", phi " << sig(b.phi, src.phi)
          << ".\n";
      }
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
  return f.dof > 0 ? num(f.chi2 / f.dof, 3) : std::string("— (dof 0)");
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
  o << "| route | at | phi | I | mu | B_xy/B_yy (measured) |\n|---|---|---|---|---|---|\n";
  for (const auto& p : points) {
    std::string at;
    if (p.route == Route::de)
      at = p.engine + " " + p.geometry + " theta=" + num(p.theta) + " kn=" + num(p.kn, 3) +
           (p.chute && p.chute->continued() ? " (ladder)" : "");
    else
      at = "phi=" + num(p.phi.mean, 4) + " N=" + std::to_string(p.n);
    o << "| " << to_string(p.route) << " | " << at << " | " << pm(p.phi, 4) << " | " << pm(p.I, 4) << " | "
      << (p.route == Route::de ? num(p.mu.mean, 4) + " (tan theta)" : pm(p.mu, 4)) << " | "
      << (p.route == Route::de ? pm(p.stress_ratio, 4) : std::string("= mu")) << " |\n";
  }
  const auto fits = rheology_fits(points);
  o << "\n### Fits\n\n"
       "mu(I) = mu_s + (mu_2 - mu_s)/(1 + I_0/I) (Jop, Forterre & Pouliquen, Nature 441, 727, 2006; at least 3 "
       "points) and phi(I) = phi_c - b I (GDR MiDi, Eur. Phys. J. E 14, 341, 2004; da Cruz et al., PRE 72, 021309, "
       "2005; at least 2 points), by route: DE per engine, geometry and k_n, ED and theory per N. Weighted least "
       "squares with the errors of both coordinates (effective variance sigma_y^2 + f'(I)^2 sigma_I^2, iterated; "
       "a chute's mu = tan theta is exact, so its weight comes from its I error alone); parameter errors from the "
       "covariance, times sqrt(chi^2/dof) where chi^2/dof > 1.\n\n"
       "| route | I range | points | mu_s | mu_2 | I_0 | chi^2/dof (mu) | phi_c | b | chi^2/dof (phi) | notes |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& f : fits) {
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& p : points) {
      const bool mine = p.route == f.route &&
                        (f.route == Route::de ? p.engine == f.engine && p.geometry == f.geometry && p.kn == f.kn
                                              : p.n == f.n);
      if (mine) lo = std::min(lo, p.I.mean), hi = std::max(hi, p.I.mean);
    }
    std::string notes = fit_note("mu(I)", f.mu);
    const std::string pn = fit_note("phi(I)", f.phi);
    if (!pn.empty()) notes += (notes.empty() ? "" : "; ") + pn;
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
      const double t_flow = std::tan(a.lowest_flowing * M_PI / 180.0), t_stop = std::tan(a.highest_no_flow * M_PI / 180.0);
      const Estimate ms = f.mu.ok ? f.mu.params[0] : Estimate{NAN, NAN};
      o << "| " << f.label << " | " << (f.mu.ok ? pm(ms, 4) : f.mu.reason) << " | "
        << (std::isfinite(a.lowest_flowing) ? num(a.lowest_flowing) + " deg (" + a.lowest_flowing_status + ")" : "—")
        << " | " << num(t_flow, 4) << " | "
        << (f.mu.ok && std::isfinite(t_flow) && ms.error > 0 ? num((ms.mean - t_flow) / ms.error, 3) : "—") << " | "
        << (std::isfinite(a.highest_no_flow) ? num(a.highest_no_flow) + " deg" : "no no-flow run on disk") << " | "
        << (std::isfinite(a.highest_no_flow) ? num(t_stop, 4) : "—") << " |\n";
    }
  }
  const auto rows = equal_i_rows(s);
  const auto range = ed_I_range(s);
  o << "\n### DE against ED at equal I (no phi matching)\n\n"
       "ED's mu and phi at the chute's own I, interpolated linearly in I between the two ED states that bracket it "
       "(the ED curve of the other comparisons: N = 500 where present), not the ED fit; a chute beyond ED's I range ("
    << num(range.first, 4) << "-" << num(range.second, 4)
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
    o << "| " << num(c.theta) << " | " << num(c.kn, 3) << (c.continued() ? " (ladder)" : "") << " | " << c.engine
      << ", " << c.preset << " | " << pm(r.I, 4) << " | " << pm(r.mu_de, 4) << " | "
      << num(std::tan(c.theta * M_PI / 180.0), 4) << " | ";
    if (!r.inside) {
      o << "outside ED range | — | " << pm(r.phi_de, 4) << " | outside ED range | — | — |\n";
      continue;
    }
    o << pm(r.mu_ed, 4) << " | " << percent(r.mu_ratio) << " | " << pm(r.phi_de, 4) << " | " << pm(r.phi_ed, 4)
      << " | " << pm(r.phi_diff, 2) << " | " << num(r.phi_tolerance, 2) << " |\n";
  }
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
  o << "\nThe hard limit: each ratio fitted linearly in t_c gammadot over the points with t_c gammadot <= "
    << num(kMaxFitTcGd, 2)
    << " (weighted by their errors), and its intercept at t_c gammadot = 0; chi^2/dof of the B_yy fit; the phi "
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
      const Estimate shear_mu = ratio(Estimate{c.Bxy.mean / r.bxy.mean, 0.0}, Estimate{c.Byy.mean / r.byy.mean, 0.0});
      o << "| " << c.file << " | " << pm(c.phi, 4) << " | " << percent(r.byy) << " | " << percent(r.bxy) << " | "
        << num(r.t_chute, 4) << " | " << pm(r.t_shear, 3) << " | " << percent(r.t_over_gd2) << " | "
        << num(c.Bxy.mean / c.Byy.mean, 4) << " | " << num(shear_mu.mean, 4) << " |\n";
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
    o << "| " << num(r.de->theta) << " | " << num(r.de->kn, 3) << (r.de->continued() ? " (ladder)" : "") << " | "
      << r.ed->file << (r.ed_believed ? "" : " (not believed)") << " | " << percent(r.byy) << " | " << percent(r.bxy)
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
  o << agreement_section(agree) << engine_section(s) << stiff_end_section(stiffness_rows(s)) << like_for_like_section(s) << shear_section(s)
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
  const Study s = load_study(options.dir);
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
  {
    ResultWriter w(files.summary_h5, "summary");
    w.set_status(Status::complete);
    w.parameter("source_dir", fs::absolute(dir).string());
    w.parameter("runs", std::int64_t(s.ed_runs.size() + s.chute.size() + s.from_state.size() + s.shear.size()));
    w.parameter("chute_files", chute_files(s));
    for (auto [name, table] : {std::pair{"ed", ed_table(s)}, std::pair{"chute", chute_table(s)}, std::pair{"profiles", profiles_table(s)},
                               std::pair{"theory", theory_table(th)},
                               std::pair{"stiffness", stiffness_table(stiffness_rows(s, true))},
                               std::pair{"rheology", rheology_table(points)},
                               std::pair{"rheology_fits", rheology_fit_table(rheology_fits(points))},
                               std::pair{"shear", shear_table(s)}, std::pair{"shear_limits", shear_limit_table(s)}})
      w.matrix(name, table.rows.size(), table.columns.size(), table.flat(), table.column_list());
    for (std::size_t i = 0; i < claims.size(); ++i)
      w.summary("verdict_" + std::to_string(i), claims[i].statement + ": " + to_string(claims[i].verdict));
    w.commit();
  }
  if (!options.figures) files.figure_warning = "disabled (--no-figures)";
  else if (!options.draw_figures) files.figure_warning = "no figure drawer given";
  else files.figure_warning = options.draw_figures(files.summary_h5, options.dir, files.figures);
  write_file_atomically(files.report_md, markdown(s, th, agree, claims, files));
  return files;
}

}  // namespace bagnold::analysis
