#pragma once
// What the ruler units share inside the analysis library (not installed): the
// number spelling of verdict evidence and the helpers that build chute claims.
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "bagnold/analysis/stiff_end.hpp"
#include "bagnold/analysis/study.hpp"
#include "bagnold/analysis/verdict.hpp"
#include "bagnold/schema/format.hpp"

namespace bagnold::analysis::detail {

using schema::Status;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

inline std::string fmt_g(double v, int digits = 4) { return schema::format_number(v, digits); }

inline bool near_kn(double kn, double target) { return std::fabs(kn / target - 1.0) < 1e-3; }

// "geometry narrow" / "geometries narrow, quick": the chutes a verdict rests on.
inline std::string geometries(const std::vector<const ChuteRun*>& runs) {
  std::set<std::string> g;
  for (const auto* r : runs) g.insert(r->preset.empty() ? "?" : r->preset);
  std::string out;
  for (const auto& x : g) out += (out.empty() ? "" : ", ") + x;
  return (g.size() > 1 ? "geometries " : "geometry ") + out + ": ";
}

inline std::string pm_text(const Estimate& e, int digits = 3) {
  return fmt_g(e.mean, digits) + "+-" + fmt_g(e.error, 2);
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
inline std::vector<const ChuteRun*> believed_chutes(const Study& s, Pred pred) {
  std::vector<const ChuteRun*> v;
  for (const auto& c : s.chute)
    if (c.engine == "lammps" && c.believed() && pred(c)) v.push_back(&c);
  return v;
}

inline std::string z_text(const ChuteRun& r) { return "Z=" + pm_text(r.Z); }

// What a claim that finds no steady chute has instead: the runs that are not
// steady, with their Z and why they are not believed.
template <class Pred>
inline std::string without_steady(const Study& s, std::string text, Pred pred) {
  std::string seen;
  for (const auto& c : s.chute)
    if (c.engine == "lammps" && !c.believed() && pred(c) && std::isfinite(c.Z.mean))
      seen += (seen.empty() ? "" : "; ") + std::string("theta=") + fmt_g(c.theta) + ": " + z_text(c) + ", " +
              c.rejection();
  return seen.empty() ? text : text + " (not steady: " + seen + ")";
}

}  // namespace bagnold::analysis::detail
