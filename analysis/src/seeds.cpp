#include "bagnold/analysis/seeds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string_view>
#include <tuple>

namespace bagnold::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// What makes runs the same state: everything but the seed.
using StateKey = std::tuple<double, std::int64_t, double, double, double, double, double, double>;
StateKey state_of(const EdRun& e) { return {e.phi, e.n, e.en, e.et, e.shear, e.tc, e.equilibrate, e.average}; }

// The usable runs grouped by state, in the order of each state's first run.
std::vector<std::vector<const EdRun*>> usable_states(const std::vector<EdRun>& runs) {
  std::vector<std::vector<const EdRun*>> groups;
  std::map<StateKey, std::size_t> index;
  for (const auto& e : runs) {
    if (!schema::usable(e.status)) continue;
    const auto [it, fresh] = index.emplace(state_of(e), groups.size());
    if (fresh) groups.emplace_back();
    groups[it->second].push_back(&e);
  }
  return groups;
}

struct Spread {
  int k = 0;                       // finite means
  double mean = kNaN, sd = kNaN;   // over the seeds (sample SD, k - 1)
  double block_mean = kNaN;        // mean of the finite block errors
  double block_rms = kNaN;         // their root mean square
};
Spread spread(const std::vector<const EdRun*>& group, Estimate schema::EdSummary::*q) {
  Spread s;
  double sum = 0, err_sum = 0, err_sq = 0;
  int errs = 0;
  for (const auto* e : group) {
    const Estimate& v = e->*q;
    if (std::isfinite(v.mean)) {
      sum += v.mean;
      ++s.k;
    }
    if (std::isfinite(v.error)) {
      err_sum += v.error;
      err_sq += v.error * v.error;
      ++errs;
    }
  }
  if (s.k == 0) return s;
  s.mean = sum / s.k;
  if (s.k >= 2) {
    double ss = 0;
    for (const auto* e : group)
      if (std::isfinite((e->*q).mean)) ss += ((e->*q).mean - s.mean) * ((e->*q).mean - s.mean);
    s.sd = std::sqrt(ss / (s.k - 1));
  }
  if (errs > 0) {
    s.block_mean = err_sum / errs;
    s.block_rms = std::sqrt(err_sq / errs);
  }
  return s;
}

// The combination of one field over the seeds of a state. Numbers the seeds
// share (the state itself) stay bitwise as they are; other numbers are
// averaged, counts of work and of overlaps summed.
struct Combine {
  EdRun& out;
  const std::vector<const EdRun*>& group;
  const char* name;
  double f;

  void operator()(Estimate schema::EdSummary::*q) const {
    const Spread s = spread(group, q);
    if (s.k < 2) {
      out.*q = {s.mean, s.k == 1 ? f * s.block_rms : kNaN};
      return;
    }
    const double root_k = std::sqrt(static_cast<double>(s.k));
    const double block = std::isfinite(s.block_rms) ? f * s.block_rms / root_k : 0.0;
    out.*q = {s.mean, std::max(s.sd / root_k, block)};
  }
  void operator()(double schema::EdSummary::*m) const {
    double sum = 0;
    bool same = true;
    for (const auto* e : group) {
      sum += e->*m;
      same = same && (e->*m == group.front()->*m);
    }
    if (!same) out.*m = sum / static_cast<double>(group.size());
  }
  void operator()(std::int64_t schema::EdSummary::*m) const {
    if (std::string_view(name) != "collisions" && std::string_view(name) != "overlaps") return;
    std::int64_t sum = 0;
    for (const auto* e : group) sum += e->*m;
    out.*m = sum;
  }
  void operator()(bool schema::EdSummary::*m) const {
    for (const auto* e : group) out.*m = out.*m || e->*m;
  }
  template <class T>
  void operator()(T schema::EdSummary::*) const {}  // text and status: the first run's
};

}  // namespace

const std::vector<std::pair<const char*, Estimate schema::EdSummary::*>>& scatter_quantities() {
  using S = schema::EdSummary;
  static const std::vector<std::pair<const char*, Estimate S::*>> q = {
      {"Bxx", &S::Bxx}, {"Byy", &S::Byy}, {"Bzz", &S::Bzz},           {"Bxy", &S::Bxy},
      {"T", &S::T},     {"gc_collision", &S::gc_collision}, {"gc_rdf", &S::gc_rdf}};
  return q;
}

std::vector<SeedScatter> seed_scatter(const std::vector<EdRun>& runs) {
  auto groups = usable_states(runs);
  std::sort(groups.begin(), groups.end(), [](const auto& a, const auto& b) {
    return std::pair{a.front()->phi, a.front()->n} < std::pair{b.front()->phi, b.front()->n};
  });
  std::vector<SeedScatter> out;
  for (const auto& g : groups) {
    if (g.size() < 2) continue;
    for (const auto& [name, q] : scatter_quantities()) {
      const Spread s = spread(g, q);
      if (s.k < 2 || !std::isfinite(s.block_mean) || !(s.mean != 0)) continue;
      out.push_back({g.front()->phi, g.front()->n, s.k, name, s.mean, s.sd / std::abs(s.mean),
                     s.block_mean / std::abs(s.mean)});
    }
  }
  return out;
}

std::vector<StateFactor> state_factors(const std::vector<SeedScatter>& scatter) {
  std::vector<StateFactor> out;
  std::vector<int> terms;
  for (const auto& s : scatter) {
    if (out.empty() || out.back().phi != s.phi || out.back().n != s.n) {
      out.push_back({s.phi, s.n, s.seeds, 0.0});
      terms.push_back(0);
    }
    out.back().factor += s.ratio() * s.ratio();
    out.back().seeds = std::min(out.back().seeds, s.seeds);
    ++terms.back();
  }
  for (std::size_t i = 0; i < out.size(); ++i) out[i].factor = std::sqrt(out[i].factor / terms[i]);
  return out;
}

std::vector<SizeFactor> size_factors(const std::vector<StateFactor>& states) {
  std::map<std::int64_t, double> by_n;
  for (const auto& s : states) by_n[s.n] = std::max(by_n[s.n], s.factor);
  std::vector<SizeFactor> out;
  for (const auto& [n, f] : by_n) out.push_back({n, f});
  return out;
}

const std::vector<SizeFactor>& measured_size_factors() {
  // studies/ed-seeds (10 seeds at phi = 0.52, 0.55, 0.57; the worst state is
  // phi = 0.57 at N = 500 and phi = 0.55 at N = 2048); tests/analysis
  // recomputes them from its result files.
  static const std::vector<SizeFactor> f = {{500, 1.11}, {2048, 1.56}};
  return f;
}

double scatter_factor(std::int64_t n) {
  const auto& f = measured_size_factors();
  if (n >= f.back().n) return f.back().factor;
  const SizeFactor* best = &f.front();
  for (const auto& s : f)
    if (std::abs(std::log(static_cast<double>(n) / static_cast<double>(s.n))) <
        std::abs(std::log(static_cast<double>(n) / static_cast<double>(best->n))))
      best = &s;
  return best->factor;
}

std::vector<EdRun> combine_seeds(const std::vector<EdRun>& runs) {
  const auto groups = usable_states(runs);
  std::map<const EdRun*, const std::vector<const EdRun*>*> first_of;
  for (const auto& g : groups) first_of[g.front()] = &g;
  std::vector<EdRun> out;
  for (const auto& e : runs) {
    if (!schema::usable(e.status)) {
      out.push_back(e);
      continue;
    }
    const auto it = first_of.find(&e);
    if (it == first_of.end()) continue;  // a later seed of a state already written
    const auto& g = *it->second;
    EdRun c = e;
    c.seeds = static_cast<int>(g.size());
    c.scatter_factor = scatter_factor(c.n);
    for (std::size_t i = 1; i < g.size(); ++i) c.file += ";" + g[i]->file;
    for (const auto& field : schema::ed_fields())
      std::visit(Combine{c, g, field.name, c.scatter_factor}, field.member);
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace bagnold::analysis
