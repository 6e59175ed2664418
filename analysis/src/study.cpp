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
#include "bagnold/analysis/steady.hpp"
#include "bagnold/analysis/summary_file.hpp"
#include "bagnold/schema/format.hpp"
#include "bagnold/theory/contact.hpp"
#include "bagnold/theory/kinetic.hpp"
#include "bagnold/theory/pair_distribution.hpp"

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
    out.push_back(sl);
  }
  return out;
}

std::string fmt_g(double v, int digits = 4) { return schema::format_number(v, digits); }

// Linear interpolation in (phi, ln value) between the bracketing runs, with
// the local slope d ln value / d phi.
struct Interpolated {
  Estimate value{kNaN, kNaN};
  double log_slope = kNaN;
};
Interpolated interpolate(const Study& s, double phi, const std::function<Estimate(const EdRun&)>& get) {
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

// DE / ED at the chute's bulk phi, the ED error including the chute's phi
// error carried through the ED curve's slope.
Estimate de_over_ed(const Study& s, const ChuteRun& c, Estimate Bagnold::*component) {
  const auto ed = interpolate(s, c.phi.mean, [component](const EdRun& e) { return e.B().*component; });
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
                          const Estimate& bulk, int* used = nullptr) {
  double num = 0, den = 0;
  int n = 0;
  for (const auto& slab : c.bulk_slabs) {
    const auto ed = interpolate(s, slab.phi, [component](const EdRun& e) { return e.B().*component; });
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
  return c;
}

}  // namespace

std::vector<const EdRun*> ed_curve(const Study& s) {
  std::vector<const EdRun*> runs;
  bool any500 = false;
  for (const auto& e : s.ed) any500 = any500 || (schema::usable(e.status) && e.n == 500);
  for (const auto& e : s.ed)
    if (schema::usable(e.status) && e.shear > 0 && (!any500 || e.n == 500)) runs.push_back(&e);
  std::sort(runs.begin(), runs.end(), [](auto* a, auto* b) { return a->phi < b->phi; });
  return runs;
}

Estimate ed_at(const Study& s, double phi, Estimate (*get)(const EdRun&)) {
  return interpolate(s, phi, get).value;
}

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
    r.dlnB_dphi = interpolate(s, c.phi.mean, [](const EdRun& e) { return e.Byy; }).log_slope;
    const Estimate q = r.de_over_ed_slabs.yy;
    r.phi_offset = q.mean > 0 && std::isfinite(r.dlnB_dphi) && r.dlnB_dphi != 0
                       ? Estimate{std::log(q.mean) / r.dlnB_dphi, q.error / q.mean / std::fabs(r.dlnB_dphi)}
                       : Estimate{kNaN, kNaN};
    rows.push_back(r);
  }
  return rows;
}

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
    rows.push_back(r);
  }
  return rows;
}

double familywise_z(int k, double alpha) {
  if (k < 1) throw std::invalid_argument("familywise_z: number of runs " + std::to_string(k) + " must be >= 1");
  if (!(alpha > 0 && alpha < 1))
    throw std::invalid_argument("familywise_z: level " + fmt_g(alpha) + " must lie in (0, 1)");
  // Two-sided tail P(|N(0,1)| > z) = erfc(z / sqrt 2) = alpha / k; erfc
  // falls monotonically, so bisection on [0, 40] converges to round-off.
  const double target = alpha / k;
  double lo = 0.0, hi = 40.0;
  for (int it = 0; it < 200 && hi - lo > 1e-13; ++it) {
    const double mid = 0.5 * (lo + hi);
    (std::erfc(mid / std::sqrt(2.0)) > target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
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

std::string deciding_clause(const Claim& c) {
  std::string clause = c.evidence.substr(0, c.evidence.find("; "));
  if (clause.size() > 160) clause = clause.substr(0, 157) + "...";
  return clause;
}

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::held: return "held";
    case Verdict::not_held: return "not held";
    case Verdict::not_measured: return "not measured";
  }
  return "?";
}

Study load_study(const std::string& dir) {
  if (!fs::is_directory(dir)) throw ResultFileError(dir + ": not a directory");
  Study s;
  s.dir = dir;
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
      if (key == "np" || key == "deck" || key == "restart_in" || key == "state_in") continue;  // how it ran, not what
      identity += "|" + key + "=";
      if (const auto* d = std::get_if<double>(&value)) identity += fmt_g(*d, 15);
      else if (const auto* i = std::get_if<std::int64_t>(&value)) identity += std::to_string(*i);
      else identity += std::get<std::string>(value);
    }
    if (r.kind() == "ed" || r.kind() == "chute" || r.kind() == "shear") {
      const auto [it, fresh] = identities.emplace(identity, path.filename().string());
      if (!fresh)
        throw ResultFileError(path.string() + ": the same run (kind and parameters) as " + it->second +
                              "; keep one of them");
    }
    if (r.kind() == "ed") {
      s.ed_runs.push_back(ed_run_of(r, path.filename().string()));
    } else if (r.kind() == "chute") {
      auto run = chute_run_of(r, path.filename().string());
      (run.state_fingerprint.empty() ? s.chute : s.from_state).push_back(std::move(run));
    } else if (r.kind() == "shear") {
      ShearRun run;
      static_cast<schema::ShearSummary&>(run) = read_summary(r, schema::shear_fields());
      run.file = path.filename().string();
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

std::vector<EngineRow> engine_rows(const Study& s) {
  std::vector<EngineRow> rows;
  auto diff = [](const Estimate& a, const Estimate& b) { return Estimate{a.mean - b.mean, std::hypot(a.error, b.error)}; };
  for (const auto& lg : s.from_state) {
    if (lg.engine != "liggghts") continue;
    for (const auto& lm : s.from_state) {
      if (lm.engine != "lammps" || lm.state_fingerprint != lg.state_fingerprint || lm.preset != lg.preset ||
          lm.theta != lg.theta || lm.kn != lg.kn || !(std::fabs(lm.time_sampled - lg.time_sampled) < 1e-6))
        continue;
      EngineRow r{&lg, &lm, diff(lg.Byy, lm.Byy), diff(lg.Bxy, lm.Bxy), diff(lg.Z, lm.Z), diff(lg.phi, lm.phi), 0, ""};
      for (const auto& [name, d] : {std::pair{"B_yy", r.byy}, std::pair{"B_xy", r.bxy}, std::pair{"Z", r.z},
                                    std::pair{"phi", r.phi}}) {
        const double sigma = d.error > 0 ? std::fabs(d.mean) / d.error : kNaN;
        if (!(sigma <= r.worst_sigma)) r.worst_sigma = sigma, r.worst = name;  // NaN wins: not measured
      }
      rows.push_back(r);
    }
  }
  return rows;
}

double engine_band(const std::vector<EngineRow>& rows) {
  return familywise_z(4 * static_cast<int>(std::max<std::size_t>(1, rows.size())));
}

namespace {

bool near_kn(double kn, double target) { return std::fabs(kn / target - 1.0) < 1e-3; }

// "geometry narrow" / "geometries narrow, quick": the chutes a verdict rests on.
std::string geometries(const std::vector<const ChuteRun*>& runs) {
  std::set<std::string> g;
  for (const auto* r : runs) g.insert(r->preset.empty() ? "?" : r->preset);
  std::string out;
  for (const auto& x : g) out += (out.empty() ? "" : ", ") + x;
  return (g.size() > 1 ? "geometries " : "geometry ") + out + ": ";
}

std::string pm_text(const Estimate& e, int digits = 3) {
  return fmt_g(e.mean, digits) + "+-" + fmt_g(e.error, 2);
}

// The stiffest believed LAMMPS chute per angle.
std::map<double, const StiffnessRow*> stiffest_per_angle(const std::vector<StiffnessRow>& rows) {
  std::map<double, const StiffnessRow*> out;
  for (const auto& r : rows)
    if (!out.count(r.run->theta) || r.run->kn > out[r.run->theta]->run->kn) out[r.run->theta] = &r;
  return out;
}

// Each chute claim about one quantity per run: all runs pass `ok`, evidence lists `text`.
template <class Pred, class Text>
Claim chute_claim(std::string statement, std::string none, const std::vector<const ChuteRun*>& runs, Pred ok,
                  Text text) {
  Claim c{std::move(statement), Verdict::not_measured, std::move(none)};
  if (runs.empty()) return c;
  bool all = true;
  std::string ev = geometries(runs);
  for (const auto* r : runs) {
    all = all && ok(*r);
    ev += "theta=" + fmt_g(r->theta) + ": " + text(*r) + "; ";
  }
  c.verdict = all ? Verdict::held : Verdict::not_held;
  c.evidence = ev;
  return c;
}

// Believed LAMMPS chutes that pass pred.
template <class Pred>
std::vector<const ChuteRun*> believed_chutes(const Study& s, Pred pred) {
  std::vector<const ChuteRun*> v;
  for (const auto& c : s.chute)
    if (c.engine == "lammps" && c.believed() && pred(c)) v.push_back(&c);
  return v;
}

std::string z_text(const ChuteRun& r) { return "Z=" + pm_text(r.Z); }

// What a claim that finds no steady chute has instead: the runs that are not
// steady, with their Z and why they are not believed.
template <class Pred>
std::string without_steady(const Study& s, std::string text, Pred pred) {
  std::string seen;
  for (const auto& c : s.chute)
    if (c.engine == "lammps" && !c.believed() && pred(c) && std::isfinite(c.Z.mean))
      seen += (seen.empty() ? "" : "; ") + std::string("theta=") + fmt_g(c.theta) + ": " + z_text(c) + ", " +
              c.rejection();
  return seen.empty() ? text : text + " (not steady: " + seen + ")";
}

// Z at the stiffest spring: below 1 above 21 deg, below 1.5 at 21 deg.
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

std::vector<const EdRun*> sheared_runs(const Study& s) {
  std::vector<const EdRun*> sheared;
  for (const auto& e : s.ed)
    if (schema::usable(e.status) && e.en < 1.0 && e.shear > 0) sheared.push_back(&e);
  return sheared;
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

// The engine cross-check from one state: every pair within the family-wise band.
Claim claim_engines_agree(const Study& s) {
  const auto rows = engine_rows(s);
  const double z = engine_band(rows);
  Claim c{"LIGGGHTS and LAMMPS agree from one state: LIGGGHTS - LAMMPS of B_yy, B_xy, Z and phi within " +
              fmt_g(z, 3) + " combined errors (95 % family-wise over the 4 quantities of every pair)",
          Verdict::not_measured, "needs a LIGGGHTS and a LAMMPS chute from the same state ([liggghts] start = \"lammps\")"};
  if (rows.empty()) return c;
  bool all = true;
  std::string ev;
  for (const auto& r : rows) {
    // Not "steady" required: from one state both engines go through the same
    // flow, transient or not; a run without the numbers (failed) fails here.
    all = all && r.worst_sigma <= z;
    ev += r.liggghts->preset + " theta=" + fmt_g(r.liggghts->theta) + " kn=" + fmt_g(r.liggghts->kn) + ", " +
          fmt_g(r.liggghts->time_sampled, 3) + " tau from the state (" + schema::to_string(r.liggghts->status) + " / " +
          schema::to_string(r.lammps->status) + "): largest |difference| " + r.worst + " " +
          fmt_g(r.worst_sigma, 3) + " combined errors; ";
  }
  c.verdict = all ? Verdict::held : Verdict::not_held;
  c.evidence = ev;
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

}  // namespace

// One function per claim of the study; the report lists them in this order.
std::vector<Claim> verdicts(const Study& s) {
  const auto rows = stiffness_rows(s);
  const auto sheared = sheared_runs(s);
  return {claim_z_above_21(s),           claim_z_at_21(s),
          claim_crossover(rows),         claim_b_vs_kn(s),
          claim_de_ed_theory(s, rows),   claim_like_for_like(s), claim_equal_i(s),
          claim_force_ratio(s),
          claim_theory_vs_ed(s),         claim_gc_vs_equilibrium(sheared),
          claim_gc_estimates(sheared),   claim_normal_stresses(s),
          claim_random_and_size(sheared), claim_ed_fails(s),
          claim_engines_agree(s),        claim_shear_limit(s),
          claim_tan_theta(s)};
}
}  // namespace bagnold::analysis
