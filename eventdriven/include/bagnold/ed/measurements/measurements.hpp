#pragma once
// Measurements: a collision observer (collisional stress, collision count,
// dissipation, collision-normal order parameters) and samplers of the current
// state (kinetic stress and temperatures, g(r)). Units: d = m = 1.
#include <array>
#include <complex>
#include <cstdint>
#include <vector>

#include "bagnold/ed/binary_io.hpp"
#include "bagnold/ed/engine.hpp"
#include "bagnold/ed/measurements/observer.hpp"

namespace bagnold::ed {

using Tensor3 = std::array<double, 9>;  // row-major a_xx, a_xy, ..., a_zz

// Sums over collisions since the last reset().
class CollisionAccumulator final : public CollisionObserver {
 public:
  void on_collision(const CollisionRecord& c) override;
  void reset() { *this = CollisionAccumulator(); }

  std::uint64_t collisions() const { return collisions_; }
  std::uint64_t tc_collisions() const { return tc_collisions_; }
  const Tensor3& virial() const { return virial_; }  // sum of r_ij (x) J_ij
  double energy_loss() const { return energy_loss_; }
  // Steinhardt Q_6 of the collision normals: sqrt(4 pi/13 sum_m |<Y_6m(n)>|^2);
  // 0 for isotropic normals (plus a sampling floor ~ 1/sqrt(collisions)).
  double Q6() const;
  // In-plane bond order of the layers sheared spheres order into (normal to
  // the gradient y): |<exp(6 i phi_xz)>| over collisions whose normal lies
  // within the layer (|n_y| < 0.25), phi_xz the angle of (n_x, n_z).
  double q6() const;

  void save(BinaryWriter& w) const;
  void load(BinaryReader& r);

 private:
  std::uint64_t collisions_ = 0, tc_collisions_ = 0;
  Tensor3 virial_{};
  double energy_loss_ = 0.0;
  std::array<std::complex<double>, 7> y6_{};  // sums of Y_6m, m = 0..6 (without K_m)
  std::complex<double> psi6_{};
  double psi6_weight_ = 0.0;
};

struct KineticSample {
  Tensor3 momentum_flux{};  // sum over particles of c (x) c, c = v - u(y)
  double spin_energy = 0.0;  // sum of I |w|^2
  double temperature() const;  // per component, needs n
  std::size_t n = 0;
};
KineticSample sample_kinetic(const Engine& e);

// Radial distribution g(r) in 60 bins on d < r < 3d (shared/SPEC.md), averaged
// over samples of the current state.
class RadialDistribution {
 public:
  static constexpr int kBins = 60;
  static constexpr double kRmin = 1.0, kRmax = 3.0;
  // A second, fine histogram next to contact (50 bins of d/1000 on
  // d < r < 1.05 d): in dense sheared states the contact peak is narrower
  // than one of the 60 bins (docs/ed.md), which the coarse fit cannot see.
  static constexpr int kFineBins = 50;
  static constexpr double kFineWidth = 0.001;
  // Uses all pairs for n <= 2048, else 512 reference particles (fixed stride).
  void sample(const Engine& e);
  void reset() { *this = RadialDistribution(); }
  std::vector<double> g() const;
  std::vector<double> fine_g() const;
  std::size_t samples() const { return samples_; }
  const std::vector<double>& counts() const { return counts_; }
  const std::vector<double>& fine_counts() const { return fine_counts_; }
  // Per fine bin, over the same pairs: how many approach (g_n = r.(v_i - v_j)/r
  // < 0, the Lees–Edwards image velocity included) and the sum of their |g_n|.
  // The mean inward normal speed of near-contact pairs, compared with the
  // Maxwellian, uncorrelated one the collision-rate formula assumes
  // (docs/ed.md "Two contact values").
  const std::vector<double>& fine_approaching() const { return fine_in_; }
  const std::vector<double>& fine_approach_speed_sum() const { return fine_in_speed_; }
  // Sum over the fine bin of weight * max(0, -g_n) / (normalisation * shell
  // volume): g(r) times the mean inward speed, whose value at contact times
  // 4 pi n is the collision rate (flux of pairs through r = d).
  std::vector<double> fine_inward_flux() const;

  void save(BinaryWriter& w) const;
  // with_flux = false reads checkpoints of format version 1 (no velocity sums).
  void load(BinaryReader& r, bool with_flux = true);

 private:
  std::vector<double> counts_ = std::vector<double>(kBins, 0.0);
  std::vector<double> fine_counts_ = std::vector<double>(kFineBins, 0.0);
  std::vector<double> fine_in_ = std::vector<double>(kFineBins, 0.0);
  std::vector<double> fine_in_speed_ = std::vector<double>(kFineBins, 0.0);
  double normalisation_ = 0.0;  // sum over samples of (reference particles) * n
  std::size_t samples_ = 0;
};

// Contact value of g(r) from its first bins. g falls steeply from contact in
// dense sheared states, so the first bins are fitted by an exponential
// g(r) = g_c exp(-(r - 1)/lambda) integrated over each bin (exact for that
// form; a straight line through the bins underestimates a steep decay).
// Weighted least squares on ln(bin value) with Poisson weights; `error` is the
// fit's standard error.
struct ContactFit {
  double value = 0.0, error = 0.0, decay_length = 0.0;
  int bins_used = 0;
};
ContactFit contact_value(const std::vector<double>& g, const std::vector<double>& counts, int bins = 4,
                         double bin_width = (RadialDistribution::kRmax - RadialDistribution::kRmin) /
                                            RadialDistribution::kBins);

// The same bins fitted with ln g(r) = c0 + c1 u + c2 u^2 (u = (r - 1)/bin
// width), each bin's mean of that form matched (Gauss–Newton, Poisson
// weights), g_c = exp(c0) with its fit error. A local polynomial fit as the
// SPEC allows; unlike the exponential it follows the curvature of ln g next
// to contact in dense near-equilibrium states (docs/ed.md "Two contact
// values"). `decay_length` is left 0.
ContactFit contact_value_quadratic(const std::vector<double>& g, const std::vector<double>& counts, int bins = 5,
                                   double bin_width = (RadialDistribution::kRmax - RadialDistribution::kRmin) /
                                                      RadialDistribution::kBins);


}  // namespace bagnold::ed
