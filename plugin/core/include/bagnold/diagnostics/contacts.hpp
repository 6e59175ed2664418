#pragma once
// Per-particle contact statistics: coordination number Z, its distribution
// P(Z), and the force ratio |F|_2nd / |F|_max of each particle's contact
// forces (shared/SPEC.md "Diagnostics in the bulk").
//
// Two stages so that an MPI adapter can merge ghost contributions between
// them: tally_contacts() fills one ContactTally per particle (local + ghost),
// the adapter reverse-communicates ghost tallies with ContactTally::merge(),
// then coordination() / force_ratio() reduce over the owned particles; the
// Sums structs add up across processes.
#include <cstddef>
#include <vector>

#include "bagnold/diagnostics/particles.hpp"

namespace bagnold::diagnostics {

struct ContactTally {
  int count = 0;
  double f_max = 0.0;     // largest contact-force magnitude
  double f_second = 0.0;  // second largest (0 with fewer than two contacts)
  void add(double f);
  void merge(const ContactTally& other);
  // |F|_2nd / |F|_max; 0 with fewer than two contacts (or all forces zero).
  double ratio() const;
};

// tallies must have at least max(i, j) + 1 entries; entries are accumulated, not reset.
void tally_contacts(const std::vector<Contact>& contacts, std::vector<ContactTally>& tallies);

struct CoordinationSums {
  double particles = 0.0;         // selected particles in range
  double contacts = 0.0;          // sum of their Z
  std::vector<double> histogram;  // histogram[z] = particles with Z = z (last bin: Z >= size-1)
  explicit CoordinationSums(std::size_t max_z = 12) : histogram(max_z + 1, 0.0) {}
  void add(int z);
  void merge(const CoordinationSums& other);
  double mean() const;                     // NaN without particles
  std::vector<double> distribution() const;  // P(Z), sums to 1 (all 0 without particles)
};

struct ForceRatioSums {
  double particles = 0.0;     // selected particles in range
  double sum_ratio = 0.0;     // sum of ratio() (0 for Z < 2)
  double multi = 0.0;         // particles with Z >= 2
  double sum_ratio_multi = 0.0;
  void add(const ContactTally& t);
  void merge(const ForceRatioSums& other);
  double mean() const;        // over all particles (Z < 2 count as 0); NaN if none
  double mean_multi() const;  // over particles with Z >= 2; NaN if none
};

// Over the first particles.size() tallies: selected particles with y in range.
CoordinationSums coordination(const std::vector<Particle>& particles,
                              const std::vector<ContactTally>& tallies, const YRange& range,
                              std::size_t max_z = 12);
ForceRatioSums force_ratio(const std::vector<Particle>& particles,
                           const std::vector<ContactTally>& tallies, const YRange& range);

// Reverse communication of tallies (an MPI adapter's pack/unpack_reverse_comm):
// kTallyValues doubles per particle; unpacking merges into the owners' tallies.
constexpr int kTallyValues = 3;
int pack_tallies(const std::vector<ContactTally>& tallies, int first, int n, double* buf);
void unpack_tallies(std::vector<ContactTally>& tallies, int n, const int* list, const double* buf);

// The sums as one flat buffer to add up across processes, and back.
std::vector<double> to_buffer(const CoordinationSums& s);
CoordinationSums coordination_from_buffer(const std::vector<double>& buf);
std::vector<double> to_buffer(const ForceRatioSums& s);
ForceRatioSums force_ratio_from_buffer(const std::vector<double>& buf);

// The global vectors of compute bagnold/coord (mean Z, particles, P(0..zmax))
// and compute bagnold/forceratio (mean ratio, mean over Z >= 2, particles,
// particles with Z >= 2); an empty selection gives 0, not NaN, so thermo
// output stays readable.
std::vector<double> coordination_vector(const CoordinationSums& global);
std::vector<double> force_ratio_vector(const ForceRatioSums& global);

}  // namespace bagnold::diagnostics
