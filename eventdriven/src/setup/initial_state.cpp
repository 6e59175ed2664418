#include "bagnold/ed/initial_state.hpp"

#include "bagnold/schema/format.hpp"

#include <algorithm>
#include <utility>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "bagnold/ed/error.hpp"

namespace bagnold::ed {

Vec3 box_for(std::size_t n, double phi, const Vec3& aspect) {
  const double volume = static_cast<double>(n) * M_PI / (6.0 * phi);
  const double lx = std::cbrt(volume / (aspect.y * aspect.z));
  return {lx, lx * aspect.y, lx * aspect.z};
}

void check_phi(double phi) {
  if (!(phi > 0.0 && phi <= 0.62)) {
    std::ostringstream s;
    s << "phi = " << phi << " is outside the valid range 0 < phi <= 0.62";
    throw InvalidInput(s.str());
  }
}

void check_packing(std::size_t n, double phi, const Vec3& aspect) {
  check_phi(phi);
  if (n < 2 || n > (std::size_t(1) << 31))
    throw InvalidInput("n = " + std::to_string(n) + " is outside the valid range 2 <= n <= 2^31");
  if (!(aspect.y > 0.1 && aspect.y < 10 && aspect.z > 0.1 && aspect.z < 10))
    throw InvalidInput("box aspect ratios L_y/L_x = " + schema::format_number(aspect.y) +
                       ", L_z/L_x = " + schema::format_number(aspect.z) + ": each must lie in 0.1 < ratio < 10");
}

Packing packing_for(std::size_t n, double phi, const Vec3& aspect, Random& rng) {
  Packing p;
  p.box = box_for(n, phi, aspect);
  p.positions = random_packing(n, p.box, rng);
  return p;
}

double Random::normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  double u, v, s;
  do {
    u = 2.0 * uniform() - 1.0;
    v = 2.0 * uniform() - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double f = std::sqrt(-2.0 * std::log(s) / s);
  spare_ = v * f;
  has_spare_ = true;
  return u * f;
}

namespace {

// One Gauss–Seidel sweep pushing apart pairs closer than `diameter`.
// Returns the largest overlap found.
double relax_sweep(std::vector<Vec3>& r, const Vec3& box, double diameter) {
  int nc[3];
  Vec3 w;
  for (int k = 0; k < 3; ++k) {
    nc[k] = std::max(1, static_cast<int>(std::floor(box[k] / diameter)));
    w[k] = box[k] / nc[k];
  }
  const std::size_t n = r.size();
  std::vector<std::int32_t> head(static_cast<std::size_t>(nc[0]) * nc[1] * nc[2], -1), next(n, -1);
  std::vector<std::array<int, 3>> cell(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) {
      r[i][k] -= box[k] * std::floor(r[i][k] / box[k]);
      cell[i][k] = std::clamp(static_cast<int>(std::floor(r[i][k] / w[k])), 0, nc[k] - 1);
    }
    const int c = (cell[i][0] * nc[1] + cell[i][1]) * nc[2] + cell[i][2];
    next[i] = head[c];
    head[c] = static_cast<std::int32_t>(i);
  }
  const double d2 = diameter * diameter;
  double worst = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const int x = (cell[i][0] + dx + nc[0]) % nc[0], y = (cell[i][1] + dy + nc[1]) % nc[1],
                    z = (cell[i][2] + dz + nc[2]) % nc[2];
          for (std::int32_t j = head[(x * nc[1] + y) * nc[2] + z]; j >= 0; j = next[j]) {
            if (static_cast<std::size_t>(j) <= i) continue;
            Vec3 dr = r[i] - r[j];
            for (int k = 0; k < 3; ++k) dr[k] -= box[k] * std::nearbyint(dr[k] / box[k]);
            const double r2 = norm2(dr);
            if (r2 >= d2) continue;
            const double dist = std::sqrt(r2);
            worst = std::max(worst, diameter - dist);
            // Overshoot by 10 % so that pairs do not creep back to contact.
            const double push = 0.55 * (diameter - dist) / std::max(dist, 1e-12);
            const Vec3 s = dr * push;
            r[i] += s;
            r[j] -= s;
          }
        }
  }
  return worst;
}

}  // namespace

std::vector<Vec3> random_packing(std::size_t n, const Vec3& box, Random& rng) {
  const double volume = box.x * box.y * box.z;
  const double phi = static_cast<double>(n) * M_PI / 6.0 / volume;
  // The box was made for the caller's phi; the phi it gives back differs from
  // it by rounding (--phi 0.62 came back as 0.6200000000000001 at N = 256,
  // refused as "phi = 0.62 is outside ... <= 0.62").
  constexpr double kRounding = 1e-12;
  check_phi(phi > 0.62 && phi <= 0.62 * (1 + kRounding) ? 0.62 : phi);
  std::vector<Vec3> r(n);
  for (auto& p : r) p = {rng.uniform() * box.x, rng.uniform() * box.y, rng.uniform() * box.z};
  // Grow the diameter so that the effective volume fraction rises in steps of
  // 0.01 from 0.2 (or phi), relaxing fully at each stage.
  constexpr double margin = 1.0 + 1e-4;  // relax at 1.0001, accept >= 1.00005
  const double phi_end = phi * margin * margin * margin;
  double phi_stage = std::min(0.2, phi_end);
  for (;;) {
    const double diameter = std::cbrt(phi_stage / phi);
    const bool last = phi_stage >= phi_end;
    int sweeps = 0;
    for (;;) {
      const double worst = relax_sweep(r, box, diameter);
      if (worst <= (last ? 0.5 * (margin - 1.0) : 1e-2 * diameter)) break;
      if (++sweeps > 50000) {
        std::ostringstream s;
        s << "random packing did not converge at phi = " << phi_stage << " after " << sweeps << " sweeps";
        throw std::runtime_error(s.str());
      }
    }
    if (last) break;
    // Dilute stages relax in a few sweeps: grow faster there.
    phi_stage = std::min(phi_end, phi_stage + (phi_stage < 0.45 ? 0.05 : 0.01));
  }
  // Number the spheres cell by cell (x-major, cells of side ~d) so that
  // neighbours sit close in memory: at N = 131072 the particle array is far
  // larger than the caches.
  std::vector<std::pair<std::int64_t, std::size_t>> key(n);
  const int nx = std::max(1, static_cast<int>(box.x)), ny = std::max(1, static_cast<int>(box.y)),
            nz = std::max(1, static_cast<int>(box.z));
  for (std::size_t i = 0; i < n; ++i) {
    auto cell = [&](double x, double L, int nc) {
      return std::clamp(static_cast<std::int64_t>(std::floor((x - L * std::floor(x / L)) / L * nc)),
                        std::int64_t{0}, static_cast<std::int64_t>(nc - 1));
    };
    key[i] = {(cell(r[i].x, box.x, nx) * ny + cell(r[i].y, box.y, ny)) * nz + cell(r[i].z, box.z, nz), i};
  }
  std::sort(key.begin(), key.end());
  std::vector<Vec3> sorted(n);
  for (std::size_t k = 0; k < n; ++k) sorted[k] = r[key[k].second];
  return sorted;
}

std::vector<ParticleState> thermal_state(const std::vector<Vec3>& positions, const Vec3& box,
                                         double temperature, double shear, Random& rng) {
  const std::size_t n = positions.size();
  std::vector<ParticleState> s(n);
  Vec3 mean_v, mean_w;
  const double sv = std::sqrt(temperature), sw = std::sqrt(temperature / kMomentOfInertia);
  for (std::size_t i = 0; i < n; ++i) {
    s[i].r = positions[i];
    s[i].v = {sv * rng.normal(), sv * rng.normal(), sv * rng.normal()};
    s[i].w = {sw * rng.normal(), sw * rng.normal(), sw * rng.normal()};
    mean_v += s[i].v;
    mean_w += s[i].w;
  }
  mean_v *= 1.0 / static_cast<double>(n);
  mean_w *= 1.0 / static_cast<double>(n);
  for (auto& p : s) {
    p.v -= mean_v;
    p.w -= mean_w;
    p.v.x += shear * (p.r.y - 0.5 * box.y);
  }
  return s;
}

}  // namespace bagnold::ed
