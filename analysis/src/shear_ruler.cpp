#include "bagnold/analysis/shear_ruler.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>

#include "bagnold/schema/format.hpp"

namespace bagnold::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool same(double a, double b) { return std::fabs(a - b) <= 1e-9 * std::max(1.0, std::fabs(a)); }

// The ED state of a DE shear point: usable, sheared, same phi and
// restitution; of those, the one with the same N if there is one.
const EdRun* ed_partner(const Study& s, const ShearRun& d) {
  const EdRun* best = nullptr;
  for (const auto& e : s.ed) {
    if (!schema::usable(e.status) || !(e.shear > 0) || !same(e.phi, d.phi) || !same(e.en, d.en) || !same(e.et, d.et))
      continue;
    if (best == nullptr || (e.n == d.n && best->n != d.n)) best = &e;
  }
  return best;
}

// d ln B_yy / d phi of ED at phi: the mean of the slopes of the ED segments
// on either side of phi (one side at the end of the sweep); NaN with fewer
// than two ED states.
double ed_log_slope(const Study& s, double phi) {
  const auto curve = ed_curve(s);
  std::vector<double> slopes;
  for (std::size_t i = 0; i + 1 < curve.size(); ++i) {
    const EdRun& a = *curve[i];
    const EdRun& b = *curve[i + 1];
    if (!(a.Byy.mean > 0 && b.Byy.mean > 0) || same(a.phi, b.phi)) continue;
    const bool touches = (phi >= a.phi - 1e-12 && phi <= b.phi + 1e-12);
    if (touches) slopes.push_back((std::log(b.Byy.mean) - std::log(a.Byy.mean)) / (b.phi - a.phi));
  }
  if (slopes.empty()) return kNaN;
  double sum = 0;
  for (double v : slopes) sum += v;
  return sum / static_cast<double>(slopes.size());
}

Estimate phi_offset_of(const Estimate& r, double slope) {
  if (!(r.mean > 0) || !std::isfinite(slope) || slope == 0) return {kNaN, kNaN};
  return {std::log(r.mean) / slope, r.error / r.mean / std::fabs(slope)};
}

}  // namespace

std::string hold_shear_errors(schema::ShearSummary& s,
                              const std::function<std::vector<double>(const std::string&)>& blocks) {
  std::string raised;
  auto hold = [&](const char* name, Estimate& e, const std::vector<double>& v) {
    if (hold_error(e, v)) raised += (raised.empty() ? "" : ",") + std::string(name);
  };
  for (auto [key, member] : {std::pair{"Bxx", &schema::ShearSummary::Bxx}, std::pair{"Byy", &schema::ShearSummary::Byy},
                             std::pair{"Bzz", &schema::ShearSummary::Bzz}, std::pair{"Bxy", &schema::ShearSummary::Bxy},
                             std::pair{"T", &schema::ShearSummary::T}})
    hold(key, s.*member, blocks(key));
  const auto bxy = blocks("Bxy"), byy = blocks("Byy");
  std::vector<double> mu;
  for (std::size_t i = 0; i < std::min(bxy.size(), byy.size()); ++i) mu.push_back(bxy[i] / byy[i]);
  hold("mu", s.mu, mu);
  return raised;
}

std::vector<ShearComparison> shear_comparisons(const Study& s) {
  std::vector<ShearComparison> out;
  for (const auto& d : s.shear) {
    if (!schema::usable(d.status)) continue;
    const EdRun* e = ed_partner(s, d);
    if (e == nullptr) continue;
    ShearComparison c;
    c.de = &d;
    c.ed = e;
    c.byy = ratio(d.Byy, e->Byy);
    c.bxy = ratio(d.Bxy, e->Bxy);
    c.mu = ratio(d.mu, ed_mu(*e));
    c.T = ratio(d.T, e->T);
    c.dlnB_dphi = ed_log_slope(s, d.phi);
    c.phi_offset = phi_offset_of(c.byy, c.dlnB_dphi);
    out.push_back(c);
  }
  std::stable_sort(out.begin(), out.end(), [](const ShearComparison& a, const ShearComparison& b) {
    return a.de->phi != b.de->phi ? a.de->phi < b.de->phi : a.de->tc_gd > b.de->tc_gd;
  });
  return out;
}

LinearFit fit_to_hard_limit(const std::vector<std::pair<double, Estimate>>& points) {
  return fit_line(points, kMaxFitTcGd);
}

std::vector<ShearLimit> shear_limits(const std::vector<ShearComparison>& rows) {
  std::map<double, std::vector<const ShearComparison*>> by_phi;
  for (const auto& r : rows) by_phi[r.de->phi].push_back(&r);
  std::vector<ShearLimit> out;
  for (const auto& [phi, list] : by_phi) {
    ShearLimit l;
    l.phi = phi;
    auto pts = [&](Estimate ShearComparison::*m) {
      std::vector<std::pair<double, Estimate>> p;
      for (const auto* r : list)
        if (r->de->binary) p.push_back({r->de->tc_gd, r->*m});
      return fit_to_hard_limit(p);
    };
    l.byy = pts(&ShearComparison::byy);
    l.bxy = pts(&ShearComparison::bxy);
    l.mu = pts(&ShearComparison::mu);
    l.T = pts(&ShearComparison::T);
    l.dlnB_dphi = list.front()->dlnB_dphi;
    l.phi_offset = phi_offset_of(l.byy.intercept, l.dlnB_dphi);
    out.push_back(l);
  }
  return out;
}

Claim claim_shear_limit(const Study& s) {
  Claim c{"soft spheres approach hard spheres as k_n -> infinity: homogeneous shear at equal phi, the k_n -> inf "
          "intercepts of DE/ED of B_yy and mu are 1 within their errors",
          Verdict::not_measured,
          "needs DE shear runs (bagnold shear --engine lammps) at >= 3 stiffnesses with binary contacts and t_c gammadot <= 1e-3 beside "
          "an ED run at the same phi"};
  const auto limits = shear_limits(shear_comparisons(s));
  int fits = 0;
  for (const auto& l : limits) fits += l.byy.ok && l.mu.ok ? 2 : 0;
  if (fits == 0) return c;
  const double z = familywise_z(fits);
  bool all = true;
  std::string ev;
  auto text = [](const Estimate& e) {
    return schema::format_number(e.mean, 4) + " +- " + schema::format_number(e.error, 2);
  };
  for (const auto& l : limits) {
    if (!(l.byy.ok && l.mu.ok)) continue;
    const bool ok_b = std::fabs(l.byy.intercept.mean - 1) <= z * l.byy.intercept.error;
    const bool ok_mu = std::fabs(l.mu.intercept.mean - 1) <= z * l.mu.intercept.error;
    all = all && ok_b && ok_mu;
    const std::string offset = std::isfinite(l.phi_offset.mean)
                                   ? "a phi offset of " + text(l.phi_offset)
                                   : std::string("no ED slope of B(phi) here: one ED state");
    ev += "phi=" + schema::format_number(l.phi, 4) + ": B_yy " + text(l.byy.intercept) + " (" + offset + "), mu " +
          text(l.mu.intercept) + " over " + std::to_string(l.byy.points) + " stiffnesses; ";
  }
  c.verdict = all ? Verdict::held : Verdict::not_held;
  c.evidence = ev + "band " + schema::format_number(z, 3) + " sigma (family-wise over " + std::to_string(fits) + ")";
  return c;
}

}  // namespace bagnold::analysis
