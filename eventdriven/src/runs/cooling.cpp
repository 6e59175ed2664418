#include "bagnold/ed/cooling.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include <time.h>

#include "bagnold/ed/interactions/collision_rule.hpp"
#include "bagnold/ed/error.hpp"
#include "bagnold/schema/format.hpp"
#include "bagnold/ed/initial_state.hpp"

namespace bagnold::ed {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Per-collision Maxwellian averages of the translational energy change,
// <dE_tr> = 4 (-A T + B T_rot) (docs/ed.md, the Huthmann-Zippelius
// coefficients; B = 0 for smooth spheres, A = (1 - e_n^2)/4).
struct EnergyExchange {
  double A, B;
};
EnergyExchange energy_exchange(double en, double et) {
  const double q = kMomentOfInertia / 0.25;  // I/(m a^2) = 2/5
  const double eta = q * (1 + et) / (2 * (1 + q));
  return {(1 - en * en) / 4 + eta * (1 - eta), eta * eta / q};
}

// Duration- (or otherwise) weighted mean of per-segment values with the
// standard error of such a mean: value = sum w_k x_k / sum w_k.
Estimate weighted_mean(const std::vector<double>& x, const std::vector<double>& w) {
  const std::size_t k = x.size();
  if (k == 0) return {kNaN, kNaN};
  double sw = 0, swx = 0;
  for (std::size_t i = 0; i < k; ++i) sw += w[i], swx += w[i] * x[i];
  const double mean = swx / sw;
  if (k < 2) return {mean, kNaN};
  double v = 0;
  for (std::size_t i = 0; i < k; ++i) v += (w[i] / sw) * (w[i] / sw) * (x[i] - mean) * (x[i] - mean);
  return {mean, std::sqrt(v * static_cast<double>(k) / static_cast<double>(k - 1))};
}

}  // namespace

bool conserves_energy(double en, double et) { return en == 1.0 && (et == -1.0 || et == 1.0); }

void check_cooling_config(const CoolingConfig& c) {
  check_packing(c.n, c.phi, c.aspect);
  check_restitution(c.en, c.et);
  if (conserves_energy(c.en, c.et))
    throw InvalidInput("e_n = " + schema::format_number(c.en) + ", e_t = " + schema::format_number(c.et) + " conserve energy: nothing cools");
  if (!(c.equilibrate >= 0.0 && c.equilibrate <= 1e9))
    throw InvalidInput("equilibration = " + schema::format_number(c.equilibrate) +
                       " collisions per particle is outside the valid range 0 .. 1e9");
  if (!(c.cool > 0.0 && c.cool <= kMaxCoolingCollisions))
    throw InvalidInput("cooling = " + schema::format_number(c.cool) + " collisions per particle is outside the valid range 0 < .. <= " +
                       schema::format_number(kMaxCoolingCollisions) + " (a small box clusters and T underflows beyond)");
  if (c.segments < 4 || c.segments > 1000)
    throw InvalidInput("segments = " + std::to_string(c.segments) + " is outside the valid range 4 .. 1000");
  if (static_cast<double>(c.n) * c.cool < 10.0 * c.segments)
    throw InvalidInput("cooling = " + schema::format_number(c.cool) + " collisions per particle is too short for " +
                       std::to_string(c.segments) + " segments");
  EngineConfig ec;
  ec.restitution = {c.en, c.et};
  ec.box = box_for(c.n, c.phi, c.aspect);
  check_config(ec, c.n);
}

CoolingRun::CoolingRun(const CoolingConfig& config) : config_(config) {
  check_cooling_config(config_);
  Random rng(config_.seed);
  const Packing packing = packing_for(config_.n, config_.phi, config_.aspect, rng);
  EngineConfig ec;
  ec.restitution = {1.0, -1.0};
  ec.box = packing.box;
  ec.queue = config_.queue;
  elastic_ = std::make_unique<Engine>(ec, thermal_state(packing.positions, packing.box, 1.0, 0.0, rng));
  const auto n = static_cast<double>(config_.n);
  equilibrate_end_ = static_cast<std::uint64_t>(std::llround(config_.equilibrate * n));
  end_ = equilibrate_end_ + static_cast<std::uint64_t>(std::llround(config_.cool * n));
  sample_every_ = std::max<std::uint64_t>(1, config_.n / 10);
  if (equilibrate_end_ == 0) start_cooling();
}

CoolingRun::~CoolingRun() = default;

std::uint64_t CoolingRun::collisions() const {
  return cooling_ ? equilibrate_end_ + cooling_->collisions() : elastic_->collisions();
}

bool CoolingRun::finished() const {
  if (!cooling_) return elastic_->collapsed();
  return cooling_->collapsed() || collisions() >= end_;
}

double CoolingRun::progress() const {
  return end_ ? std::min(1.0, static_cast<double>(collisions()) / static_cast<double>(end_)) : 1.0;
}

void CoolingRun::start_cooling() {
  // Same positions, velocities and spins; the clock restarts at the first
  // inelastic collision's reference time t = 0.
  std::vector<ParticleState> state(elastic_->size());
  for (std::size_t i = 0; i < state.size(); ++i)
    state[i] = {elastic_->position(i), elastic_->velocity(i), elastic_->spin(i)};
  EngineConfig ec = elastic_->config();
  ec.restitution = {config_.en, config_.et};
  cooling_ = std::make_unique<Engine>(ec, state);
  elastic_.reset();
  const auto k = sample_kinetic(*cooling_);
  last_t_ = 0.0;
  last_T_ = k.temperature();
  last_Trot_ = k.spin_energy / (3.0 * static_cast<double>(config_.n));
  open_ = Segment{};
  open_.T0 = last_T_;
  series_.insert(series_.end(), {0.0, 0.0, last_T_, last_Trot_});
  next_sample_ = sample_every_;
  next_segment_ = (end_ - equilibrate_end_) / static_cast<std::uint64_t>(config_.segments);
}

void CoolingRun::sample() {
  const auto k = sample_kinetic(*cooling_);
  const double n = static_cast<double>(config_.n);
  const double t = cooling_->time(), T = k.temperature(), Trot = k.spin_energy / (3.0 * n);
  const double dt = t - last_t_;
  open_.sqrtT_integral += 0.5 * dt * (std::sqrt(last_T_) + std::sqrt(T));
  open_.ratio_integral += 0.5 * dt * (last_Trot_ / last_T_ + Trot / T);
  last_t_ = t;
  last_T_ = T;
  last_Trot_ = Trot;
  const std::uint64_t c = cooling_->collisions();
  series_.insert(series_.end(), {t, static_cast<double>(c) / n, T, Trot});
  while (next_sample_ <= c) next_sample_ += sample_every_;
  if (c >= next_segment_) {
    open_.t1 = t;
    open_.T1 = T;
    open_.c1 = c;
    segments_.push_back(open_);
    open_ = Segment{};
    open_.t0 = t;
    open_.T0 = T;
    open_.c0 = c;
    const auto done = static_cast<std::uint64_t>(segments_.size()) + 1;
    next_segment_ = (end_ - equilibrate_end_) * done / static_cast<std::uint64_t>(config_.segments);
  }
}

bool CoolingRun::advance(std::uint64_t chunk) {
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = process_cpu_seconds();
  const std::uint64_t target = std::min(end_, collisions() + chunk);
  while (!finished() && collisions() < target) {
    if (!cooling_) {
      if (!elastic_->run(std::min(target, equilibrate_end_))) break;
      if (elastic_->collisions() >= equilibrate_end_) start_cooling();
      continue;
    }
    const std::uint64_t next = std::min({target - equilibrate_end_, next_sample_, next_segment_});
    const bool alive = cooling_->run(next);
    const std::uint64_t c = cooling_->collisions();
    if (c >= next_sample_ || c >= next_segment_) sample();
    if (!alive) break;
  }
  wall_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  cpu_seconds_ += process_cpu_seconds() - cpu_start;
  return finished();
}

CoolingSummary CoolingRun::summary() const {
  CoolingSummary s;
  s.config = config_;
  const Engine& e = cooling_ ? *cooling_ : *elastic_;
  s.box = e.box();
  const double n = static_cast<double>(config_.n);
  const double done = static_cast<double>(collisions());
  s.collisions_per_s = wall_seconds_ > 0 ? done / wall_seconds_ : 0.0;
  s.cpu_collisions_per_s = cpu_seconds_ > 0 ? done / cpu_seconds_ : 0.0;
  if (e.collapsed()) {
    s.status = Status::collapsed;
    s.reason = e.collapse_reason();
  } else {
    s.status = finished() ? Status::complete : Status::running;
  }
  s.overlaps = e.overlaps_at_contact();
  s.max_overlap = e.max_overlap_at_contact();
  const auto rep = e.validate_state(1e-9, false);
  s.overlaps += rep.overlaps;
  s.max_overlap = std::max(s.max_overlap, rep.max_overlap);
  s.series = series_;
  s.segments_done = static_cast<int>(segments_.size());
  if (!cooling_ || segments_.empty()) {
    s.zeta = s.gc_collision = s.zeta_first_half = s.zeta_second_half = s.Trot_over_T_end = {kNaN, kNaN};
    s.t0 = s.haff_max_deviation = s.zeta_enskog_per_gc = kNaN;
    return s;
  }
  s.collisions = segments_.back().c1;
  s.time = segments_.back().t1;
  s.T0 = series_[2];
  s.Trot0 = series_[3];
  s.T_end = segments_.back().T1;
  for (std::size_t r = 0; r + 3 < series_.size(); r += 4)
    if (series_[r] == s.time) s.Trot_end = series_[r + 3];
  const double number_density = n / e.volume();
  // Plain names, not a structured binding: C++17 lambdas cannot capture those
  // (clang refuses, gcc allows).
  const EnergyExchange exchange = energy_exchange(config_.en, config_.et);
  const double A = exchange.A, B = exchange.B;
  // Per segment k: the measured Haff rate, its Enskog prediction per unit g_c
  // and the collision-rate g_c; weights: duration (rates), int sqrt(T) dt (g_c).
  struct Rates {
    std::vector<double> zeta, per_gc, gc, ratio, duration, sqrtT;
  };
  auto rates_of = [&](std::size_t first, std::size_t last) {
    Rates r;
    for (std::size_t k = first; k < last; ++k) {
      const auto& g = segments_[k];
      const double dt = g.t1 - g.t0;
      r.zeta.push_back(2.0 * (1.0 / std::sqrt(g.T1) - 1.0 / std::sqrt(g.T0)) / dt);
      r.per_gc.push_back(16.0 / 3.0 * std::sqrt(M_PI) * number_density * (A - B * g.ratio_integral / dt));
      r.gc.push_back(2.0 * static_cast<double>(g.c1 - g.c0) / n /
                     (4.0 * number_density * std::sqrt(M_PI) * g.sqrtT_integral));
      r.ratio.push_back(g.ratio_integral / dt);
      r.duration.push_back(dt);
      r.sqrtT.push_back(g.sqrtT_integral);
    }
    return r;
  };
  const std::size_t K = segments_.size();
  const Rates all = rates_of(0, K);
  for (std::size_t k = 0; k < K; ++k) {
    const auto& g = segments_[k];
    s.segment_table.insert(s.segment_table.end(), {g.t0, g.t1, g.T0, g.T1, static_cast<double>(g.c1 - g.c0),
                                                   all.zeta[k], all.gc[k]});
  }
  s.zeta = weighted_mean(all.zeta, all.duration);  // = 2 (T_end^-1/2 - T0^-1/2) / t
  s.gc_collision = weighted_mean(all.gc, all.sqrtT);
  s.zeta_enskog_per_gc = weighted_mean(all.per_gc, all.duration).mean;
  s.t0 = 2.0 / (s.zeta.mean * std::sqrt(s.T0));
  for (std::size_t r = 0; r + 3 < series_.size(); r += 4) {
    const double haff = s.T0 / std::pow(1.0 + series_[r] / s.t0, 2);
    s.haff_max_deviation = std::max(s.haff_max_deviation, std::abs(series_[r + 2] / haff - 1.0));
  }
  // Homogeneity: the two halves' rates, each over its own Enskog rate per
  // unit g_c (which moves while T_rot/T settles for rough spheres).
  const Rates first = rates_of(0, K / 2), second = rates_of(K / 2, K);
  s.zeta_first_half = weighted_mean(first.zeta, first.duration);
  s.zeta_second_half = weighted_mean(second.zeta, second.duration);
  s.Trot_over_T_end = weighted_mean(second.ratio, second.duration);
  auto normalised = [](const Rates& r) {
    std::vector<double> x;
    for (std::size_t k = 0; k < r.zeta.size(); ++k) x.push_back(r.zeta[k] / r.per_gc[k]);
    return weighted_mean(x, r.duration);
  };
  const Estimate h1 = normalised(first), h2 = normalised(second);
  if (std::isfinite(h1.error) && std::isfinite(h2.error))
    s.homogeneous = std::abs(h1.mean - h2.mean) <= 3.0 * std::hypot(h1.error, h2.error);
  return s;
}

}  // namespace bagnold::ed
