// The engine cross-check: LIGGGHTS against LAMMPS from one state.
#include "bagnold/analysis/engine_check.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "ruler_support.hpp"

namespace bagnold::analysis {

using namespace detail;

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

// The engine cross-check from one state: every pair within the family-wise band.
std::vector<const ChuteRun*> unpaired_from_state(const Study& s, const std::vector<EngineRow>& rows) {
  std::vector<const ChuteRun*> out;
  for (const auto& c : s.from_state)
    if (std::none_of(rows.begin(), rows.end(), [&](const EngineRow& r) { return r.liggghts == &c || r.lammps == &c; }))
      out.push_back(&c);
  return out;
}

std::vector<SelfTwin> self_twins(const Study& s, const std::vector<EngineRow>& rows) {
  std::vector<SelfTwin> out;
  auto sig = [](const Estimate& x, const Estimate& y) {
    const double e = std::hypot(x.error, y.error);
    return e > 0 ? (x.mean - y.mean) / e : kNaN;
  };
  for (const auto& r : rows)
    for (const auto& src : s.chute) {
      const ChuteRun& b = *r.lammps;
      if (src.engine != "lammps" || src.continued() || src.preset != b.preset || src.theta != b.theta || src.kn != b.kn)
        continue;
      out.push_back({&b, &src, sig(b.Byy, src.Byy), sig(b.Bxy, src.Bxy), sig(b.Z, src.Z), sig(b.phi, src.phi)});
    }
  return out;
}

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

}  // namespace bagnold::analysis
