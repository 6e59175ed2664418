#include "bagnold/ed/measurements/measurements.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace bagnold::ed {
namespace {

// d^m/dx^m P_6(x), m = 0..6 (P_6 = (231x^6 - 315x^4 + 105x^2 - 5)/16).
std::array<double, 7> legendre6_derivatives(double x) {
  const double x2 = x * x;
  return {(((231.0 * x2 - 315.0) * x2 + 105.0) * x2 - 5.0) / 16.0,
          (((1386.0 * x2 - 1260.0) * x2 + 210.0) * x) / 16.0,
          ((6930.0 * x2 - 3780.0) * x2 + 210.0) / 16.0,
          ((27720.0 * x2 - 7560.0) * x) / 16.0,
          (83160.0 * x2 - 7560.0) / 16.0,
          166320.0 * x / 16.0,
          166320.0 / 16.0};
}

// K_m^2 = (13/4pi) (6-m)!/(6+m)!
double ylm_norm2(int m) {
  double f = 1.0;
  for (int k = 6 - m + 1; k <= 6 + m; ++k) f *= k;
  return 13.0 / (4.0 * M_PI) / f;
}

}  // namespace

void CollisionAccumulator::on_collision(const CollisionRecord& c) {
  ++collisions_;
  if (c.elastic_by_tc) ++tc_collisions_;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) virial_[3 * a + b] += c.separation[a] * c.impulse[b];
  energy_loss_ += c.energy_loss;
  // Y_6m(n) = K_m P_6^(m)(n_z) (n_x + i n_y)^m (|n| = 1; Condon–Shortley sign
  // irrelevant for |<Y_6m>|).
  const auto d = legendre6_derivatives(c.normal.z);
  const std::complex<double> e(c.normal.x, c.normal.y);
  std::complex<double> p(1.0, 0.0);
  for (int m = 0; m <= 6; ++m) {
    y6_[m] += d[m] * p;
    p *= e;
  }
  const std::complex<double> s(c.normal.x, c.normal.z);
  const double s2 = std::norm(s);
  if (std::abs(c.normal.y) < 0.25) {
    const std::complex<double> u = s / std::sqrt(s2);
    const std::complex<double> u2 = u * u;
    psi6_ += u2 * u2 * u2;
    psi6_weight_ += 1.0;
  }
}

double CollisionAccumulator::Q6() const {
  if (collisions_ == 0) return 0.0;
  const double inv = 1.0 / static_cast<double>(collisions_);
  double sum = ylm_norm2(0) * std::norm(y6_[0] * inv);
  for (int m = 1; m <= 6; ++m) sum += 2.0 * ylm_norm2(m) * std::norm(y6_[m] * inv);
  return std::sqrt(4.0 * M_PI / 13.0 * sum);
}

double CollisionAccumulator::q6() const {
  return psi6_weight_ > 0.0 ? std::abs(psi6_) / psi6_weight_ : 0.0;
}

void CollisionAccumulator::save(BinaryWriter& w) const {
  w.put(collisions_);
  w.put(tc_collisions_);
  w.put(virial_);
  w.put(energy_loss_);
  for (const auto& y : y6_) {
    w.put(y.real());
    w.put(y.imag());
  }
  w.put(psi6_.real());
  w.put(psi6_.imag());
  w.put(psi6_weight_);
}

void CollisionAccumulator::load(BinaryReader& r) {
  collisions_ = r.get<std::uint64_t>();
  tc_collisions_ = r.get<std::uint64_t>();
  virial_ = r.get<Tensor3>();
  energy_loss_ = r.get<double>();
  for (auto& y : y6_) {
    const double re = r.get<double>();
    y = {re, r.get<double>()};
  }
  const double re = r.get<double>();
  psi6_ = {re, r.get<double>()};
  psi6_weight_ = r.get<double>();
}

double KineticSample::temperature() const {
  return n ? (momentum_flux[0] + momentum_flux[4] + momentum_flux[8]) / (3.0 * static_cast<double>(n)) : 0.0;
}

KineticSample sample_kinetic(const Engine& e) {
  KineticSample s;
  s.n = e.size();
  for (std::size_t i = 0; i < e.size(); ++i) {
    const Vec3 c = e.peculiar_velocity(i);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) s.momentum_flux[3 * a + b] += c[a] * c[b];
    s.spin_energy += kMomentOfInertia * norm2(e.spin(i));
  }
  return s;
}

namespace {
constexpr double kJustCollided = 2e-9;  // in r^2: r < d (1 + 1e-9)
}  // namespace

void RadialDistribution::sample(const Engine& e) {
  const std::size_t n = e.size();
  const std::size_t stride = n <= 2048 ? 1 : n / 512;
  const double dr = (kRmax - kRmin) / kBins;
  const double rmax2 = kRmax * kRmax;
  std::size_t refs = 0;
  const std::vector<Vec3> pos = e.positions();  // bitwise the same as e.separation(i, j)
  const double offset = e.lees_edwards_offset();
  const double Ly = e.box().y, image_vx = e.config().shear * Ly;
  for (std::size_t i = 0; i < n; i += stride) {
    ++refs;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i || (stride == 1 && j < i)) continue;
      const Vec3 raw = pos[i] - pos[j];
      const Vec3 sep = e.minimum_image(raw, offset);
      const double r2 = norm2(sep);
      // Samples are taken right after a collision: its pair sits at r = d up
      // to round-off and would add one receding pair at contact per sample
      // (+30 % in the first d/1000 bin at phi = 0.25; docs/ed.md). A random
      // pair lies within 1e-9 d of contact with negligible probability.
      if (r2 >= rmax2 || r2 < kRmin * kRmin + kJustCollided) continue;
      const double r = std::sqrt(r2);
      const double weight = (stride == 1) ? 2.0 : 1.0;
      const int bin = static_cast<int>((r - kRmin) / dr);
      if (bin >= 0 && bin < kBins) counts_[bin] += weight;
      const int fine = static_cast<int>((r - kRmin) / kFineWidth);
      if (fine >= 0 && fine < kFineBins) {
        fine_counts_[fine] += weight;
        // Relative velocity of i and the image of j that dr points to: an
        // image one box up (dr.y = raw.y - L_y) moves gammadot L_y faster in x.
        Vec3 dv = e.velocity(i) - e.velocity(j);
        if (image_vx != 0.0) dv.x -= std::nearbyint((raw.y - sep.y) / Ly) * image_vx;
        const double gn = dot(sep, dv) / r;
        if (gn < 0.0) {
          fine_in_[fine] += weight;
          fine_in_speed_[fine] += weight * (-gn);
        }
      }
    }
  }
  normalisation_ += static_cast<double>(refs) * static_cast<double>(n) / e.volume();
  ++samples_;
}

namespace {
// Sums per spherical shell [kRmin + b w, kRmin + (b + 1) w) over the ideal-gas
// count in that shell (normalisation = reference particles x density, summed
// over samples); zeros before the first sample.
std::vector<double> per_shell(const std::vector<double>& sums, double width, double normalisation) {
  std::vector<double> out(sums.size(), 0.0);
  if (normalisation <= 0.0) return out;
  for (std::size_t b = 0; b < sums.size(); ++b) {
    const double lo = RadialDistribution::kRmin + static_cast<double>(b) * width, hi = lo + width;
    const double shell = 4.0 * M_PI / 3.0 * (hi * hi * hi - lo * lo * lo);
    out[b] = sums[b] / (normalisation * shell);
  }
  return out;
}
}  // namespace

std::vector<double> RadialDistribution::g() const {
  return per_shell(counts_, (kRmax - kRmin) / kBins, normalisation_);
}

std::vector<double> RadialDistribution::fine_g() const { return per_shell(fine_counts_, kFineWidth, normalisation_); }

std::vector<double> RadialDistribution::fine_inward_flux() const {
  return per_shell(fine_in_speed_, kFineWidth, normalisation_);
}

void RadialDistribution::save(BinaryWriter& w) const {
  w.put_vector(counts_);
  w.put_vector(fine_counts_);
  w.put_vector(fine_in_);
  w.put_vector(fine_in_speed_);
  w.put(normalisation_);
  w.put<std::uint64_t>(samples_);
}

void RadialDistribution::load(BinaryReader& r, bool with_flux) {
  counts_ = r.get_vector<double>(kBins);
  fine_counts_ = r.get_vector<double>(kFineBins);
  if (with_flux) {
    fine_in_ = r.get_vector<double>(kFineBins);
    fine_in_speed_ = r.get_vector<double>(kFineBins);
  } else {
    fine_in_.assign(kFineBins, 0.0);
    fine_in_speed_.assign(kFineBins, 0.0);
  }
  if (counts_.size() != static_cast<std::size_t>(kBins) || fine_counts_.size() != static_cast<std::size_t>(kFineBins) ||
      fine_in_.size() != static_cast<std::size_t>(kFineBins) || fine_in_speed_.size() != static_cast<std::size_t>(kFineBins))
    throw CheckpointError("checkpoint g(r) has the wrong bin count");
  normalisation_ = r.get<double>();
  samples_ = r.get<std::uint64_t>();
}

ContactFit contact_value(const std::vector<double>& g, const std::vector<double>& counts, int bins, double bin_width) {
  ContactFit fit;
  const int k_max = std::min<int>(bins, static_cast<int>(g.size()));
  // Weighted straight line ln(g_k) = a + s k, var(ln g_k) = 1/count_k, in
  // its closed form (the 3-parameter fit below needs a matrix).
  double sw = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  int used = 0;
  for (int k = 0; k < k_max; ++k) {
    if (g[k] <= 0.0 || counts[k] <= 0.0) continue;
    const double w = counts[k], x = k, y = std::log(g[k]);
    sw += w; sx += w * x; sy += w * y; sxx += w * x * x; sxy += w * x * y;
    ++used;
  }
  fit.bins_used = used;
  if (used < 2) return fit;
  const double det = sw * sxx - sx * sx;
  const double a = (sxx * sy - sx * sxy) / det, s = (sw * sxy - sx * sy) / det;
  const double var_a = sxx / det, var_s = sw / det, cov_as = -sx / det;
  // Bin 0 averages g_c exp(-x/lambda) over x in [0, dr): mean = g_c (1 - e^s)/(-s),
  // with s = -dr/lambda the slope per bin. Hence g_c = exp(a) * (-s)/(1 - e^s).
  auto factor = [](double slope) { return std::abs(slope) < 1e-8 ? 1.0 - 0.5 * slope : -slope / -std::expm1(slope); };
  fit.value = std::exp(a) * factor(s);
  const double h = 1e-6;
  const double dfds = (factor(s + h) - factor(s - h)) / (2 * h) * std::exp(a);
  const double dfda = fit.value;
  fit.error = std::sqrt(std::max(0.0, dfda * dfda * var_a + dfds * dfds * var_s + 2 * dfda * dfds * cov_as));
  fit.decay_length = s < 0 ? -bin_width / s : kNever;
  return fit;
}

ContactFit contact_value_quadratic(const std::vector<double>& g, const std::vector<double>& counts, int bins,
                                   double bin_width) {
  ContactFit fit;
  std::vector<int> ks;
  for (int k = 0; k < std::min<int>(bins, static_cast<int>(g.size())); ++k)
    if (g[k] > 0.0 && counts[k] > 0.0) ks.push_back(k);
  fit.bins_used = static_cast<int>(ks.size());
  if (ks.size() < 4) return fit;  // 3 parameters: at least one degree of freedom
  // Start from the exponential fit (slope per bin -bin_width/lambda).
  const ContactFit e = contact_value(g, counts, bins, bin_width);
  double c[3] = {std::log(e.value), 0.0, 0.0};
  if (e.decay_length > 0 && e.decay_length < kNever) c[1] = -bin_width / e.decay_length;
  if (!std::isfinite(c[0])) return fit;
  // Bin mean of exp(c0 + c1 u + c2 u^2) over [k, k+1] and the moments of u,
  // Simpson with 32 intervals.
  auto moments = [&](const double* cc, int k, double m[3]) {
    const int n = 32;
    m[0] = m[1] = m[2] = 0.0;
    for (int i = 0; i <= n; ++i) {
      const double u = k + static_cast<double>(i) / n;
      const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
      const double f = w * std::exp(cc[0] + cc[1] * u + cc[2] * u * u);
      m[0] += f;
      m[1] += f * u;
      m[2] += f * u * u;
    }
    for (int p = 0; p < 3; ++p) m[p] /= 3.0 * n;
  };
  // Gauss-Newton on ln(bin mean) with weights count_k; the inverse of the
  // last normal matrix is the covariance of (c0, c1, c2).
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int iter = 0; iter < 100; ++iter) {
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    for (int k : ks) {
      double m[3];
      moments(c, k, m);
      const double r = std::log(g[k]) - std::log(m[0]);
      const Eigen::Vector3d J(1.0, m[1] / m[0], m[2] / m[0]);  // d ln(mean) / d c_p
      rhs += counts[k] * r * J;
      A.noalias() += counts[k] * J * J.transpose();
    }
    const double det = A.determinant();
    if (!(std::abs(det) > 0.0) || !std::isfinite(det)) return ContactFit{0.0, 0.0, 0.0, fit.bins_used};
    cov = A.inverse();
    const Eigen::Vector3d d = cov * rhs;
    for (int p = 0; p < 3; ++p) c[p] += d(p);
    if (d.cwiseAbs().maxCoeff() < 1e-12) break;
  }
  fit.value = std::exp(c[0]);
  fit.error = fit.value * std::sqrt(std::max(0.0, cov(0, 0)));
  if (!std::isfinite(fit.value)) return ContactFit{0.0, 0.0, 0.0, fit.bins_used};
  return fit;
}


}  // namespace bagnold::ed
