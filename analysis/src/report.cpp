#include "bagnold/analysis/report.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <algorithm>
#include <map>
#include <set>
#include <sstream>

#include "bagnold/analysis/result_file.hpp"
#include "bagnold/theory/pair_distribution.hpp"

namespace bagnold::analysis {

namespace fs = std::filesystem;

void write_file_atomically(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp-" + std::to_string(getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw ResultFileError(path + ": cannot create temporary file '" + tmp + "'");
    out << content;
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw ResultFileError(path + ": write failed (disk full?)");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw ResultFileError(path + ": cannot rename '" + tmp + "' onto it");
  }
}

namespace {

std::string num(double v, int digits = 5) {
  if (!std::isfinite(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string pm(const Estimate& e, int digits = 4) {
  if (!std::isfinite(e.mean)) return "—";
  if (!std::isfinite(e.err)) return num(e.mean, digits);
  return num(e.mean, digits) + " ± " + num(e.err, 2);
}

// A ratio as its deviation from 1 in percent: 1.14 +- 0.06 -> "+14 ± 6 %".
std::string percent(const Estimate& e) {
  if (!std::isfinite(e.mean)) return "—";
  char buf[64];
  if (!std::isfinite(e.err)) std::snprintf(buf, sizeof buf, "%+.1f %%", 100.0 * (e.mean - 1.0));
  else std::snprintf(buf, sizeof buf, "%+.1f ± %.1f %%", 100.0 * (e.mean - 1.0), 100.0 * e.err);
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

double status_code(const std::string& s) {
  // Numeric status for the HDF5 tables (the figures script colours by it).
  static const std::map<std::string, double> codes = {
      {status::complete, 0}, {status::steady, 0}, {status::no_flow, 1}, {status::accelerating, 2},
      {status::no_steady_state, 2}, {status::collapsed, 3}, {status::failed, 4}};
  auto it = codes.find(s);
  return it == codes.end() ? 4 : it->second;
}

double geometry_code(const std::string& g) { return g == "quick" ? 0 : g == "narrow" ? 1 : g == "paper" ? 2 : 3; }

Table ed_table(const Study& s) {
  Table t{{"phi", "n", "en", "et", "status", "T", "Bxx", "Bxx_err", "Byy", "Byy_err", "Bzz", "Bzz_err", "Bxy",
           "Bxy_err", "gc_collision", "gc_collision_err", "gc_rdf", "gc_rdf_err", "gc_torquato", "Q6", "q6",
           "overlaps"}, {}};
  for (const auto& e : s.ed)
    t.rows.push_back({e.phi, double(e.n), e.en, e.et, status_code(e.status), e.T, e.B.xx.mean, e.B.xx.err,
                      e.B.yy.mean, e.B.yy.err, e.B.zz.mean, e.B.zz.err, e.B.xy.mean, e.B.xy.err,
                      e.gc_collision.mean, e.gc_collision.err, e.gc_rdf.mean, e.gc_rdf.err,
                      e.phi < theory::kPhiRandomClose ? theory::gc_torquato(e.phi) : NAN, e.Q6, e.q6,
                      e.overlaps});
  return t;
}

Table chute_table(const Study& s) {
  Table t{{"engine", "theta", "kn", "kn_start", "status", "phi", "gammadot", "Bxx", "Bxx_err", "Byy", "Byy_err", "Bzz",
           "Bzz_err", "Bxy", "Bxy_err", "Z", "Z_err", "force_ratio", "force_ratio_err", "tan_theta_check",
           "tan_theta_check_err", "geometry"}, {}};
  for (const auto& c : s.chute)
    // Status code 5: steady by its own test, but B_xy/B_yy != tan(theta) (not believed).
    t.rows.push_back({c.engine == "liggghts" ? 1.0 : 0.0, c.theta, c.kn, c.kn_start,
                      c.believed() || !(c.status == status::steady) ? status_code(c.status) : 5.0, c.phi,
                      c.gammadot, c.B.xx.mean, c.B.xx.err, c.B.yy.mean, c.B.yy.err, c.B.zz.mean, c.B.zz.err,
                      c.B.xy.mean, c.B.xy.err, c.Z.mean, c.Z.err, c.force_ratio.mean, c.force_ratio.err,
                      c.tan_theta_check.mean, c.tan_theta_check.err, geometry_code(c.geometry)});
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
    t.rows.push_back({c.theta, c.kn, geometry_code(c.geometry), c.phi, c.phi_err, r.phi_spread, c.gammadot,
                      c.Z.mean, c.Z.err, r.t_c, r.nu_chute.mean, r.nu_chute.err, r.nu_ed.mean, r.nu_ed.err,
                      r.Z_binary_chute.mean, r.Z_binary_chute.err, r.Z_binary_ed.mean, r.Z_binary_ed.err,
                      r.kn_crossover_ed, c.B.yy.mean, c.B.yy.err, c.B.xy.mean, c.B.xy.err, r.de_over_ed.yy.mean,
                      r.de_over_ed.yy.err, r.de_over_ed.xy.mean, r.de_over_ed.xy.err, r.de_over_ed_slabs.yy.mean,
                      r.de_over_ed_slabs.yy.err, r.de_over_ed_slabs.xy.mean, r.de_over_ed_slabs.xy.err,
                      c.continued() ? 1.0 : 0.0, r.believed ? 1.0 : 0.0, r.kn_crossover_chute});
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

std::string csv_summary(const Study& s) {
  std::ostringstream o;
  o << "file,kind,engine,status,phi,n,en,et,theta,kn,gammadot,T,Bxx,Bxx_err,Byy,Byy_err,Bzz,Bzz_err,Bxy,Bxy_err,"
       "gc_collision,gc_rdf,gc_rdf_err,gc_torquato,Q6,q6,overlaps,Z,Z_err,force_ratio,force_ratio_err,"
       "tan_theta_check,tan_theta_check_err\n";
  auto B = [](const Bagnold& b) {
    return num(b.xx.mean) + "," + num(b.xx.err) + "," + num(b.yy.mean) + "," + num(b.yy.err) + "," +
           num(b.zz.mean) + "," + num(b.zz.err) + "," + num(b.xy.mean) + "," + num(b.xy.err);
  };
  for (const auto& e : s.ed)
    o << e.file << ",ed,ed," << e.status << "," << num(e.phi) << "," << e.n << "," << num(e.en) << ","
      << num(e.et) << ",,," << num(e.shear) << "," << num(e.T) << "," << B(e.B) << "," << num(e.gc_collision.mean)
      << "," << num(e.gc_rdf.mean) << "," << num(e.gc_rdf.err) << ","
      << (e.phi < theory::kPhiRandomClose ? num(theory::gc_torquato(e.phi)) : "") << "," << num(e.Q6) << ","
      << num(e.q6) << "," << num(e.overlaps) << ",,,,,,\n";
  for (const auto& c : s.chute)
    o << c.file << ",chute," << c.engine << "," << c.status << "," << num(c.phi) << ",,,," << num(c.theta)
      << "," << num(c.kn) << "," << num(c.gammadot) << ",," << B(c.B) << ",,,,,,,," << num(c.Z.mean) << ","
      << num(c.Z.err) << "," << num(c.force_ratio.mean) << "," << num(c.force_ratio.err) << ","
      << num(c.tan_theta_check.mean) << "," << num(c.tan_theta_check.err) << "\n";
  return o.str();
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
       "DE/ED B_yy (bulk phi) |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    const ChuteRun& c = *r.run;
    o << "| " << num(c.theta) << " | " << num(c.kn, 3) << (c.continued() ? " (ladder)" : "") << " | " << c.geometry
      << " | " << num(c.phi, 4) << " ± " << num(c.phi_err, 1) << " (" << num(r.phi_spread, 2) << ") | " << pm(c.Z, 3)
      << " | " << num(r.t_c, 3) << " | " << pm(r.nu_chute, 3) << " | " << pm(r.nu_ed, 3) << " | "
      << pm(r.Z_binary_chute, 3) << " | " << pm(r.Z_binary_ed, 3) << " | " << num(r.kn_crossover_ed, 3) << " | "
      << num(r.kn_crossover_chute, 3) << " | "
      << percent(r.de_over_ed_slabs.yy) << " (" << r.slabs_used << "/" << r.slabs_bulk << " slabs) | "
      << percent(r.de_over_ed_slabs.xy) << " | " << percent(r.de_over_ed.yy) << " |\n";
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
       "phi error through the slope of the ED curve (B rises ~2.4x per 0.01 of phi).\n";
  return o.str();
}

std::string markdown(const Study& s, const std::vector<TheoryRow>& th, const std::vector<Agreement>& agree,
                     const std::vector<Claim>& claims, const ReportFiles& files) {
  std::ostringstream o;
  const auto prov = current_provenance();
  o << "# bagnold report: " << fs::path(s.dir).filename().string() << "\n\n";
  o << "Rebuilt by `bagnold report` " << prov.code_version << " (" << prov.git_commit << ") on " << prov.created
    << " from " << (s.ed.size() + s.chute.size()) << " result files. Every number below is read from those files.\n\n";

  o << "## Verdicts of the published study\n\n| claim | verdict | evidence |\n|---|---|---|\n";
  for (const auto& c : claims) o << "| " << c.statement << " | **" << to_string(c.verdict) << "** | " << c.evidence << " |\n";

  o << "\n## Agreement between routes (first route over second, in percent, ± one standard error)\n\n";
  if (agree.empty()) o << "No pair of routes measured at matching conditions.\n";
  else {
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
  }

  o << stiff_end_section(stiffness_rows(s));

  o << "\n## Event-driven runs\n\n";
  if (s.ed.empty()) o << "None.\n";
  else {
    o << "| file | phi | N | status | T | B_xx | B_yy | B_zz | B_xy | g_c (collisions) | g_c (g(r)) | g_c Torquato | Q6 |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& e : s.ed)
      o << "| " << e.file << " | " << num(e.phi, 4) << " | " << e.n << " | " << e.status << " | " << num(e.T, 4)
        << " | " << pm(e.B.xx) << " | " << pm(e.B.yy) << " | " << pm(e.B.zz) << " | " << pm(e.B.xy) << " | "
        << num(e.gc_collision.mean, 4) << " | " << pm(e.gc_rdf) << " | "
        << (e.phi < theory::kPhiRandomClose ? num(theory::gc_torquato(e.phi), 4) : "—") << " | " << num(e.Q6, 3)
        << " |\n";
  }
  o << "\n## Theory (Kumaran 2006) at the ED volume fractions\n\n";
  if (th.empty()) o << "None.\n";
  else {
    o << "| phi | g_c | g_c from | T/gammadot^2 | B_xx=B_yy | B_zz | B_xy |\n|---|---|---|---|---|---|---|\n";
    for (const auto& r : th)
      o << "| " << num(r.phi, 4) << " | " << num(r.gc, 4) << " | " << r.gc_source << " | " << num(r.T, 4) << " | "
        << num(r.Byy, 4) << " | " << num(r.Bzz, 4) << " | " << num(r.Bxy, 4) << " |\n";
  }
  o << "\n## Chute runs (DE)\n\n";
  if (s.chute.empty()) o << "None.\n";
  else {
    o << "| file | engine | theta | k_n | status | phi | gammadot | B_xx | B_yy | B_zz | B_xy | Z | force ratio | (B_xy/B_yy)/tan theta |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& c : s.chute)
      o << "| " << c.file << " | " << c.engine << " | " << num(c.theta) << " | " << num(c.kn, 3) << " | " << c.status
        << " | " << num(c.phi, 4) << " | " << num(c.gammadot, 4) << " | " << pm(c.B.xx) << " | " << pm(c.B.yy)
        << " | " << pm(c.B.zz) << " | " << pm(c.B.xy) << " | " << pm(c.Z, 3) << " | " << pm(c.force_ratio, 3)
        << " | " << pm(c.tan_theta_check, 4) << " |\n";
  }
  {
    std::string unfinished;
    for (const auto& e : s.ed)
      if (e.status != status::complete) unfinished += "| " + e.file + " | " + e.status + " | " + e.reason + " |\n";
    for (const auto& c : s.chute)
      if (!c.believed())
        unfinished += "| " + c.file + " | " + c.status + " | " + (c.reason.empty() ? c.rejection() : c.reason) + " |\n";
    if (!unfinished.empty())
      o << "\n## Runs without a usable result (left out of every comparison)\n\n| file | status | reason |\n|---|---|---|\n"
        << unfinished;
  }
  o << "\n## Figures\n\n";
  if (!files.figure_warning.empty()) o << "Figures not drawn: " << files.figure_warning << "\n";
  for (const auto& f : files.figures) o << "![" << fs::path(f).stem().string() << "](" << fs::path(f).filename().string() << ")\n\n";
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
  ReportFiles files;
  const fs::path dir(options.dir);
  files.summary_csv = (dir / "summary.csv").string();
  files.summary_h5 = (dir / "summary.h5").string();
  files.report_md = (dir / "report.md").string();

  write_file_atomically(files.summary_csv, csv_summary(s));
  {
    ResultWriter w(files.summary_h5, "summary");
    w.set_status(status::complete);
    w.parameter("source_dir", fs::absolute(dir).string());
    w.parameter("runs", std::int64_t(s.ed.size() + s.chute.size()));
    for (auto [name, table] : {std::pair{"ed", ed_table(s)}, std::pair{"chute", chute_table(s)},
                               std::pair{"theory", theory_table(th)},
                               std::pair{"stiffness", stiffness_table(stiffness_rows(s, true))}})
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
