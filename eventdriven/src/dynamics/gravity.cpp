#include "bagnold/ed/dynamics/gravity.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace bagnold::ed {
namespace {

struct Quartic {
  double c[5];  // c[k] t^k
  double f(double t) const { return (((c[4] * t + c[3]) * t + c[2]) * t + c[1]) * t + c[0]; }
  double df(double t) const { return ((4.0 * c[4] * t + 3.0 * c[3]) * t + 2.0 * c[2]) * t + c[1]; }
};

// The root of a function g monotonic on [lo, hi] with a sign change, by
// bisection to round-off (the root of f', used only to split intervals).
template <class G>
double bisect(G g, double lo, double hi) {
  double glo = g(lo);
  for (int it = 0; it < 200 && hi - lo > 1e-15 * (1.0 + std::fabs(hi)); ++it) {
    const double mid = 0.5 * (lo + hi);
    const double gm = g(mid);
    if ((gm > 0.0) == (glo > 0.0)) {
      lo = mid;
      glo = gm;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

}  // namespace

double frozen_contact_time(const Vec3& d, const Vec3& u, const Vec3& a, double t_max) {
  const double c0 = norm2(d) - 1.0;
  const double c1 = 2.0 * dot(d, u);
  if (c0 <= 0.0 && c1 < 0.0) return 0.0;  // touching and approaching
  if (!(t_max > 0.0)) return kNever;
  // Out of reach: |r(t)| >= |d| - |u| t - |a| t^2/2 > 1 on the whole interval.
  const double reach = norm(u) * t_max + 0.5 * norm(a) * t_max * t_max;
  if (std::sqrt(c0 + 1.0) - reach > 1.0) return kNever;
  const Quartic q{{c0, c1, norm2(u) + dot(d, a), dot(u, a), 0.25 * norm2(a)}};
  // Pieces on which f' is monotonic: split at the roots of f'' = 12 c4 t^2 + 6 c3 t + 2 c2.
  std::array<double, 8> cuts{};
  int ncut = 0;
  cuts[ncut++] = 0.0;
  {
    const double A = 12.0 * q.c[4], B = 6.0 * q.c[3], C = 2.0 * q.c[2];
    double roots[2];
    int nr = 0;
    if (A == 0.0) {
      if (B != 0.0) roots[nr++] = -C / B;
    } else {
      const double disc = B * B - 4.0 * A * C;
      if (disc >= 0.0) {
        const double s = std::sqrt(disc);
        const double qq = -0.5 * (B + (B >= 0.0 ? s : -s));
        roots[nr++] = qq / A;
        if (qq != 0.0) roots[nr++] = C / qq;
      }
    }
    std::sort(roots, roots + nr);
    for (int k = 0; k < nr; ++k)
      if (roots[k] > 0.0 && roots[k] < t_max) cuts[ncut++] = roots[k];
  }
  cuts[ncut++] = t_max;
  // Pieces on which f is monotonic: split each at the root of f' inside it.
  std::array<double, 8> knots{};
  int nk = 0;
  for (int k = 0; k + 1 < ncut; ++k) {
    knots[nk++] = cuts[k];
    const double lo = cuts[k], hi = cuts[k + 1];
    const double dlo = q.df(lo), dhi = q.df(hi);
    if ((dlo > 0.0) != (dhi > 0.0) && dlo != 0.0 && dhi != 0.0)
      knots[nk++] = bisect([&](double t) { return q.df(t); }, lo, hi);
  }
  knots[nk++] = t_max;
  for (int k = 0; k + 1 < nk; ++k) {
    double lo = knots[k], hi = knots[k + 1];
    double flo = q.f(lo);
    const double fhi = q.f(hi);
    // In contact (f <= 0, by round-off: a sphere resting on a frozen one)
    // where the distance starts to fall again: they meet there. Without
    // this, a sphere that touches, rises by less than round-off and falls
    // back would pass into the frozen sphere.
    if (flo <= 0.0 && fhi < flo) return lo;
    if (!(flo > 0.0 && fhi <= 0.0)) continue;
    // Newton's method inside the bracket [lo, hi] (f(lo) > 0 >= f(hi)),
    // bisecting when a step would leave it.
    double t = hi;
    for (int it = 0; it < 100; ++it) {
      const double ft = q.f(t);
      if (ft > 0.0) {
        lo = t;
        flo = ft;
      } else {
        hi = t;
      }
      if (hi - lo <= 1e-15 * (1.0 + hi)) break;
      const double slope = q.df(t);
      double next = slope != 0.0 ? t - ft / slope : 0.5 * (lo + hi);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      if (next == t) break;
      t = next;
    }
    // The last point with f > 0 is the contact time to round-off: the
    // spheres meet there without overlapping.
    return q.f(hi) == 0.0 ? hi : lo;
  }
  return kNever;
}

}  // namespace bagnold::ed
