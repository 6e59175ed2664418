#include "bagnold/ed/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <time.h>

#include "bagnold/ed/checkpoint_file.hpp"
#include "bagnold/ed/error.hpp"
#include "bagnold/schema/blocking.hpp"
#include "bagnold/schema/format.hpp"

namespace bagnold::ed {
namespace {

// The blocks of older checkpoint formats, read and converted by Run::load.
struct BlockV2 {  // checkpoint format version 2
  double pxx, pyy, pzz, pxy, T, Trot, nu, gc_rdf, gc_rdf_fine, speed_ratio, approaching;
};
struct BlockV1 {  // checkpoint format version 1
  double pxx, pyy, pzz, pxy, T, Trot, nu, gc_rdf, gc_rdf_fine;
};

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Version 2 adds the near-contact velocity sums of g(r), version 3 the
// quadratic contact fit per block, version 4 the first blocks that hold
// them. Versions 1-3 are still read: the new quantities then come from the
// blocks completed after the resume only (null if none), and the window's
// per-bin contact velocities of a version-1 file are NaN (partial sums).
// Version 5: the same payload, checksummed with the standard FNV-1a 64
// offset basis (14695981039346656037); versions 1-4 used 1469598103934665603
// (a digit short) and are still verified with it.
constexpr std::uint32_t kCheckpointVersion = 5;
constexpr std::uint32_t kFirstStandardChecksumVersion = 5;
constexpr int kFineFitBins = 5;  // r < 1.005 d
constexpr CheckpointKind kCheckpointKind{{'B', 'G', 'N', 'L', 'D', 'E', 'D', '\0'}, "bagnold ED checkpoint", kCheckpointVersion,
                                         kFirstStandardChecksumVersion};

// Mean block temperature (raw units), 0 without blocks.
template <class B>
double mean_block_temperature(const std::vector<B>& blocks) {
  double t = 0.0;
  for (const auto& b : blocks) t += b.T;
  return blocks.empty() ? 0.0 : t / static_cast<double>(blocks.size());
}

// Bin 0 of the fine g(r): mean inward speed / sqrt(T/pi) and fraction approaching.
void contact_velocities(const RadialDistribution& g, double T, double& speed_ratio, double& approaching) {
  const double pairs = g.fine_counts()[0], in = g.fine_approaching()[0];
  speed_ratio = pairs > 0 && T > 0 ? g.fine_approach_speed_sum()[0] / pairs / std::sqrt(T / M_PI) : 0.0;
  approaching = pairs > 0 ? in / pairs : 0.0;
}

double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}


}  // namespace

void check_run_config(const RunConfig& c) {
  check_packing(c.n, c.phi, c.aspect);
  check_restitution(c.en, c.et);
  if (!(c.shear >= 0.0 && c.shear <= 1e6))
    throw InvalidInput("shear rate = " + schema::format_number(c.shear) + " is outside the valid range 0 <= gammadot <= 1e6");
  if (!(c.tc >= 0.0 && c.tc < 1.0)) throw InvalidInput("t_c = " + schema::format_number(c.tc) + " is outside the valid range 0 <= t_c < 1");
  if (!(c.equilibrate >= 0.0 && c.equilibrate <= 1e9))
    throw InvalidInput("equilibration = " + schema::format_number(c.equilibrate) + " collisions per particle is outside the valid range 0 .. 1e9");
  if (!(c.average > 0.0 && c.average <= 1e9))
    throw InvalidInput("averaging = " + schema::format_number(c.average) + " collisions per particle is outside the valid range 0 < .. <= 1e9");
  if (c.blocks < 2 || c.blocks > 1000)
    throw InvalidInput("blocks = " + std::to_string(c.blocks) + " is outside the valid range 2 .. 1000");
  if (static_cast<double>(c.n) * c.average < 10.0 * c.blocks)
    throw InvalidInput("averaging = " + schema::format_number(c.average) + " collisions per particle is too short for " +
                       std::to_string(c.blocks) + " blocks");
  if (!(c.temperature0 >= 0.0 && std::isfinite(c.temperature0)))
    throw InvalidInput("initial temperature = " + schema::format_number(c.temperature0) + " is outside the valid range >= 0");
  const Vec3 box = box_for(c.n, c.phi, c.aspect);
  EngineConfig ec;
  ec.shear = c.shear;
  ec.restitution = {c.en, c.et};
  ec.box = box;
  check_config(ec, c.n);
}

Run::Run(const RunConfig& config) : config_(config) {
  check_run_config(config_);
  Random rng(config_.seed);
  const Packing packing = packing_for(config_.n, config_.phi, config_.aspect, rng);
  const Vec3& box = packing.box;
  const double t0 = config_.temperature0 > 0.0 ? config_.temperature0
                                                : (config_.shear > 0.0 ? config_.shear * config_.shear : 1.0);
  const auto state = thermal_state(packing.positions, box, t0, config_.shear, rng);
  EngineConfig ec;
  ec.shear = config_.shear;
  ec.restitution = {config_.en, config_.et};
  ec.tc = config_.shear > 0.0 ? config_.tc / config_.shear : config_.tc;
  ec.box = box;
  ec.queue = config_.queue;
  // Collapse: consecutive collisions closer than 1e-9 mean free times.
  ec.collapse_interval = 1e-9 / (config_.shear > 0.0 ? config_.shear : std::sqrt(t0));
  engine_ = std::make_unique<Engine>(ec, state);
  const auto n = static_cast<std::uint64_t>(config_.n);
  equilibrate_end_ = static_cast<std::uint64_t>(std::llround(config_.equilibrate * static_cast<double>(n)));
  end_ = equilibrate_end_ + static_cast<std::uint64_t>(std::llround(config_.average * static_cast<double>(n)));
  sample_every_ = std::max<std::uint64_t>(1, n / 4);
  rdf_every_ = std::max<std::uint64_t>(1, 10 * n);
  series_every_ = std::max<std::uint64_t>(1, 10 * n);
  next_series_ = 0;
  attach();
}

Run::~Run() = default;

void Run::attach() {
  engine_->add_observer(&window_);
  engine_->add_observer(&block_);
}

bool Run::finished() const { return engine_->collapsed() || engine_->collisions() >= end_; }

double Run::progress() const {
  return end_ ? std::min(1.0, static_cast<double>(engine_->collisions()) / static_cast<double>(end_)) : 1.0;
}

void Run::take_sample() {
  const KineticSample s = sample_kinetic(*engine_);
  for (int k = 0; k < 9; ++k) kin_sum_.momentum_flux[k] += s.momentum_flux[k];
  kin_sum_.spin_energy += s.spin_energy;
  kin_sum_.n = s.n;
  ++kin_samples_;
}

void Run::close_block() {
  const double dt = engine_->time() - block_start_time_;
  const double V = engine_->volume();
  const double N = static_cast<double>(config_.n);
  Block b{};
  const auto& vir = block_.virial();
  const double ks = kin_samples_ ? 1.0 / static_cast<double>(kin_samples_) : 0.0;
  const auto& kf = kin_sum_.momentum_flux;
  auto P = [&](int a, int c) { return (kf[3 * a + c] * ks + (dt > 0 ? vir[3 * a + c] / dt : 0.0)) / V; };
  b.pxx = P(0, 0);
  b.pyy = P(1, 1);
  b.pzz = P(2, 2);
  b.pxy = 0.5 * (P(0, 1) + P(1, 0));
  b.T = (kf[0] + kf[4] + kf[8]) * ks / (3.0 * N);
  b.Trot = kin_sum_.spin_energy * ks / (3.0 * N);
  b.nu = dt > 0 ? 2.0 * static_cast<double>(block_.collisions()) / (N * dt) : 0.0;
  const auto fit = contact_value(rdf_block_.g(), rdf_block_.counts());
  b.gc_rdf = fit.value;
  b.gc_rdf_fine = contact_value(rdf_block_.fine_g(), rdf_block_.fine_counts(), kFineFitBins,
                                RadialDistribution::kFineWidth).value;
  contact_velocities(rdf_block_, b.T, b.speed_ratio, b.approaching);
  b.gc_rdf_quadratic = contact_value_quadratic(rdf_block_.g(), rdf_block_.counts()).value;
  blocks_.push_back(b);
  block_.reset();
  rdf_block_.reset();
  kin_sum_ = KineticSample{};
  kin_samples_ = 0;
  block_start_time_ = engine_->time();
}

bool Run::advance(std::uint64_t chunk) {
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = process_cpu_seconds();
  const std::uint64_t c0 = engine_->collisions();
  const std::uint64_t target = std::min(end_, c0 + chunk);
  const double n = static_cast<double>(config_.n);
  while (!finished() && engine_->collisions() < target) {
    std::uint64_t next = std::min(target, next_series_);
    if (averaging_)
      next = std::min({next, next_sample_, next_block_, config_.rdf ? next_rdf_ : end_});
    else
      next = std::min(next, equilibrate_end_);
    if (!engine_->run(next)) break;
    const std::uint64_t c = engine_->collisions();
    if (!averaging_ && c >= equilibrate_end_) {
      averaging_ = true;
      window_.reset();
      block_.reset();
      rdf_.reset();
      rdf_block_.reset();
      kin_sum_ = KineticSample{};
      kin_samples_ = 0;
      average_start_time_ = block_start_time_ = engine_->time();
      next_block_ = equilibrate_end_ + (end_ - equilibrate_end_) / static_cast<std::uint64_t>(config_.blocks);
      take_sample();
      next_sample_ = c + sample_every_;
      next_rdf_ = c + rdf_every_ / 2;
    }
    if (averaging_) {
      if (c >= next_sample_) {
        take_sample();
        next_sample_ += sample_every_;
      }
      if (config_.rdf && c >= next_rdf_) {
        rdf_.sample(*engine_);
        rdf_block_.sample(*engine_);
        next_rdf_ += rdf_every_;
      }
      if (c >= next_block_ && static_cast<int>(blocks_.size()) < config_.blocks) {
        close_block();
        const auto k = static_cast<std::uint64_t>(blocks_.size()) + 1;
        next_block_ = equilibrate_end_ +
                      (end_ - equilibrate_end_) * k / static_cast<std::uint64_t>(config_.blocks);
      }
    }
    if (c >= next_series_) {
      const KineticSample s = sample_kinetic(*engine_);
      series_.insert(series_.end(), {engine_->time(), static_cast<double>(c) / n, s.temperature(),
                                     s.spin_energy / (3.0 * n)});
      next_series_ += series_every_;
    }
  }
  wall_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  cpu_seconds_ += process_cpu_seconds() - cpu_start;
  collisions_this_process_ += engine_->collisions() - c0;
  return finished();
}

RunSummary Run::summary() const {
  RunSummary s;
  s.config = config_;
  s.phi = config_.phi;
  s.n = static_cast<std::int64_t>(config_.n);
  s.en = config_.en;
  s.et = config_.et;
  s.shear = config_.shear;
  s.tc = config_.tc;
  s.seed = static_cast<std::int64_t>(config_.seed);
  s.equilibrate = config_.equilibrate;
  s.average = config_.average;
  s.box = engine_->box();
  s.collisions = static_cast<std::int64_t>(engine_->collisions());
  s.events = engine_->events();
  s.time = engine_->time();
  s.wall_seconds = wall_seconds_;
  s.collisions_per_s = wall_seconds_ > 0 ? static_cast<double>(collisions_this_process_) / wall_seconds_ : 0.0;
  s.cpu_collisions_per_s = cpu_seconds_ > 0 ? static_cast<double>(collisions_this_process_) / cpu_seconds_ : 0.0;
  const double window_time = averaging_ ? engine_->time() - average_start_time_ : 0.0;
  const double window_collisions = static_cast<double>(window_.collisions()) / static_cast<double>(config_.n);
  if (config_.shear > 0.0) {
    s.strain = config_.shear * window_time;
    s.collisions_per_strain = s.strain > 0.0 ? window_collisions / s.strain : 0.0;
  }
  if (window_time > 0.0)
    s.dissipation = window_.energy_loss() / (engine_->volume() * window_time) /
                    (config_.shear > 0.0 ? config_.shear * config_.shear * config_.shear : 1.0);
  // g_c of the whole window from its collision count and mean T (SPEC formula).
  const double T_window = mean_block_temperature(blocks_);
  const double gc_window = window_time > 0.0 && T_window > 0.0
                               ? 2.0 * window_collisions / window_time /
                                     (4.0 * static_cast<double>(config_.n) / engine_->volume() * std::sqrt(M_PI * T_window))
                               : 0.0;
  const bool jammed = config_.shear > 0.0 && gc_window > kJammedContactValue;
  if (engine_->collapsed()) {
    s.status = Status::collapsed;
    s.reason = engine_->collapse_reason();
  } else if (jammed) {
    s.status = Status::collapsed;
    s.reason = "jammed: the collision rate over the averaging window gives g_c = " + schema::format_number(gc_window) + " (> " +
               schema::format_number(kJammedContactValue) + "; " + schema::format_number(s.collisions_per_strain) +
               " collisions per particle per unit strain, averaging strain " + schema::format_number(s.strain) +
               "): the gaps close and the collision rate diverges";
  } else if (engine_->collisions() >= end_) {
    s.status = Status::complete;
  } else {
    s.status = Status::running;
  }
  const double g2 = config_.shear > 0 ? config_.shear * config_.shear : 1.0;
  const double n_density = static_cast<double>(config_.n) / engine_->volume();
  auto collect = [&](auto f, std::size_t first = 0) {
    std::vector<double> v;
    for (std::size_t k = first; k < blocks_.size(); ++k) v.push_back(f(blocks_[k]));
    if (first > 0 && v.empty()) return Estimate{kNaN, kNaN};  // resumed from an older checkpoint
    return schema::block_estimate(v);
  };
  s.T = collect([&](const Block& b) { return b.T / g2; });
  s.Trot = collect([&](const Block& b) { return b.Trot / g2; });
  s.Bxx = collect([&](const Block& b) { return b.pxx / g2; });
  s.Byy = collect([&](const Block& b) { return b.pyy / g2; });
  s.Bzz = collect([&](const Block& b) { return b.pzz / g2; });
  s.Bxy = collect([&](const Block& b) { return -b.pxy / g2; });
  s.Bxx_over_Byy = collect([&](const Block& b) { return b.pyy != 0.0 ? b.pxx / b.pyy : kNaN; });
  s.mu = collect([&](const Block& b) { return b.pyy != 0.0 ? -b.pxy / b.pyy : kNaN; });
  s.pressure = collect([&](const Block& b) { return (b.pxx + b.pyy + b.pzz) / 3.0; });
  s.Z = collect([&](const Block& b) { return (b.pxx + b.pyy + b.pzz) / 3.0 / (n_density * b.T); });
  // The blocking check of the block errors of B and Z, recorded beside them.
  auto check = [&](auto f, const Estimate& reported, Estimate& plateau, bool& understated) {
    std::vector<double> v;
    for (const auto& b : blocks_) v.push_back(f(b));
    const schema::ErrorCheck c = schema::check_error(v, reported.error);
    plateau = c.plateau;
    understated = c.understated;
  };
  check([&](const Block& b) { return b.pxx / g2; }, s.Bxx, s.Bxx_err_plateau, s.Bxx_err_understated);
  check([&](const Block& b) { return b.pyy / g2; }, s.Byy, s.Byy_err_plateau, s.Byy_err_understated);
  check([&](const Block& b) { return b.pzz / g2; }, s.Bzz, s.Bzz_err_plateau, s.Bzz_err_understated);
  check([&](const Block& b) { return -b.pxy / g2; }, s.Bxy, s.Bxy_err_plateau, s.Bxy_err_understated);
  check([&](const Block& b) { return (b.pxx + b.pyy + b.pzz) / 3.0 / (n_density * b.T); }, s.Z, s.Z_err_plateau,
        s.Z_err_understated);
  s.collision_rate = collect([&](const Block& b) { return b.nu; });
  s.gc_collision = collect([&](const Block& b) { return b.nu / (4.0 * n_density * std::sqrt(M_PI * b.T)); });
  const auto fit = contact_value(rdf_.g(), rdf_.counts());
  const auto gc_blocks = collect([&](const Block& b) { return b.gc_rdf; });
  s.gc_rdf = {fit.value, std::max(fit.error, gc_blocks.error)};
  s.gc_rdf_decay_length = fit.decay_length;
  const auto fine = contact_value(rdf_.fine_g(), rdf_.fine_counts(), kFineFitBins, RadialDistribution::kFineWidth);
  const auto fine_blocks = collect([&](const Block& b) { return b.gc_rdf_fine; });
  s.gc_rdf_fine = {fine.value, std::max(fine.error, fine_blocks.error)};
  const auto quad = contact_value_quadratic(rdf_.g(), rdf_.counts());
  const auto quad_blocks = collect([&](const Block& b) { return b.gc_rdf_quadratic; }, first_quadratic_block_);
  s.gc_rdf_quadratic = {quad.value, std::isnan(quad_blocks.error) ? quad.error : std::max(quad.error, quad_blocks.error)};
  s.contact_speed_ratio = collect([&](const Block& b) { return b.speed_ratio; }, first_velocity_block_);
  s.contact_approaching = collect([&](const Block& b) { return b.approaching; }, first_velocity_block_);
  s.gc_flux = collect([&](const Block& b) {
    return b.speed_ratio > 0 ? b.nu / (4.0 * n_density * std::sqrt(M_PI * b.T)) / b.speed_ratio : 0.0;
  }, first_velocity_block_);
  // Steady shear balances the shear work B_xy with the dissipation (both per
  // gammadot^3; equal within 0.1-6 % in every steady run of docs/accuracy.md
  // "ED: the extremes"). Where the collisions dissipate far less, nothing
  // holds T: it grows without bound (elastic e_n = 1 with e_t = +-1), and the
  // averages describe no state.
  if (s.status == Status::complete && config_.shear > 0.0 && std::isfinite(s.Bxy.mean) && s.Bxy.mean > 0.0 &&
      s.dissipation < kSteadyDissipationFraction * s.Bxy.mean) {
    const double T_first = blocks_.empty() ? kNaN : blocks_.front().T / g2;
    const double T_last = blocks_.empty() ? kNaN : blocks_.back().T / g2;
    s.status = Status::no_steady_state;
    s.reason = "energy balance fails: the collisions dissipate " + schema::format_number(s.dissipation) + " of the shear work B_xy = " +
               schema::format_number(s.Bxy.mean) + " (per gammadot^3; steady shear balances them); ";
    if (T_last > 1.5 * T_first)
      s.reason += "heating: T/gammadot^2 rises from " + schema::format_number(T_first) + " to " + schema::format_number(T_last) + " over the averaging window";
    else
      s.reason += "T/gammadot^2 " + schema::format_number(T_first) + " -> " + schema::format_number(T_last) + " while the collision rate gives g_c = " +
                  schema::format_number(gc_window) + ": stress bursts of a collapse in progress";
  }
  s.Q6 = window_.Q6();
  s.q6 = window_.q6();
  // Flag on Q6 (SPEC: < 0.05 for a disordered state); q6 is reported, see docs/ed.md.
  s.ordered = s.Q6 > 0.05;
  const auto rep = engine_->validate_state(1e-9, false);
  s.overlaps = static_cast<std::int64_t>(engine_->overlaps_at_contact() + rep.overlaps);
  s.max_overlap = engine_->max_overlap_at_contact();
  s.max_overlap = std::max(s.max_overlap, rep.max_overlap);
  s.tc_fraction = window_.collisions() ? static_cast<double>(window_.tc_collisions()) /
                                             static_cast<double>(window_.collisions())
                                       : 0.0;
  s.averaged_collisions_per_particle = averaging_ ? static_cast<double>(engine_->collisions() - equilibrate_end_) /
                                                        static_cast<double>(config_.n)
                                                  : 0.0;
  const auto g = rdf_.g();
  const double dr = (RadialDistribution::kRmax - RadialDistribution::kRmin) / RadialDistribution::kBins;
  for (int b = 0; b < RadialDistribution::kBins; ++b) {
    s.rdf_r.push_back(RadialDistribution::kRmin + (b + 0.5) * dr);
    s.rdf_g.push_back(g[b]);
  }
  const auto gf = rdf_.fine_g();
  for (int b = 0; b < RadialDistribution::kFineBins; ++b) {
    s.rdf_fine_r.push_back(RadialDistribution::kRmin + (b + 0.5) * RadialDistribution::kFineWidth);
    s.rdf_fine_g.push_back(gf[b]);
    const double pairs = rdf_.fine_counts()[b], in = rdf_.fine_approaching()[b];
    s.rdf_fine_approaching.push_back(window_velocities_partial_ ? kNaN : pairs > 0 ? in / pairs : 0.0);
    s.rdf_fine_approach_speed.push_back(window_velocities_partial_ ? kNaN
                                        : in > 0 ? rdf_.fine_approach_speed_sum()[b] / in : 0.0);
  }
  s.series = series_;
  s.blocks = static_cast<std::int64_t>(blocks_.size());
  // The record as written and reported: no estimate without a completed
  // block, no error without two, none of the g(r) quantities without g(r).
  const bool any = !blocks_.empty(), spread = blocks_.size() > 1;
  for (Estimate* e : {&s.T, &s.Trot, &s.Bxx, &s.Byy, &s.Bzz, &s.Bxy, &s.Bxx_over_Byy, &s.mu, &s.Z, &s.collision_rate,
                      &s.gc_collision, &s.gc_rdf, &s.gc_rdf_fine, &s.gc_rdf_quadratic, &s.gc_flux,
                      &s.contact_speed_ratio, &s.contact_approaching}) {
    if (!any) e->mean = kNaN;
    if (!spread) e->error = kNaN;
  }
  if (!config_.rdf)
    for (Estimate* e : {&s.gc_rdf, &s.gc_rdf_fine, &s.gc_rdf_quadratic, &s.gc_flux, &s.contact_speed_ratio,
                        &s.contact_approaching})
      *e = Estimate{kNaN, kNaN};
  if (!any) s.dissipation = kNaN;
  s.gc_agreement = s.gc_rdf.mean / s.gc_collision.mean - 1.0;  // NaN where either is not measured
  // The theory columns are the caller's (the engine knows no theory).
  s.gc_torquato = s.gc_over_torquato = kNaN;
  return s;
}

void Run::save(BinaryWriter& w) const {
  const auto& c = config_;
  w.put<std::uint64_t>(c.n);
  w.put(c.phi);
  w.put(c.en);
  w.put(c.et);
  w.put(c.shear);
  w.put(c.tc);
  w.put(c.seed);
  w.put(c.equilibrate);
  w.put(c.average);
  w.put<std::int32_t>(c.blocks);
  w.put(c.temperature0);
  w.put(c.aspect);
  w.put(static_cast<std::uint8_t>(c.queue));
  w.put(static_cast<std::uint8_t>(c.rdf));
  window_.save(w);
  block_.save(w);
  rdf_.save(w);
  rdf_block_.save(w);
  w.put(kin_sum_.momentum_flux);
  w.put(kin_sum_.spin_energy);
  w.put<std::uint64_t>(kin_sum_.n);
  w.put(kin_samples_);
  w.put_vector(blocks_);
  w.put_vector(series_);
  for (auto v : {sample_every_, rdf_every_, series_every_, equilibrate_end_, end_, next_block_, next_sample_,
                 next_rdf_, next_series_})
    w.put(v);
  w.put(block_start_time_);
  w.put(average_start_time_);
  w.put(static_cast<std::uint8_t>(averaging_));
  w.put<std::uint64_t>(first_velocity_block_);
  w.put<std::uint64_t>(first_quadratic_block_);
  w.put(static_cast<std::uint8_t>(window_velocities_partial_));
  engine_->save(w);
}

void Run::load(BinaryReader& r, std::uint32_t version) {
  const bool v2 = version >= 2;
  auto& c = config_;
  c.n = r.get<std::uint64_t>();
  c.phi = r.get<double>();
  c.en = r.get<double>();
  c.et = r.get<double>();
  c.shear = r.get<double>();
  c.tc = r.get<double>();
  c.seed = r.get<std::uint64_t>();
  c.equilibrate = r.get<double>();
  c.average = r.get<double>();
  c.blocks = r.get<std::int32_t>();
  c.temperature0 = r.get<double>();
  c.aspect = r.get<Vec3>();
  const auto q = r.get<std::uint8_t>();
  if (q > 1) throw CheckpointError("checkpoint names an unknown event queue");
  c.queue = static_cast<QueueKind>(q);
  c.rdf = r.get<std::uint8_t>() != 0;
  try {
    check_run_config(c);
  } catch (const InvalidInput& e) {
    throw CheckpointError(std::string("checkpoint holds invalid parameters: ") + e.what());
  }
  window_.load(r);
  block_.load(r);
  rdf_.load(r, v2);
  rdf_block_.load(r, v2);
  kin_sum_.momentum_flux = r.get<Tensor3>();
  kin_sum_.spin_energy = r.get<double>();
  kin_sum_.n = r.get<std::uint64_t>();
  kin_samples_ = r.get<std::uint64_t>();
  if (version >= 3) {
    blocks_ = r.get_vector<Block>(1000);
  } else if (v2) {
    blocks_.clear();
    for (const auto& o : r.get_vector<BlockV2>(1000))
      blocks_.push_back({o.pxx, o.pyy, o.pzz, o.pxy, o.T, o.Trot, o.nu, o.gc_rdf, o.gc_rdf_fine, o.speed_ratio,
                         o.approaching, 0.0});
  } else {
    blocks_.clear();
    for (const auto& o : r.get_vector<BlockV1>(1000))
      blocks_.push_back({o.pxx, o.pyy, o.pzz, o.pxy, o.T, o.Trot, o.nu, o.gc_rdf, o.gc_rdf_fine, 0.0, 0.0, 0.0});
  }
  series_ = r.get_vector<double>(std::uint64_t(1) << 32);
  for (auto* v : {&sample_every_, &rdf_every_, &series_every_, &equilibrate_end_, &end_, &next_block_,
                  &next_sample_, &next_rdf_, &next_series_})
    *v = r.get<std::uint64_t>();
  block_start_time_ = r.get<double>();
  average_start_time_ = r.get<double>();
  averaging_ = r.get<std::uint8_t>() != 0;
  if (version >= 4) {
    first_velocity_block_ = r.get<std::uint64_t>();
    first_quadratic_block_ = r.get<std::uint64_t>();
    window_velocities_partial_ = r.get<std::uint8_t>() != 0;
  } else {
    // Older files lack per-block values (v1: velocities and quadratic fit;
    // v2: quadratic fit) for the blocks done; a v1 block in progress has
    // velocity sums only from the resume on, so it is skipped too.
    first_quadratic_block_ = blocks_.size();
    first_velocity_block_ = version >= 2 ? 0 : blocks_.size() + 1;
    window_velocities_partial_ = version < 2 && averaging_;
  }
  engine_ = Engine::load(r);
  if (engine_->size() != c.n) throw CheckpointError("checkpoint particle count differs from its parameters");
  if (!r.at_end()) throw CheckpointError("checkpoint has trailing data");
  attach();
}

void Run::save_checkpoint(const std::string& path) const {
  BinaryWriter payload;
  save(payload);
  write_checkpoint_file(path, kCheckpointKind, payload.bytes());
}

const CheckpointKind& Run::checkpoint_kind() { return kCheckpointKind; }

std::unique_ptr<Run> Run::resume(const std::string& path) {
  std::uint32_t version = 0;
  const std::string payload = read_checkpoint_file(path, kCheckpointKind, version);
  std::unique_ptr<Run> run(new Run());
  BinaryReader r(payload);
  try {
    run->load(r, version);
  } catch (const CheckpointError& e) {
    throw CheckpointError("checkpoint '" + path + "': " + e.what());
  }
  return run;
}

}  // namespace bagnold::ed
