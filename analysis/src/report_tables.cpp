// summary.csv and summary.h5: the study's tables, one row per run or per ruler row.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "bagnold/analysis/result_file.hpp"
#include "bagnold/analysis/seeds.hpp"
#include "bagnold/theory/pair_distribution.hpp"
#include "report_format.hpp"

namespace bagnold::analysis::detail {

namespace {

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

}  // namespace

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

void write_summary_tables(const std::string& path, const std::string& source_dir, const Study& s,
                          const std::vector<TheoryRow>& th, const std::vector<RheologyPoint>& points,
                          const std::vector<Claim>& claims) {
  ResultWriter w(path, "summary");
  w.set_status(Status::complete);
  w.parameter("source_dir", source_dir);
  w.parameter("runs", std::int64_t(s.ed_runs.size() + s.chute.size() + s.from_state.size() + s.shear.size()));
  w.parameter("chute_files", chute_files(s));
  for (auto [name, table] : {std::pair{"ed", ed_table(s)}, std::pair{"chute", chute_table(s)}, std::pair{"profiles", profiles_table(s)},
                             std::pair{"theory", theory_table(th)},
                             std::pair{"stiffness", stiffness_table(stiffness_rows(s, true))},
                             std::pair{"rheology", rheology_table(points)},
                             std::pair{"local_rheology", rheology_table(local_points(s))},
                             std::pair{"rheology_fits", rheology_fit_table(rheology_fits(fit_points(s)))},
                             std::pair{"shear", shear_table(s)}, std::pair{"shear_limits", shear_limit_table(s)}})
    w.matrix(name, table.rows.size(), table.columns.size(), table.flat(), table.column_list());
  for (std::size_t i = 0; i < claims.size(); ++i)
    w.summary("verdict_" + std::to_string(i), claims[i].statement + ": " + to_string(claims[i].verdict));
  w.commit();
}

}  // namespace bagnold::analysis::detail
