#pragma once
// Homogeneous cooling of an unsheared periodic box (shared/SPEC.md,
// "Validation targets"): an elastic smooth equilibration prepares the
// equilibrium structure, then the collisions turn inelastic and the
// translational temperature decays. Haff's law T(t) = T0/(1 + t/t0)^2 is
// dT/dt = -zeta T^{3/2} with constant zeta; the run measures zeta and the
// collision-rate g_c over the cooling, and gives the Enskog prediction per
// unit g_c, so the caller can compare with any g_c model (docs/ed.md,
// "Homogeneous cooling").
//
// Units: d = m = 1, the equilibration temperature T0 = 1; times in
// 1/sqrt(T0). Lengths of the stages are in collisions per particle (total
// collisions / N, as in run.hpp).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "bagnold/ed/engine.hpp"
#include "bagnold/ed/measurements/measurements.hpp"
#include "bagnold/ed/run.hpp"

namespace bagnold::ed {

struct CoolingConfig {
  std::size_t n = 500;
  double phi = 0.40;
  double en = 0.9, et = -1.0;
  std::uint64_t seed = 1;
  double equilibrate = 100;  // elastic smooth collisions per particle before the cooling
  // Cooling collisions per particle. A cooling box develops shear and density
  // modes (clustering) after a number of collisions that grows with 1/(1-e_n^2)
  // and shrinks with the box size: ten at e_n = 0.9, N = 500 is far before that
  // (docs/ed.md measures the first and second halves of the window against each other).
  double cool = 10;
  int segments = 10;  // for the error bars
  Vec3 aspect{1, 1, 1};
  QueueKind queue = QueueKind::tournament_tree;
};

// The longest cooling accepted, in collisions per particle: far beyond it a
// small box clusters and T underflows towards 0 (T/T0 ~ exp(-2 (1-e_n^2) c/3)
// after c collisions per particle).
constexpr double kMaxCoolingCollisions = 200;

// Throws InvalidInput naming the bad value and its range.
void check_cooling_config(const CoolingConfig& c);

// The energy-conserving collision rules: e_n = 1 with e_t = -1 (smooth) or +1
// (perfectly rough). Every other rule cools an unsheared box.
bool conserves_energy(double en, double et);

struct CoolingSummary {
  Status status = Status::running;  // complete or collapsed
  std::string reason;
  CoolingConfig config;
  Vec3 box;
  std::uint64_t collisions = 0;  // the cooling stage only
  double time = 0.0;             // duration of the cooling
  double collisions_per_s = 0.0, cpu_collisions_per_s = 0.0;  // whole run (both stages)
  double T0 = 0.0, Trot0 = 0.0, T_end = 0.0, Trot_end = 0.0;
  // -dT/dt / T^{3/2} over the window (the Haff rate; t0 = 2/(zeta sqrt(T0))),
  // with the error of a duration-weighted mean of the segments' rates.
  Estimate zeta;
  double t0 = 0.0;
  // Largest |T/T_Haff - 1| over the time series for the fitted zeta.
  double haff_max_deviation = 0.0;
  // The two halves of the window: a clustering box cools more slowly late.
  Estimate zeta_first_half, zeta_second_half;
  bool homogeneous = true;  // the halves agree within 3 combined errors
  // g_c from the collision rate over the window: 2 C/N = 4 n g_c sqrt(pi) int sqrt(T) dt.
  Estimate gc_collision;
  // Enskog (smooth) / Huthmann-Zippelius (rough) with molecular chaos:
  // dT/dt = -(16/3) sqrt(pi) n g_c (A - B T_rot/T) T^{3/2}, with A, B of
  // docs/ed.md and the measured T_rot/T of each segment; zeta = this x g_c.
  double zeta_enskog_per_gc = 0.0;
  Estimate Trot_over_T_end;  // over the second half of the window
  std::uint64_t overlaps = 0;
  double max_overlap = 0.0;
  int segments_done = 0;
  // One row per tenth of a collision per particle: time, collisions per
  // particle (of the cooling), T, Trot.
  std::vector<double> series;
  // One row per segment: t_start, t_end, T_start, T_end, collisions, zeta, g_c.
  std::vector<double> segment_table;
};

class CoolingRun {
 public:
  explicit CoolingRun(const CoolingConfig& config);
  ~CoolingRun();
  bool advance(std::uint64_t chunk);  // true when finished
  bool finished() const;
  double progress() const;
  std::uint64_t total_collisions() const { return end_; }  // both stages
  std::uint64_t collisions() const;                       // both stages, so far
  CoolingSummary summary() const;
  const CoolingConfig& config() const { return config_; }

 private:
  // Integrals by the trapezoid rule over the samples (T changes by ~1 % between
  // them at e_n = 0.9): int T_rot/T dt and int sqrt(T) dt.
  struct Segment {
    double t0 = 0, t1 = 0, T0 = 0, T1 = 0, ratio_integral = 0, sqrtT_integral = 0;
    std::uint64_t c0 = 0, c1 = 0;
  };
  void start_cooling();
  void sample();

  CoolingConfig config_;
  std::unique_ptr<Engine> elastic_, cooling_;
  std::uint64_t equilibrate_end_ = 0, end_ = 0, sample_every_ = 1, next_sample_ = 0, next_segment_ = 0;
  std::vector<double> series_;
  std::vector<Segment> segments_;
  Segment open_{};
  double last_t_ = 0.0, last_T_ = 0.0, last_Trot_ = 0.0;
  double wall_seconds_ = 0.0, cpu_seconds_ = 0.0;
};

}  // namespace bagnold::ed
