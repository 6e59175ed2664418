#pragma once
// Initial states: a random packing without overlaps at a given phi (up to
// 0.62) and Maxwellian velocities (optionally on the linear shear profile).
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include "bagnold/ed/engine.hpp"

namespace bagnold::ed {

// Box sides for n spheres of diameter 1 at volume fraction phi with the side
// ratios L_y/L_x = aspect.y, L_z/L_x = aspect.z (aspect.x is ignored).
Vec3 box_for(std::size_t n, double phi, const Vec3& aspect = {1, 1, 1});

// Checks 0 < phi <= 0.62 (the highest fraction the packing reaches reliably).
void check_phi(double phi);
// Checks a packing's size 2 <= n <= 2^31, its phi and its side ratios
// (each in (0.1, 10)); throws InvalidInput naming the bad value and range.
void check_packing(std::size_t n, double phi, const Vec3& aspect);

// Reproducible random numbers: std::mt19937_64 is specified bit for bit, and
// the conversions below are ours (std:: distributions differ between
// standard libraries).
class Random {
 public:
  explicit Random(std::uint64_t seed) : gen_(seed) {}
  double uniform() { return static_cast<double>(gen_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double normal();
  std::mt19937_64& generator() { return gen_; }

 private:
  std::mt19937_64 gen_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

// Random positions at the target density, then overlap removal while the
// diameter grows from a dilute value to 1 (+ a small margin): each stage
// pushes overlapping pairs apart (Gauss–Seidel) until none is left. The
// result has every pair at distance >= 1. Throws InvalidInput if phi is out
// of range, or std::runtime_error if the packing does not converge.
std::vector<Vec3> random_packing(std::size_t n, const Vec3& box, Random& rng);

// The start of a run: the box of n spheres at phi with these side ratios
// (box_for) and a random packing in it drawn from rng.
struct Packing {
  Vec3 box;
  std::vector<Vec3> positions;
};
Packing packing_for(std::size_t n, double phi, const Vec3& aspect, Random& rng);

// Maxwellian velocities at temperature T (per component, m = 1) and spins at
// the same rotational temperature (I w^2 = T per component), zero total
// peculiar momentum, plus u_x = shear (y - L_y/2).
std::vector<ParticleState> thermal_state(const std::vector<Vec3>& positions, const Vec3& box,
                                         double temperature, double shear, Random& rng);

}  // namespace bagnold::ed
