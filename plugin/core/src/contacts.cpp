#include "bagnold/diagnostics/contacts.hpp"

#include <cmath>
#include <limits>

namespace bagnold::diagnostics {

double norm(const Vec3& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

void ContactTally::add(double f) {
  ++count;
  if (f > f_max) {
    f_second = f_max;
    f_max = f;
  } else if (f > f_second) {
    f_second = f;
  }
}

void ContactTally::merge(const ContactTally& o) {
  count += o.count;
  // The two largest of {f_max, f_second, o.f_max, o.f_second}.
  if (o.f_max > f_max) {
    f_second = std::fmax(f_max, o.f_second);
    f_max = o.f_max;
  } else {
    f_second = std::fmax(f_second, o.f_max);
  }
}

double ContactTally::ratio() const {
  if (count < 2 || f_max <= 0.0) return 0.0;
  return f_second / f_max;
}

void tally_contacts(const std::vector<Contact>& contacts, std::vector<ContactTally>& tallies) {
  for (const auto& c : contacts) {
    const double f = norm(c.force);
    if (c.tally_i) tallies[c.i].add(f);
    if (c.tally_j) tallies[c.j].add(f);
  }
}

void CoordinationSums::add(int z) {
  particles += 1.0;
  contacts += z;
  const std::size_t bin = std::min<std::size_t>(static_cast<std::size_t>(z), histogram.size() - 1);
  histogram[bin] += 1.0;
}

void CoordinationSums::merge(const CoordinationSums& o) {
  particles += o.particles;
  contacts += o.contacts;
  for (std::size_t k = 0; k < histogram.size() && k < o.histogram.size(); ++k) histogram[k] += o.histogram[k];
}

double CoordinationSums::mean() const {
  return particles > 0 ? contacts / particles : std::numeric_limits<double>::quiet_NaN();
}

std::vector<double> CoordinationSums::distribution() const {
  std::vector<double> p(histogram.size(), 0.0);
  if (particles > 0)
    for (std::size_t k = 0; k < p.size(); ++k) p[k] = histogram[k] / particles;
  return p;
}

void ForceRatioSums::add(const ContactTally& t) {
  particles += 1.0;
  const double r = t.ratio();
  sum_ratio += r;
  if (t.count >= 2) {
    multi += 1.0;
    sum_ratio_multi += r;
  }
}

void ForceRatioSums::merge(const ForceRatioSums& o) {
  particles += o.particles;
  sum_ratio += o.sum_ratio;
  multi += o.multi;
  sum_ratio_multi += o.sum_ratio_multi;
}

double ForceRatioSums::mean() const {
  return particles > 0 ? sum_ratio / particles : std::numeric_limits<double>::quiet_NaN();
}
double ForceRatioSums::mean_multi() const {
  return multi > 0 ? sum_ratio_multi / multi : std::numeric_limits<double>::quiet_NaN();
}

CoordinationSums coordination(const std::vector<Particle>& particles, const std::vector<ContactTally>& tallies,
                              const YRange& range, std::size_t max_z) {
  CoordinationSums sums(max_z);
  for (std::size_t k = 0; k < particles.size(); ++k)
    if (particles[k].selected && range.contains(particles[k].x[1])) sums.add(tallies[k].count);
  return sums;
}

ForceRatioSums force_ratio(const std::vector<Particle>& particles, const std::vector<ContactTally>& tallies,
                           const YRange& range) {
  ForceRatioSums sums;
  for (std::size_t k = 0; k < particles.size(); ++k)
    if (particles[k].selected && range.contains(particles[k].x[1])) sums.add(tallies[k]);
  return sums;
}

}  // namespace bagnold::diagnostics
