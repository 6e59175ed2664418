#include "bagnold/diagnostics/slab.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace bagnold::diagnostics {

namespace {
// B = P / gammadot^2 (B_xy = -P_xy / gammadot^2 > 0 in a chute): NaN without shear.
template <class T>
void set_bagnold(T& t, double g2) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  t.bxx = g2 > 0 ? t.p[0] / g2 : nan;
  t.byy = g2 > 0 ? t.p[1] / g2 : nan;
  t.bzz = g2 > 0 ? t.p[2] / g2 : nan;
  t.bxy = g2 > 0 ? -t.p[3] / g2 : nan;
}
}  // namespace

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = 3.14159265358979323846;
enum : std::size_t { kN = 0, kMass = 1, kVolume = 2, kMomentum = 3, kMvv = 6, kVirial = 12 };
}  // namespace

long SlabGrid::index(double y) const {
  if (y_period > 0.0) {
    y = y_lo + std::fmod(y - y_lo, y_period);
    if (y < y_lo) y += y_period;
  }
  if (!(y >= y_lo && y < y_hi)) return -1;
  const auto s = static_cast<long>((y - y_lo) / width());
  return s >= static_cast<long>(slabs) ? static_cast<long>(slabs) - 1 : s;
}

SlabSums::SlabSums(std::size_t slabs) : slabs_(slabs), data_(slabs * kPerSlab, 0.0) {}

void SlabSums::add_particle(std::size_t slab, const Particle& p) {
  double* d = &data_[slab * kPerSlab];
  d[kN] += 1.0;
  d[kMass] += p.mass;
  d[kVolume] += 4.0 / 3.0 * kPi * p.radius * p.radius * p.radius;
  for (int a = 0; a < 3; ++a) d[kMomentum + a] += p.mass * p.v[a];
  d[kMvv + 0] += p.mass * p.v[0] * p.v[0];
  d[kMvv + 1] += p.mass * p.v[1] * p.v[1];
  d[kMvv + 2] += p.mass * p.v[2] * p.v[2];
  d[kMvv + 3] += p.mass * p.v[0] * p.v[1];
  d[kMvv + 4] += p.mass * p.v[0] * p.v[2];
  d[kMvv + 5] += p.mass * p.v[1] * p.v[2];
}

void SlabSums::add_virial(std::size_t slab, const Sym6& w) {
  double* d = &data_[slab * kPerSlab + kVirial];
  for (int k = 0; k < 6; ++k) d[k] += w[k];
}

void SlabSums::merge(const SlabSums& o) {
  for (std::size_t k = 0; k < data_.size() && k < o.data_.size(); ++k) data_[k] += o.data_[k];
}

SlabSums sample_slabs(const SlabGrid& grid, const std::vector<Particle>& particles, std::size_t owned,
                      const std::vector<Contact>& contacts) {
  SlabSums sums(grid.slabs);
  for (std::size_t k = 0; k < owned && k < particles.size(); ++k) {
    const auto& p = particles[k];
    if (!p.selected) continue;
    const long s = grid.index(p.x[1]);
    if (s >= 0) sums.add_particle(static_cast<std::size_t>(s), p);
  }
  for (const auto& c : contacts) {
    const auto& b = c.branch;
    const auto& f = c.force;
    const Sym6 half{0.5 * b[0] * f[0], 0.5 * b[1] * f[1], 0.5 * b[2] * f[2],
                    0.5 * b[0] * f[1], 0.5 * b[0] * f[2], 0.5 * b[1] * f[2]};
    for (int end = 0; end < 2; ++end) {
      const bool tally = end == 0 ? c.tally_i : c.tally_j;
      const auto& p = particles[static_cast<std::size_t>(end == 0 ? c.i : c.j)];
      if (!tally || !p.selected) continue;
      const long s = grid.index(p.x[1]);
      if (s >= 0) sums.add_virial(static_cast<std::size_t>(s), half);
    }
  }
  return sums;
}

void SlabFields::flatten_into(double* out) const {
  out[0] = phi;
  out[1] = density;
  for (int a = 0; a < 3; ++a) out[2 + a] = u[a];
  for (int k = 0; k < 6; ++k) out[5 + k] = p_kin[k];
  for (int k = 0; k < 6; ++k) out[11 + k] = p_con[k];
}

SlabFields SlabFields::unflatten(const double* v) {
  SlabFields f;
  f.phi = v[0];
  f.density = v[1];
  for (int a = 0; a < 3; ++a) f.u[a] = v[2 + a];
  for (int k = 0; k < 6; ++k) f.p_kin[k] = v[5 + k];
  for (int k = 0; k < 6; ++k) f.p_con[k] = v[11 + k];
  return f;
}

std::vector<SlabFields> to_fields(const SlabGrid& grid, const SlabSums& sums) {
  std::vector<SlabFields> out(sums.slabs());
  const double vol = grid.volume();
  for (std::size_t s = 0; s < sums.slabs(); ++s) {
    auto& f = out[s];
    const double m = sums.at(s, kMass);
    f.phi = sums.at(s, kVolume) / vol;
    f.density = m / vol;
    Vec3 mom{sums.at(s, kMomentum), sums.at(s, kMomentum + 1), sums.at(s, kMomentum + 2)};
    if (m > 0)
      for (int a = 0; a < 3; ++a) f.u[a] = mom[a] / m;
    // sum m c c = sum m v v - M u u
    const int ia[6] = {0, 1, 2, 0, 0, 1};
    const int ib[6] = {0, 1, 2, 1, 2, 2};
    for (int k = 0; k < 6; ++k) {
      const double muu = m > 0 ? mom[ia[k]] * mom[ib[k]] / m : 0.0;
      f.p_kin[k] = (sums.at(s, kMvv + k) - muu) / vol;
      f.p_con[k] = sums.at(s, kVirial + k) / vol;
    }
  }
  return out;
}

std::vector<SlabProfile> make_profile(const SlabGrid& grid, const std::vector<SlabFields>& fields) {
  const std::size_t n = fields.size();
  std::vector<SlabProfile> out(n);
  const double w = grid.width();
  for (std::size_t s = 0; s < n; ++s) {
    auto& p = out[s];
    p.y = grid.center(s);
    p.fields = fields[s];
    for (int k = 0; k < 6; ++k) p.p[k] = fields[s].p_kin[k] + fields[s].p_con[k];
    if (n >= 2) {
      const std::size_t lo = s == 0 ? 0 : s - 1;
      const std::size_t hi = s + 1 == n ? s : s + 1;
      p.gammadot = (fields[hi].u[0] - fields[lo].u[0]) / (static_cast<double>(hi - lo) * w);
    }
    set_bagnold(p, p.gammadot * p.gammadot);
  }
  return out;
}

BulkValues bulk_values(const std::vector<SlabProfile>& profile, const YRange& bulk) {
  BulkValues b;
  double n = 0.0, g2 = 0.0;
  for (const auto& s : profile) {
    if (!bulk.contains(s.y)) continue;
    n += 1.0;
    b.phi += s.fields.phi;
    b.ux += s.fields.u[0];
    g2 += s.gammadot * s.gammadot;
    for (int k = 0; k < 6; ++k) b.p[k] += s.p[k];
  }
  if (n == 0) {
    b.phi = b.ux = b.gammadot = b.bxx = b.byy = b.bzz = b.bxy = b.stress_ratio = kNaN;
    for (auto& v : b.p) v = kNaN;
    return b;
  }
  b.phi /= n;
  b.ux /= n;
  g2 /= n;
  for (auto& v : b.p) v /= n;
  b.gammadot = std::sqrt(g2);
  set_bagnold(b, g2);
  b.stress_ratio = b.p[1] != 0 ? -b.p[3] / b.p[1] : kNaN;
  return b;
}

double free_surface(const std::vector<SlabProfile>& profile, double fraction) {
  double phi_max = 0.0;
  for (const auto& s : profile) phi_max = std::fmax(phi_max, s.fields.phi);
  if (profile.empty() || phi_max <= 0.0) return kNaN;
  const double level = fraction * phi_max;
  for (std::size_t k = profile.size(); k-- > 0;) {
    if (profile[k].fields.phi >= level) {
      if (k + 1 == profile.size()) return profile[k].y;
      const double p0 = profile[k].fields.phi, p1 = profile[k + 1].fields.phi;
      return profile[k].y + (p0 - level) / (p0 - p1) * (profile[k + 1].y - profile[k].y);
    }
  }
  return kNaN;
}

SlabAverager::SlabAverager(SlabGrid grid, YRange bulk, std::size_t block_size)
    : grid_(grid), bulk_(bulk), block_size_(block_size == 0 ? 1 : block_size),
      run_sum_(grid.slabs * SlabFields::kValues, 0.0), block_sum_(grid.slabs * SlabFields::kValues, 0.0) {}

void SlabAverager::add(const SlabSums& global_sample) {
  const auto fields = to_fields(grid_, global_sample);
  std::vector<double> flat(grid_.slabs * SlabFields::kValues);
  for (std::size_t s = 0; s < fields.size(); ++s) fields[s].flatten_into(&flat[s * SlabFields::kValues]);
  for (std::size_t k = 0; k < flat.size(); ++k) {
    run_sum_[k] += flat[k];
    block_sum_[k] += flat[k];
  }
  ++samples_;
  if (++in_block_ == block_size_) {
    for (auto& v : block_sum_) v /= static_cast<double>(block_size_);
    block_fields_.push_back(block_sum_);
    std::fill(block_sum_.begin(), block_sum_.end(), 0.0);
    in_block_ = 0;
  }
}

void SlabAverager::restore(const State& s) {
  const std::size_t values = grid_.slabs * SlabFields::kValues;
  bool ok = s.run_sum.size() == values && s.block_sum.size() == values && s.in_block < block_size_;
  for (const auto& b : s.block_fields) ok = ok && b.size() == values;
  if (!ok) throw std::invalid_argument("slab averager state does not match its grid of " + std::to_string(grid_.slabs) + " slabs");
  samples_ = s.samples;
  in_block_ = s.in_block;
  run_sum_ = s.run_sum;
  block_sum_ = s.block_sum;
  block_fields_ = s.block_fields;
}

namespace {
std::vector<SlabFields> unflatten_all(const std::vector<double>& flat, std::size_t slabs, double scale) {
  std::vector<SlabFields> out(slabs);
  std::vector<double> tmp(SlabFields::kValues);
  for (std::size_t s = 0; s < slabs; ++s) {
    for (std::size_t k = 0; k < SlabFields::kValues; ++k) tmp[k] = flat[s * SlabFields::kValues + k] * scale;
    out[s] = SlabFields::unflatten(tmp.data());
  }
  return out;
}
}  // namespace

std::vector<SlabProfile> SlabAverager::profile() const {
  if (block_fields_.empty()) {
    const double scale = samples_ > 0 ? 1.0 / static_cast<double>(samples_) : 0.0;
    return make_profile(grid_, unflatten_all(run_sum_, grid_.slabs, scale));
  }
  std::vector<double> mean(run_sum_.size(), 0.0);
  for (const auto& b : block_fields_)
    for (std::size_t k = 0; k < mean.size(); ++k) mean[k] += b[k];
  return make_profile(grid_, unflatten_all(mean, grid_.slabs, 1.0 / static_cast<double>(block_fields_.size())));
}

std::vector<BulkValues> SlabAverager::block_bulk() const {
  std::vector<BulkValues> out;
  for (const auto& b : block_fields_)
    out.push_back(bulk_values(make_profile(grid_, unflatten_all(b, grid_.slabs, 1.0)), bulk_));
  return out;
}

std::vector<SlabAverager::SlabErrors> SlabAverager::slab_errors() const {
  std::vector<std::vector<SlabProfile>> blocks;
  for (const auto& b : block_fields_) blocks.push_back(make_profile(grid_, unflatten_all(b, grid_.slabs, 1.0)));
  std::vector<SlabErrors> out(grid_.slabs);
  for (std::size_t s = 0; s < grid_.slabs; ++s) {
    auto error = [&](auto get) {
      std::vector<double> v;
      for (const auto& prof : blocks) v.push_back(get(prof[s]));
      for (double x : v)
        if (!std::isfinite(x)) return kNaN;
      return schema::block_estimate(v).error;
    };
    out[s].phi = error([](const SlabProfile& p) { return p.fields.phi; });
    out[s].gammadot = error([](const SlabProfile& p) { return p.gammadot; });
    out[s].byy = error([](const SlabProfile& p) { return p.byy; });
    out[s].bxy = error([](const SlabProfile& p) { return p.bxy; });
    out[s].stress_ratio = error([](const SlabProfile& p) { return p.p[1] != 0 ? -p.p[3] / p.p[1] : kNaN; });
  }
  return out;
}

SlabAverager::Summary SlabAverager::summary(const StatusCriteria& c) const {
  Summary out{};
  out.mean = bulk_values(profile(), bulk_);
  const auto blocks = block_bulk();
  auto series = [&](auto get) {
    std::vector<double> v;
    for (const auto& b : blocks) v.push_back(get(b));
    return v;
  };
  const auto ux = series([](const BulkValues& b) { return b.ux; });
  out.phi = schema::block_estimate(series([](const BulkValues& b) { return b.phi; }));
  out.ux = schema::block_estimate(ux);
  out.gammadot = schema::block_estimate(series([](const BulkValues& b) { return b.gammadot; }));
  out.bxx = schema::block_estimate(series([](const BulkValues& b) { return b.bxx; }));
  out.byy = schema::block_estimate(series([](const BulkValues& b) { return b.byy; }));
  out.bzz = schema::block_estimate(series([](const BulkValues& b) { return b.bzz; }));
  out.bxy = schema::block_estimate(series([](const BulkValues& b) { return b.bxy; }));
  out.stress_ratio = schema::block_estimate(series([](const BulkValues& b) { return b.stress_ratio; }));
  out.ux_trend = trend(ux);
  // Point values come from the mean profile (less biased by noise in gammadot^2 than block means).
  if (!blocks.empty()) {
    out.bxx.mean = out.mean.bxx;
    out.byy.mean = out.mean.byy;
    out.bzz.mean = out.mean.bzz;
    out.bxy.mean = out.mean.bxy;
    out.gammadot.mean = out.mean.gammadot;
    out.stress_ratio.mean = out.mean.stress_ratio;
  }
  if (!(out.mean.gammadot >= c.min_gammadot)) {
    out.status = Status::no_flow;
    // B = P / gammadot^2 of a resting layer is noise over ~0 (measured at
    // 19 deg: gammadot 3e-8, B_yy 1e16): reported as null, as documented.
    // The stress ratio P_xy/P_yy needs no gammadot and stays (= tan(theta)
    // for a static layer too).
    for (Estimate* e : {&out.bxx, &out.byy, &out.bzz, &out.bxy}) e->mean = e->error = std::nan("");
    for (double* b : {&out.mean.bxx, &out.mean.byy, &out.mean.bzz, &out.mean.bxy}) *b = std::nan("");
  } else if (blocks.size() < c.min_blocks) {
    out.status = Status::no_steady_state;
  } else {
    const double change = std::fabs(out.ux_trend.mean) * static_cast<double>(blocks.size());
    const bool significant = std::fabs(out.ux_trend.mean) > c.trend_sigmas * out.ux_trend.error;
    out.status = significant && change > c.trend_relative * std::fabs(out.mean.ux) ? Status::accelerating
                                                                                  : Status::steady;
  }
  return out;
}

}  // namespace bagnold::diagnostics
