#include "bagnold/analysis/study.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "bagnold/analysis/result_file.hpp"
#include "bagnold/analysis/rheology.hpp"
#include "bagnold/analysis/seeds.hpp"
#include "bagnold/analysis/shear_ruler.hpp"
#include "bagnold/analysis/verdict.hpp"
#include "bagnold/analysis/steady.hpp"
#include "bagnold/analysis/summary_file.hpp"
#include "bagnold/schema/format.hpp"

namespace bagnold::analysis {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double num(const ResultFile& r, const std::string& key) {
  return r.summary_number_if(key).value_or(kNaN);
}

// A parameter as a number, NaN when absent (a failed run may lack some).
double param(const ResultFile& r, const std::string& key) {
  auto it = r.parameters().find(key);
  if (it == r.parameters().end()) return kNaN;
  return r.parameter_number(key);
}

// The slabs of the result's /series/profile whose centre lies in the bulk.
std::vector<Slab> slabs_of(const ResultFile& r, bool bulk_only) {
  std::vector<Slab> out;
  if (!r.series().count("profile")) return out;
  const Series& p = r.series_named("profile");
  std::vector<std::string> cols;
  std::stringstream names(p.columns);
  for (std::string c; std::getline(names, c, ',');) cols.push_back(c);
  auto col = [&](const char* name) {
    const auto it = std::find(cols.begin(), cols.end(), name);
    return it == cols.end() ? -1 : static_cast<int>(it - cols.begin());
  };
  const int y = col("y"), phi = col("phi"), gd = col("gammadot"), ux = col("ux");
  const int kxx = col("Pkin_xx"), cxx = col("Pcon_xx"), kyy = col("Pkin_yy"), cyy = col("Pcon_yy");
  const int kzz = col("Pkin_zz"), czz = col("Pcon_zz"), kxy = col("Pkin_xy"), cxy = col("Pcon_xy");
  const int mu = col("mu"), mu_err = col("mu_err"), phi_err = col("phi_err"), byy = col("Byy"), byy_err = col("Byy_err");
  const double lo = num(r, "bulk_lo"), hi = num(r, "bulk_hi");
  for (const int c : {y, phi, gd, kxx, cxx, kyy, cyy, kzz, czz, kxy, cxy})
    if (c < 0) return out;
  if ((bulk_only && !(hi > lo)) || p.cols != cols.size()) return out;
  for (std::size_t k = 0; k < p.rows; ++k) {
    const double* row = &p.data[k * p.cols];
    if (bulk_only && !(row[y] >= lo && row[y] < hi)) continue;
    Slab sl;
    sl.y = row[y];
    sl.phi = row[phi];
    sl.gammadot = row[gd];
    sl.ux = ux >= 0 ? row[ux] : kNaN;
    constexpr double kPi = 3.14159265358979323846;
    sl.T = row[phi] > 0 ? (row[kxx] + row[kyy] + row[kzz]) / (3.0 * 6.0 * row[phi] / kPi) : kNaN;
    // P is compression-positive (the LAMMPS convention); B_xy = -P_xy / gammadot^2 > 0.
    sl.Pxx = row[kxx] + row[cxx];
    sl.Pyy = row[kyy] + row[cyy];
    sl.Pzz = row[kzz] + row[czz];
    sl.Pxy = -(row[kxy] + row[cxy]);
    if (mu >= 0 && mu_err >= 0 && phi_err >= 0 && byy_err >= 0) {
      sl.mu = row[mu];
      sl.mu_err = row[mu_err];
      sl.phi_err = row[phi_err];
      sl.Byy = byy >= 0 ? row[byy] : (sl.gammadot != 0 ? sl.Pyy / (sl.gammadot * sl.gammadot) : kNaN);
      sl.Byy_err = row[byy_err];
    }
    out.push_back(sl);
  }
  return out;
}

std::string fmt_g(double v, int digits = 4) { return schema::format_number(v, digits); }
// A sheared ED run's summary. Files of older versions lack some keys (NaN) or
// hold the run's size and TC duration only as parameters.
EdRun ed_run_of(const ResultFile& r, const std::string& file) {
  EdRun e;
  static_cast<schema::EdSummary&>(e) = read_summary(r, schema::ed_fields());
  e.file = file;
  for (auto [key, member] : {std::pair{"phi", &EdRun::phi}, std::pair{"en", &EdRun::en}, std::pair{"et", &EdRun::et}})
    e.*member = param(r, key);
  e.shear = r.parameters().count("shear") ? param(r, "shear") : 1.0;
  const double n = param(r, "n");
  e.n = std::isfinite(n) ? static_cast<std::int64_t>(n) : 0;
  e.tc = r.parameters().count("tc") ? param(r, "tc") : 0.0;
  return e;
}

}  // namespace

bool Slab::local() const {
  return std::isfinite(mu) && mu_err > 0 && std::isfinite(mu_err) && phi_err >= 0 && std::isfinite(phi_err) && Byy > 0 &&
         Byy_err > 0 && std::isfinite(Byy_err);
}

// A chute's summary; engine, geometry, restitutions and the starting
// stiffness from its parameters (files of older versions lack them in the
// summary).

ChuteRun chute_run_of(const ResultFile& r, const std::string& file) {
  ChuteRun c;
  static_cast<schema::ChuteSummary&>(c) = read_summary(r, schema::chute_fields());
  c.file = file;
  c.engine = r.parameters().count("engine") ? r.parameter_string("engine") : "lammps";
  c.theta = param(r, "theta");
  c.kn = param(r, "kn");
  c.kn_start = r.parameters().count("kn_start") ? param(r, "kn_start") : c.kn;
  c.preset = r.parameters().count("preset") ? r.parameter_string("preset") : "";
  c.en = r.parameters().count("en") ? param(r, "en") : 0.9;
  c.et = r.parameters().count("et") ? param(r, "et") : 0.9;
  c.bulk_slabs = slabs_of(r, true);
  c.profile = slabs_of(r, false);
  // Every file judged by SPEC's steady test, whatever its status was written with.
  SteadyInput in{c.tan_theta_check, c.ux, c.ux_trend, 0.0, {}};
  if (r.series().count("block_gammadot")) in.gammadot_blocks = r.series().at("block_gammadot").data;
  in.blocks = static_cast<double>(in.gammadot_blocks.size());
  // Without the series: the blocks from the stored |change| = |slope| blocks / |u_x|.
  if (in.blocks == 0 && std::isfinite(c.ux_change) && std::fabs(c.ux_trend.mean) > 0)
    in.blocks = c.ux_change * std::fabs(c.ux.mean) / std::fabs(c.ux_trend.mean);
  judge_steady(c, in);
  c.from_state = c.engine == "ed" && r.parameters().count("restart_in") > 0;
  if (r.parameters().count("state_in_fingerprint")) c.state_fingerprint = r.parameter_string("state_in_fingerprint");
  if (r.parameters().count("until_steady_start")) {
    c.start = r.parameter_string("until_steady_start");
    c.window = static_cast<int>(param(r, "window"));
    c.flow_tau = r.parameters().count("flow_after_tau") ? param(r, "flow_after_tau") : param(r, "flow_before_tau");
  }
  return c;
}

std::vector<const EdRun*> ed_curve(const Study& s) {
  std::vector<const EdRun*> runs;
  bool any500 = false;
  for (const auto& e : s.ed) any500 = any500 || (schema::usable(e.status) && e.n == 500);
  for (const auto& e : s.ed)
    if (schema::usable(e.status) && e.shear > 0 && (!any500 || e.n == 500)) runs.push_back(&e);
  std::sort(runs.begin(), runs.end(), [](auto* a, auto* b) { return a->phi < b->phi; });
  return runs;
}

// Linear interpolation in (phi, ln value) between the bracketing runs, with
// the local slope d ln value / d phi.
EdInterpolated ed_interpolated(const Study& s, double phi, const std::function<Estimate(const EdRun&)>& get) {
  std::vector<std::pair<double, Estimate>> pts;
  for (const auto* e : ed_curve(s)) {
    const Estimate v = get(*e);
    if (std::isfinite(v.mean) && v.mean > 0) pts.push_back({e->phi, v});
  }
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const auto& [pa, ea] = pts[i];
    const auto& [pb, eb] = pts[i + 1];
    if (phi < pa || phi > pb || pb == pa) continue;
    const double w = (phi - pa) / (pb - pa);
    const double lv = (1 - w) * std::log(ea.mean) + w * std::log(eb.mean);
    const double rel = std::hypot((1 - w) * ea.error / ea.mean, w * eb.error / eb.mean);
    const double v = std::exp(lv);
    return {{v, v * rel}, (std::log(eb.mean) - std::log(ea.mean)) / (pb - pa)};
  }
  return {};
}

Estimate ed_at(const Study& s, double phi, Estimate (*get)(const EdRun&)) {
  return ed_interpolated(s, phi, get).value;
}

bool ChuteRun::believed() const { return rejection().empty(); }

std::string ChuteRun::rejection() const {
  if (!schema::usable(status))
    return std::string("status ") + schema::to_string(status) + (reason.empty() ? "" : ": " + reason);
  // A steady status has passed SPEC's steady test (load_study judges every file by it).
  return "";
}

Estimate ed_mu(const EdRun& e) {
  return std::isfinite(e.mu.mean) ? e.mu : friction_coefficient(e.Bxy, e.Byy);
}

namespace {
std::vector<fs::path> result_files_in(const std::string& dir) {
  if (!fs::is_directory(dir)) throw ResultFileError(dir + ": not a directory");
  std::vector<fs::path> files;
  try {
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (entry.path().extension() != ".h5" || entry.path().filename() == "summary.h5") continue;
      std::error_code ec;
      if (!entry.is_regular_file(ec))
        throw ResultFileError(entry.path().string() + ": not a regular file" + (ec ? " (" + ec.message() + ")" : ""));
      files.push_back(entry.path());
    }
  } catch (const fs::filesystem_error& e) {
    throw ResultFileError(dir + ": cannot list the folder (" + e.code().message() + ")");
  }
  std::sort(files.begin(), files.end());
  return files;
}
}  // namespace

bool holds_runs(const Study& s) {
  return !s.ed_runs.empty() || !s.chute.empty() || !s.from_state.empty() || !s.shear.empty();
}

Study load_study(const std::string& dir, const std::vector<std::string>& with) {
  Study s;
  s.dir = dir;
  std::vector<fs::path> files = result_files_in(dir);
  // A file's name in the study: its file name in dir, its path relative to dir from another folder.
  std::map<fs::path, std::string> names;
  for (const auto& f : files) names[f] = f.filename().string();
  for (const auto& other : with)
    for (const auto& f : result_files_in(other)) {
      files.push_back(f);
      names[f] = fs::relative(f, dir).string();
    }
  std::map<std::string, std::string> identities;  // run identity -> file
  for (const auto& path : files) {
    const auto r = ResultFile::read(path.string());
    // Numbers that are not finite: NaN is how a result file writes "not
    // measured" (e.g. B of a no-flow chute); an infinity is never a result.
    for (const auto& [key, value] : r.summary())
      if (const auto* d = std::get_if<double>(&value); d && std::isinf(*d))
        throw ResultFileError(path.string() + ": summary '" + key + "' is infinite");
    // Two files of one run (same kind and parameters) would count it twice.
    std::string identity = r.kind();
    for (const auto& [key, value] : r.parameters()) {
      if (key == "np" || key == "deck" || key == "restart_in" || key == "state_in" || key == "ed_state_in") continue;  // how it ran, not what
      identity += "|" + key + "=";
      if (const auto* d = std::get_if<double>(&value)) identity += fmt_g(*d, 15);
      else if (const auto* i = std::get_if<std::int64_t>(&value)) identity += std::to_string(*i);
      else identity += std::get<std::string>(value);
    }
    if (r.kind() == "ed" || r.kind() == "chute" || r.kind() == "shear") {
      const auto [it, fresh] = identities.emplace(identity, names[path]);
      if (!fresh)
        throw ResultFileError(path.string() + ": the same run (kind and parameters) as " + it->second +
                              "; keep one of them");
    }
    if (r.kind() == "ed") {
      s.ed_runs.push_back(ed_run_of(r, names[path]));
    } else if (r.kind() == "chute") {
      auto run = chute_run_of(r, names[path]);
      (run.state_fingerprint.empty() ? s.chute : s.from_state).push_back(std::move(run));
    } else if (r.kind() == "shear") {
      ShearRun run;
      static_cast<schema::ShearSummary&>(run) = read_summary(r, schema::shear_fields());
      run.file = names[path];
      // Errors that hold, as bagnold shear makes them (hold_error over the blocks after the transient),
      // also for a file written before it did.
      auto kept = [&](const std::string& key) {
        std::vector<double> v;
        if (!r.series().count("block_" + key)) return v;
        const auto& all = r.series().at("block_" + key).data;
        const std::size_t n = std::min<std::size_t>(all.size(), static_cast<std::size_t>(std::max<std::int64_t>(run.blocks, 0)));
        return std::vector<double>(all.end() - static_cast<long>(n), all.end());
      };
      if (run.errors_raised.empty()) run.errors_raised = hold_shear_errors(run, kept);
      s.shear.push_back(std::move(run));
    } else if (r.kind() == "ed-equilibrium" || r.kind() == "ed-cooling") {
      throw ResultFileError(path.string() + ": an unsheared ED result (kind '" + r.kind() +
                            "', bagnold ed --shear 0) has no Bagnold coefficients for the report to compare; "
                            "move it out of the folder");
    } else {
      throw ResultFileError(path.string() + ": a result file of kind '" + r.kind() +
                            "', not a run (kinds ed, chute, shear); move it out of the folder");
    }
  }
  s.ed = combine_seeds(s.ed_runs);
  return s;
}

}  // namespace bagnold::analysis
