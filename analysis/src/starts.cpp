// Two starts: one flow, or two branches.
#include "bagnold/analysis/starts.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

#include "bagnold/schema/format.hpp"

namespace bagnold::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Estimate difference(const Estimate& a, const Estimate& b) {
  return {b.mean - a.mean, std::hypot(a.error, b.error)};
}

bool within(const Estimate& d, double z) { return std::fabs(d.mean) <= z * d.error; }

std::string text(const Estimate& e, int digits = 2) {
  return schema::format_number(e.mean, digits) + " +- " + schema::format_number(e.error, 2);
}

}  // namespace

std::vector<StartsGroup> start_groups(const Study& s) {
  std::map<std::tuple<std::string, std::string, double, double, double, double>, StartsGroup> by;
  for (const auto& c : s.chute) {
    if (c.start.empty()) continue;
    auto& g = by[{c.engine, c.preset, c.theta, c.kn, c.en, c.et}];
    g.engine = c.engine, g.preset = c.preset, g.theta = c.theta, g.kn = c.kn;
    g.runs.push_back(&c);
  }
  std::vector<StartsGroup> out;
  // The verdict tests 3 quantities of every compared group at once.
  int tests = 0;
  for (auto& [key, g] : by) {
    if (g.runs.size() < 2) continue;
    std::sort(g.runs.begin(), g.runs.end(), [](auto* a, auto* b) { return a->ux.mean < b->ux.mean; });
    std::vector<const ChuteRun*> steady;
    for (const auto* r : g.runs)
      if (r->believed()) steady.push_back(r);
    g.byy = g.phi = g.mu = {kNaN, kNaN};
    if (steady.size() >= 2) {
      const ChuteRun& a = *steady.front();
      const ChuteRun& b = *steady.back();
      g.byy = {b.Byy.mean / a.Byy.mean - 1,
               (b.Byy.mean / a.Byy.mean) * std::hypot(a.Byy.error / a.Byy.mean, b.Byy.error / b.Byy.mean)};
      g.phi = difference(a.phi, b.phi);
      g.mu = difference(a.stress_ratio, b.stress_ratio);
      g.compared = true;
      tests += 3;
    }
    out.push_back(g);
  }
  const double z = tests > 0 ? familywise_z(tests) : 0;
  for (auto& g : out) {
    g.z = z;
    g.meet = g.compared && within(g.byy, z) && within(g.phi, z) && within(g.mu, z);
  }
  return out;
}

Claim claim_two_starts(const Study& s) {
  Claim c{"a chute run until steady from two starts (below and above) reaches one flow: B_yy, phi and mu of the two "
          "within their errors (95 % family-wise)",
          Verdict::not_measured,
          "needs chutes of one engine, angle and k_n run with bagnold chute --until-steady from two starts, both steady"};
  const auto groups = start_groups(s);
  std::string ev, waiting;
  bool any = false, all = true;
  for (const auto& g : groups) {
    const std::string at = g.engine + " theta=" + schema::format_number(g.theta, 3) + " kn=" +
                           schema::format_number(g.kn, 2);
    if (!g.compared) {
      waiting += (waiting.empty() ? "" : ", ") + at;
      continue;
    }
    any = true;
    all = all && g.meet;
    ev += at + (g.meet ? " meets" : " has two branches") + ": B_yy " + text({100 * g.byy.mean, 100 * g.byy.error}) +
          " %, phi " + text(g.phi, 2) + ", mu " + text(g.mu, 2) + " (fast - slow); ";
  }
  if (!waiting.empty()) ev += "not both steady yet: " + waiting + "; ";
  if (any) {
    c.verdict = all ? Verdict::held : Verdict::not_held;
    c.evidence = ev + "band " + schema::format_number(groups.front().z, 3) + " combined errors";
  } else if (!groups.empty()) {
    c.evidence += "; " + ev;
  }
  return c;
}

}  // namespace bagnold::analysis
