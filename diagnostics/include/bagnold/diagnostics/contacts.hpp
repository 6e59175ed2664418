#pragma once
// Per-particle contact statistics: coordination number Z, its distribution
// P(Z), and the force ratio |F|_2nd / |F|_max of each particle's contact
// forces (shared/SPEC.md "Diagnostics in the bulk"), and the collision rate
// nu_c (new contacts per particle per unit time) the binary-collision
// estimate Z ~ nu_c t_c needs.
//
// The collision rate is a flux measured at one instant, because samples lie
// far apart compared with a contact and births cannot be seen between them:
// a contact of overlap delta growing at ddelta/dt > 0 was born about
// delta / (ddelta/dt) ago. Contacts with delta / (ddelta/dt) < W are "young";
// (young contacts per particle) / W estimates the birth rate per particle.
// For a binary linear spring-dashpot collision each contact is young for
// t_y = theory::young_contact_time (the linearised age misses the curvature
// of delta(t)), so the estimate is nu_c t_y / W: at W = t_c/10 (the default
// window, kYoungWindowPerContactTime) 0.969 nu_c for e_n = 1 and 0.959 nu_c
// for e_n = 0.9, whatever the impact speeds.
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

// W / t_c of compute bagnold/coord's default young-contact window.
constexpr double kYoungWindowPerContactTime = 0.1;

// A contact younger than the window: overlap growing, overlap / overlap_rate < window.
// window <= 0 or NaN: none is.
bool is_young(const Contact& c, double window);

struct ContactTally {
  int count = 0;
  int young = 0;          // contacts is_young() for the window given to tally_contacts
  double f_max = 0.0;     // largest contact-force magnitude
  double f_second = 0.0;  // second largest (0 with fewer than two contacts)
  void add(double f);
  void merge(const ContactTally& other);
  // |F|_2nd / |F|_max; 0 with fewer than two contacts (or all forces zero).
  double ratio() const;
};

// tallies must have at least max(i, j) + 1 entries; entries are accumulated,
// not reset. young_window: the window of is_young() (0: no contact is young).
void tally_contacts(const std::vector<Contact>& contacts, std::vector<ContactTally>& tallies,
                    double young_window = 0.0);

struct CoordinationSums {
  double particles = 0.0;         // selected particles in range
  double contacts = 0.0;          // sum of their Z
  double young = 0.0;             // sum of their young contacts
  std::vector<double> histogram;  // histogram[z] = particles with Z = z (last bin: Z >= size-1)
  explicit CoordinationSums(std::size_t max_z = 12) : histogram(max_z + 1, 0.0) {}
  void add(int z, int young_contacts = 0);
  void merge(const CoordinationSums& other);
  double mean() const;                     // NaN without particles
  // Young contacts per particle / window: the collision rate; NaN without
  // particles or without a window (window <= 0 or NaN).
  double collision_rate(double window) const;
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
constexpr int kTallyValues = 4;
int pack_tallies(const std::vector<ContactTally>& tallies, int first, int n, double* buf);
void unpack_tallies(std::vector<ContactTally>& tallies, int n, const int* list, const double* buf);

// The sums as one flat buffer to add up across processes, and back.
std::vector<double> to_buffer(const CoordinationSums& s);
CoordinationSums coordination_from_buffer(const std::vector<double>& buf);
std::vector<double> to_buffer(const ForceRatioSums& s);
ForceRatioSums force_ratio_from_buffer(const std::vector<double>& buf);

// The global vectors of compute bagnold/coord (mean Z, particles, P(0..zmax),
// young contacts per particle, collision rate) and compute bagnold/forceratio
// (mean ratio, mean over Z >= 2, particles, particles with Z >= 2); an empty
// selection gives 0, not NaN, so thermo output stays readable. Without a
// young window (young_window <= 0 or NaN) the last two are NaN: not measured.
std::vector<double> coordination_vector(const CoordinationSums& global, double young_window);
std::vector<double> force_ratio_vector(const ForceRatioSums& global);

// Layout of coordination_vector: kCoordinationHead values before P(0..zmax),
// kCoordinationTail after it (young contacts per particle, collision rate).
constexpr int kCoordinationHead = 2;
constexpr int kCoordinationTail = 2;
constexpr int coordination_vector_size(int max_z) { return kCoordinationHead + max_z + 1 + kCoordinationTail; }

}  // namespace bagnold::diagnostics
