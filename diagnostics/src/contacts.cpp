#include "bagnold/diagnostics/contacts.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bagnold::diagnostics {

double norm(const Vec3& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

bool is_young(const Contact& c, double window) {
  // Without a division: overlap / overlap_rate < window with overlap_rate > 0.
  return c.overlap_rate > 0.0 && c.overlap < window * c.overlap_rate;
}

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
  young += o.young;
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

void tally_contacts(const std::vector<Contact>& contacts, std::vector<ContactTally>& tallies,
                    double young_window) {
  for (const auto& c : contacts) {
    const double f = norm(c.force);
    const int young = is_young(c, young_window) ? 1 : 0;
    if (c.tally_i) {
      tallies[c.i].add(f);
      tallies[c.i].young += young;
    }
    if (c.tally_j) {
      tallies[c.j].add(f);
      tallies[c.j].young += young;
    }
  }
}

void CoordinationSums::add(int z, int young_contacts) {
  particles += 1.0;
  contacts += z;
  young += young_contacts;
  const std::size_t bin = std::min<std::size_t>(static_cast<std::size_t>(z), histogram.size() - 1);
  histogram[bin] += 1.0;
}

void CoordinationSums::merge(const CoordinationSums& o) {
  particles += o.particles;
  contacts += o.contacts;
  young += o.young;
  for (std::size_t k = 0; k < histogram.size() && k < o.histogram.size(); ++k) histogram[k] += o.histogram[k];
}

double CoordinationSums::mean() const {
  return particles > 0 ? contacts / particles : std::numeric_limits<double>::quiet_NaN();
}

double CoordinationSums::collision_rate(double window) const {
  if (!(particles > 0 && window > 0)) return std::numeric_limits<double>::quiet_NaN();
  return young / particles / window;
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
    if (particles[k].selected && range.contains(particles[k].x[1])) sums.add(tallies[k].count, tallies[k].young);
  return sums;
}

ForceRatioSums force_ratio(const std::vector<Particle>& particles, const std::vector<ContactTally>& tallies,
                           const YRange& range) {
  ForceRatioSums sums;
  for (std::size_t k = 0; k < particles.size(); ++k)
    if (particles[k].selected && range.contains(particles[k].x[1])) sums.add(tallies[k]);
  return sums;
}

int pack_tallies(const std::vector<ContactTally>& tallies, int first, int n, double* buf) {
  int m = 0;
  for (int i = first; i < first + n; ++i) {
    const ContactTally& t = tallies[static_cast<std::size_t>(i)];
    buf[m++] = t.count;
    buf[m++] = t.young;
    buf[m++] = t.f_max;
    buf[m++] = t.f_second;
  }
  return m;
}

void unpack_tallies(std::vector<ContactTally>& tallies, int n, const int* list, const double* buf) {
  for (int k = 0; k < n; ++k) {
    ContactTally t;
    t.count = static_cast<int>(buf[kTallyValues * k]);
    t.young = static_cast<int>(buf[kTallyValues * k + 1]);
    t.f_max = buf[kTallyValues * k + 2];
    t.f_second = buf[kTallyValues * k + 3];
    tallies[static_cast<std::size_t>(list[k])].merge(t);
  }
}

std::vector<double> to_buffer(const CoordinationSums& s) {
  std::vector<double> buf = {s.particles, s.contacts, s.young};
  buf.insert(buf.end(), s.histogram.begin(), s.histogram.end());
  return buf;
}

CoordinationSums coordination_from_buffer(const std::vector<double>& buf) {
  CoordinationSums s(buf.size() - 4);
  s.particles = buf[0];
  s.contacts = buf[1];
  s.young = buf[2];
  std::copy(buf.begin() + 3, buf.end(), s.histogram.begin());
  return s;
}

std::vector<double> to_buffer(const ForceRatioSums& s) {
  return {s.particles, s.sum_ratio, s.multi, s.sum_ratio_multi};
}

ForceRatioSums force_ratio_from_buffer(const std::vector<double>& buf) {
  ForceRatioSums s;
  s.particles = buf[0];
  s.sum_ratio = buf[1];
  s.multi = buf[2];
  s.sum_ratio_multi = buf[3];
  return s;
}

std::vector<double> coordination_vector(const CoordinationSums& global, double young_window) {
  std::vector<double> v = {global.particles > 0 ? global.mean() : 0.0, global.particles};
  const auto p = global.distribution();
  v.insert(v.end(), p.begin(), p.end());
  if (young_window > 0) {
    const bool any = global.particles > 0;
    v.push_back(any ? global.young / global.particles : 0.0);
    v.push_back(any ? global.collision_rate(young_window) : 0.0);
  } else {
    v.insert(v.end(), kCoordinationTail, std::numeric_limits<double>::quiet_NaN());
  }
  return v;
}

std::vector<double> force_ratio_vector(const ForceRatioSums& global) {
  return {global.particles > 0 ? global.mean() : 0.0, global.multi > 0 ? global.mean_multi() : 0.0,
          global.particles, global.multi};
}

}  // namespace bagnold::diagnostics
