#include "bagnold/analysis/study.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "bagnold/analysis/result_file.hpp"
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

Estimate est(const ResultFile& r, const std::string& key) {
  return {num(r, key), num(r, key + "_err")};
}

Bagnold bagnold_of(const ResultFile& r) {
  return {est(r, "Bxx"), est(r, "Byy"), est(r, "Bzz"), est(r, "Bxy")};
}

std::string fmt_g(double v, int digits = 4) {
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

bool usable(const std::string& status) {
  return status == status::complete || status == status::steady;
}

// ED Bagnold coefficient at phi by linear interpolation in (phi, ln B) between
// the two bracketing usable ED runs; NaN outside the ED range.
Estimate ed_interpolate(const Study& s, double phi, Estimate Bagnold::*component) {
  std::vector<const EdRun*> runs;
  for (const auto& e : s.ed)
    if (usable(e.status) && std::isfinite((e.B.*component).mean) && (e.B.*component).mean > 0) runs.push_back(&e);
  std::sort(runs.begin(), runs.end(), [](auto* a, auto* b) { return a->phi < b->phi; });
  for (std::size_t i = 0; i + 1 < runs.size(); ++i) {
    const EdRun& a = *runs[i];
    const EdRun& b = *runs[i + 1];
    if (phi < a.phi || phi > b.phi || b.phi == a.phi) continue;
    const double w = (phi - a.phi) / (b.phi - a.phi);
    const Estimate ea = a.B.*component, eb = b.B.*component;
    const double lv = (1 - w) * std::log(ea.mean) + w * std::log(eb.mean);
    const double rel = std::hypot((1 - w) * ea.err / ea.mean, w * eb.err / eb.mean);
    const double v = std::exp(lv);
    return {v, v * rel};
  }
  return {kNaN, kNaN};
}

}  // namespace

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
  if (!usable(status)) return "status " + status;
  const double m = tan_theta_check.mean, e = tan_theta_check.err;
  if (!std::isfinite(m)) return "no B_xy/B_yy";
  const double dev = std::fabs(m - 1.0);
  if (dev > 0.05 && !(std::isfinite(e) && dev <= 3 * e))
    return "(B_xy/B_yy)/tan(theta) = " + fmt_g(m, 3) + " +- " + fmt_g(e, 2) + ": not a steady bulk";
  return "";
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
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().extension() == ".h5" &&
        entry.path().filename() != "summary.h5")
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  for (const auto& path : files) {
    const auto r = ResultFile::read(path.string());
    if (r.kind() == "ed") {
      EdRun e;
      e.file = path.filename().string();
      e.status = r.status();
      e.reason = r.status_reason();
      e.phi = param(r, "phi");
      e.en = param(r, "en");
      e.et = param(r, "et");
      e.shear = r.parameters().count("shear") ? param(r, "shear") : 1.0;
      const double n = param(r, "n");
      e.n = std::isfinite(n) ? static_cast<int>(n) : 0;
      e.B = bagnold_of(r);
      e.Bxx_over_Byy = est(r, "Bxx_over_Byy");
      e.T = num(r, "T");
      e.gc_collision = num(r, "gc_collision");
      e.gc_rdf = est(r, "gc_rdf");
      e.Q6 = num(r, "Q6");
      e.q6 = num(r, "q6");
      e.overlaps = num(r, "overlaps");
      s.ed.push_back(e);
    } else if (r.kind() == "chute") {
      ChuteRun c;
      c.file = path.filename().string();
      c.status = r.status();
      c.reason = r.status_reason();
      c.engine = r.parameters().count("engine") ? r.parameter_string("engine") : "lammps";
      c.theta = param(r, "theta");
      c.kn = param(r, "kn");
      c.kn_start = r.parameters().count("kn_start") ? param(r, "kn_start") : c.kn;
      c.phi = num(r, "phi");
      c.gammadot = num(r, "gammadot");
      c.B = bagnold_of(r);
      c.Z = est(r, "Z");
      c.force_ratio = est(r, "force_ratio");
      c.tan_theta_check = est(r, "tan_theta_check");
      s.chute.push_back(c);
    } else {
      s.skipped.push_back(path.filename().string() + " (kind '" + r.kind() + "')");
    }
  }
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
    if (!usable(e.status) || !(e.en < 1.0)) continue;
    add(e.phi, e.gc_collision, "ed-collision", e.en, e.et);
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
    if (!usable(e.status) || !(e.en < 1.0) || !(e.gc_collision > 0)) continue;
    const auto b = theory::bagnold_coefficients(e.phi, e.gc_collision, e.en, e.et);
    const double th[] = {b.Bxx, b.Byy, b.Bzz, b.Bxy};
    for (int k = 0; k < 4; ++k)
      out.push_back({"theory/ED", "phi=" + fmt_g(e.phi) + " N=" + std::to_string(e.n), components[k].first,
                     ratio({th[k], 0.0}, e.B.*components[k].second)});
  }
  // DE / ED at the chute's bulk phi
  for (const auto& c : s.chute) {
    if (c.engine != "lammps" || !c.believed()) continue;
    for (const auto& [name, member] : components) {
      const Estimate ed = ed_interpolate(s, c.phi, member);
      if (!std::isfinite(ed.mean)) continue;
      out.push_back({"DE/ED", "theta=" + fmt_g(c.theta) + " kn=" + fmt_g(c.kn) + " phi=" + fmt_g(c.phi),
                     name, ratio(c.B.*member, ed)});
    }
  }
  // LIGGGHTS / LAMMPS at equal theta, kn (both started directly)
  for (const auto& lg : s.chute) {
    if (lg.engine != "liggghts" || !lg.believed()) continue;
    for (const auto& lm : s.chute) {
      if (lm.engine != "lammps" || !lm.believed() || lm.continued() || lm.theta != lg.theta || lm.kn != lg.kn)
        continue;
      for (const auto& [name, member] : components)
        out.push_back({"LIGGGHTS/LAMMPS", "theta=" + fmt_g(lg.theta) + " kn=" + fmt_g(lg.kn), name,
                       ratio(lg.B.*member, lm.B.*member)});
      out.push_back({"LIGGGHTS/LAMMPS", "theta=" + fmt_g(lg.theta) + " kn=" + fmt_g(lg.kn), "Z",
                     ratio(lg.Z, lm.Z)});
    }
  }
  // Stiffness continuation / direct start at equal theta, kn: the error
  // continuation introduces (issue 6).
  for (const auto& ct : s.chute) {
    if (ct.engine != "lammps" || !ct.continued() || !ct.believed()) continue;
    for (const auto& d : s.chute) {
      if (d.engine != "lammps" || d.continued() || !d.believed() || d.theta != ct.theta || d.kn != ct.kn) continue;
      const std::string at = "theta=" + fmt_g(ct.theta) + " kn=" + fmt_g(ct.kn) + " from kn=" + fmt_g(ct.kn_start);
      for (const auto& [name, member] : components) out.push_back({"continued/direct", at, name, ratio(ct.B.*member, d.B.*member)});
      out.push_back({"continued/direct", at, "Z", ratio(ct.Z, d.Z)});
      out.push_back({"continued/direct", at, "phi", ratio({ct.phi, 0.0}, {d.phi, 0.0})});
    }
  }
  return out;
}

std::vector<Claim> verdicts(const Study& s) {
  std::vector<Claim> claims;
  auto chute_at = [&](auto pred) {  // believed LAMMPS chutes
    std::vector<const ChuteRun*> v;
    for (const auto& c : s.chute)
      if (c.engine == "lammps" && c.believed() && pred(c)) v.push_back(&c);
    return v;
  };
  {
    const auto runs = chute_at([](const ChuteRun& c) { return c.kn >= 2e8 * 0.999 && c.theta > 21.0; });
    Claim c{"mean coordination number Z < 1 at k_n = 2e8 for theta > 21 deg", Verdict::not_measured,
            "no steady chute at k_n = 2e8, theta > 21 deg"};
    if (!runs.empty()) {
      bool all = true;
      std::string ev;
      for (const auto* r : runs) {
        all = all && r->Z.mean < 1.0;
        ev += "theta=" + fmt_g(r->theta) + ": Z=" + fmt_g(r->Z.mean, 3) + "+-" + fmt_g(r->Z.err, 2) + "; ";
      }
      c.verdict = all ? Verdict::held : Verdict::not_held;
      c.evidence = ev;
    }
    claims.push_back(c);
  }
  {
    const auto runs = chute_at([](const ChuteRun& c) { return std::fabs(c.kn - 2e5) < 1.0; });
    // "~0.2": read as 0.15 <= ratio <= 0.25 (a quarter either side).
    Claim c{"force ratio (2nd largest / largest contact force) ~0.2 at k_n = 2e5 (0.15-0.25)",
            Verdict::not_measured, "no steady chute at k_n = 2e5"};
    if (!runs.empty()) {
      bool all = true;
      std::string ev;
      for (const auto* r : runs) {
        all = all && r->force_ratio.mean >= 0.15 && r->force_ratio.mean <= 0.25;
        ev += "theta=" + fmt_g(r->theta) + ": " + fmt_g(r->force_ratio.mean, 3) + "+-" +
              fmt_g(r->force_ratio.err, 2) + "; ";
      }
      c.verdict = all ? Verdict::held : Verdict::not_held;
      c.evidence = ev;
    }
    claims.push_back(c);
  }
  {
    Claim c{"theory with the measured g_c within 40 % (normal) and 20 % (shear) of ED",
            Verdict::not_measured, "no complete ED run"};
    double worst_normal = 0, worst_shear = 0;
    int count = 0;
    for (const auto& a : agreements(s)) {
      if (a.comparison != "theory/ED" || !std::isfinite(a.ratio.mean)) continue;
      ++count;
      const double dev = std::fabs(a.ratio.mean - 1.0);
      (a.quantity == "Bxy" ? worst_shear : worst_normal) =
          std::max(a.quantity == "Bxy" ? worst_shear : worst_normal, dev);
    }
    if (count) {
      c.verdict = worst_normal <= 0.4 && worst_shear <= 0.2 ? Verdict::held : Verdict::not_held;
      c.evidence = "largest deviation: normal " + fmt_g(100 * worst_normal, 3) + " %, shear " +
                   fmt_g(100 * worst_shear, 3) + " % over " + std::to_string(count / 4) + " ED runs";
    }
    claims.push_back(c);
  }
  {
    Claim c{"sheared g_c is 10-100x the equilibrium (Torquato) value", Verdict::not_measured,
            "no complete ED run"};
    double lo = INFINITY, hi = 0;
    for (const auto& e : s.ed) {
      if (!usable(e.status) || !(e.gc_collision > 0) || e.en >= 1.0) continue;
      const double r = e.gc_collision / theory::gc_torquato(e.phi);
      lo = std::min(lo, r);
      hi = std::max(hi, r);
    }
    if (hi > 0) {
      c.verdict = lo >= 10 && hi <= 100 ? Verdict::held : Verdict::not_held;
      c.evidence = "g_c(ED collisions)/g_c(Torquato) from " + fmt_g(lo, 3) + " to " + fmt_g(hi, 3);
    }
    claims.push_back(c);
  }
  {
    Claim c{"B_xx = B_yy within 1 % (or within the errors: 95 % family-wise) and B_zz < B_yy (ED)",
            Verdict::not_measured, "no complete ED run"};
    std::vector<const EdRun*> runs;
    for (const auto& e : s.ed)
      if (usable(e.status) && std::isfinite(e.B.xx.mean)) runs.push_back(&e);
    if (!runs.empty()) {
      const double z = familywise_z(static_cast<int>(runs.size()));
      bool all = true;
      double worst = 0, worst_sigma = 0;
      for (const auto* e : runs) {
        // The run's own block ratio where it has one (correlated errors);
        // else B_xx/B_yy with the two errors taken as independent.
        const bool own = std::isfinite(e->Bxx_over_Byy.mean) && std::isfinite(e->Bxx_over_Byy.err);
        const auto r = own ? e->Bxx_over_Byy : ratio(e->B.xx, e->B.yy);
        const double dev = std::fabs(r.mean - 1.0);
        if (dev > worst) worst = dev, worst_sigma = dev / r.err;
        all = all && (dev <= 0.01 || dev <= z * r.err) && e->B.zz.mean < e->B.yy.mean;
      }
      c.verdict = all ? Verdict::held : Verdict::not_held;
      c.evidence = "largest |B_xx/B_yy - 1| = " + fmt_g(100 * worst, 3) + " % (" + fmt_g(worst_sigma, 3) +
                   " sigma) over " + std::to_string(runs.size()) + " runs (errors band " + fmt_g(z, 3) + " sigma)";
    }
    claims.push_back(c);
  }
  {
    Claim c{"B_xy/B_yy = tan(theta) in the chute bulk (within the errors: 95 % family-wise)",
            Verdict::not_measured, "no steady chute"};
    std::vector<const ChuteRun*> runs;
    for (const auto& run : s.chute)
      if (run.engine == "lammps" && usable(run.status)) runs.push_back(&run);
    if (!runs.empty()) {
      const double z = familywise_z(static_cast<int>(runs.size()));
      bool all = true;
      std::string ev = "band " + fmt_g(z, 3) + " sigma over " + std::to_string(runs.size()) + " runs; ";
      for (const auto* r : runs) {
        all = all && std::fabs(r->tan_theta_check.mean - 1.0) <= z * r->tan_theta_check.err;
        ev += "theta=" + fmt_g(r->theta) + " kn=" + fmt_g(r->kn) + ": " + fmt_g(r->tan_theta_check.mean, 4) +
              "+-" + fmt_g(r->tan_theta_check.err, 2) + "; ";
      }
      c.verdict = all ? Verdict::held : Verdict::not_held;
      c.evidence = ev;
    }
    claims.push_back(c);
  }
  return claims;
}

}  // namespace bagnold::analysis
