#pragma once
// Homogeneous simple shear of soft spheres in a Lees-Edwards box (fix
// bagnold/shear, shared/SPEC.md "DE homogeneous shear"), engine-independent:
// the moments one step contributes, the stress they give, contact lifetimes,
// and the record of a run with its transient and block errors.
//
// Under LAMMPS' `fix deform ... remap v` the whole streaming profile drifts in
// x (the x momentum is not held), so the kinetic stress is taken about the
// profile measured in the same sample: u_x(y) = a + b y fitted by mass-weighted
// least squares, and the mean v_y and v_z removed. The fit takes 2 degrees of
// freedom from the x components and 1 from y and z; for N particles the sums
// about the fit are scaled by N/(N-2) (xx, xy, xz) and N/(N-1) (yy, zz, yz),
// the residual counts of those regressions, so that T of N = 500 is not 0.3 %
// low. The collisional stress is the contact virial of every sampled step
// (Nevery = 1 by default): a stiff contact lasts t_c, and snapshots taken far
// apart would give an error growing as k_n^(1/4).
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "bagnold/diagnostics/particles.hpp"
#include "bagnold/diagnostics/statistics.hpp"

namespace bagnold::diagnostics {

// What one process adds to a sample, to be summed over processes
// (data() is contiguous for MPI_Allreduce).
struct ShearSums {
  static constexpr std::size_t kSize = 22;
  std::array<double, kSize> v{};
  // layout
  static constexpr std::size_t n = 0, mass = 1, my = 2, myy = 3, mv = 4, mvy = 7, mvv = 10, virial = 16;
  double* data() { return v.data(); }
  const double* data() const { return v.data(); }
};

// Selected owned particles (the first nlocal) and the contacts with their
// tallies (half of r_ij (x) F_ij at each tallied end, as fix bagnold/slab).
ShearSums sample_shear(const std::vector<Particle>& particles, std::size_t nlocal,
                       const std::vector<Contact>& contacts);

// One sample's stress (compression positive, LAMMPS order xx yy zz xy xz yz)
// in a box of this volume, and the fitted profile.
struct ShearSample {
  Sym6 kinetic{};      // sum m c c / V about the fitted profile, dof-corrected
  Sym6 contact{};      // contact virial / V
  double T = 0;        // trace of the kinetic tensor / (3 n), per unit mass
  double drift = 0;    // mean u_x of the particles (the nominal profile, centred on the box, has 0)
  double slope = 0;    // b: the measured shear rate
  double particles = 0;
};
ShearSample reduce_shear(const ShearSums& s, double volume);

// Contact lifetimes from the set of touching pairs at consecutive samples:
// a pair that appears is born at that sample, one that has gone ended at it;
// lifetime = (end - birth) steps (resolution: the sampling interval).
// Contacts that were there at the first sample have no known birth and are
// not counted.
class LifetimeTracker {
 public:
  // keys: every touching pair once (lo tag << 32 | hi tag), any order, duplicates allowed.
  void update(std::vector<std::uint64_t> keys, long long step);
  const std::vector<long long>& lifetimes() const { return lifetimes_; }  // in steps
  std::size_t births() const { return births_; }
  void clear_lifetimes() { lifetimes_.clear(); }

 private:
  std::vector<std::uint64_t> current_;
  std::unordered_map<std::uint64_t, long long> born_;
  std::vector<long long> lifetimes_;
  std::size_t births_ = 0;
  bool first_ = true;
};

std::uint64_t pair_key(long long tag_a, long long tag_b);

// Arguments of fix bagnold/shear:
//   Nevery gammadot G [block N] [coord c-ID] [lifetimes yes|no] [file path.json]
struct ShearFixArgs {
  int nevery = 1;
  double gammadot = 1.0;
  int block = 1000;
  std::string coord_id;
  bool lifetimes = true;
  std::string file;
};
ShearFixArgs parse_shear_fix_args(const std::string& style, const std::vector<std::string>& args);

// The transient: the blocks cut by MSER (White, Simulation 69, 323, 1997:
// the cut in the first half that minimises the squared standard error of the
// remaining mean), the later of the cuts of P_yy and P_xy; the run is steady
// when neither has a trend beyond 3 of its standard errors in the blocks
// kept (diagnostics::trend, AR(1)-inflated). A trend test alone cannot find
// the cut: a relaxation at the start looks to it like correlated noise, whose
// inflated error hides the slope. 3 standard errors, not 2: two quantities
// tested at 2 would call ~10 % of stationary runs unsteady. At least
// kMinSteadyBlocks blocks remain.
struct TransientCut {
  std::size_t first_block = 0;
  bool steady = false;
};
constexpr std::size_t kMinSteadyBlocks = 8;
TransientCut find_transient(const std::vector<double>& pyy_blocks, const std::vector<double>& pxy_blocks);

// Everything fix bagnold/shear keeps: block series of the stress components,
// T, the measured rate and drift, Z and the collision rate (from a compute
// bagnold/coord), and the contact lifetimes; the JSON summary of a run.
class ShearRecorder {
 public:
  static constexpr int kVector = 8;  // global vector: B_xx B_yy B_zz B_xy mu T gammadot_measured samples
  explicit ShearRecorder(const ShearFixArgs& args);
  const ShearFixArgs& args() const { return args_; }
  void add(const ShearSample& s, long long step);
  // compute bagnold/coord's global vector (coordination_vector layout) at the same step.
  void add_coordination(const double* coord_vector, int size_vector);
  void add_lifetimes(const std::vector<long long>& lifetimes_steps, std::size_t births);
  // New contacts per particle per unit time over the last sampling interval,
  // counted by the lifetime tracker (each contact is new for both its
  // particles): an exact count where the coord compute's young-contact rate
  // is an estimate with a bias of a few per cent.
  void add_birth_rate(double rate);
  double vector(int i) const;
  // The run's summary; dt the time step, tc the contact time (0: unknown).
  std::string json(double dt, double tc) const;

 private:
  ShearFixArgs args_;
  std::array<BlockSeries, 6> p_;   // total stress
  std::array<BlockSeries, 6> pk_;  // kinetic part
  BlockSeries t_, slope_, drift_, z_, rate_, birth_rate_;
  std::vector<long long> lifetimes_;
  std::size_t births_ = 0;
  long long first_step_ = -1, last_step_ = -1;
  double particles_ = 0;
  std::array<double, 6> running_{};
  long long running_n_ = 0;
  double running_t_ = 0, running_slope_ = 0;
};

}  // namespace bagnold::diagnostics
