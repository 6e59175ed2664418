#include "bagnold/diagnostics/verlet_collision.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace bagnold::diagnostics {

namespace {

using V = std::array<double, 3>;
V operator-(const V& a, const V& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V operator+(const V& a, const V& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
V operator*(double s, const V& a) { return {s * a[0], s * a[1], s * a[2]}; }
double dot(const V& a, const V& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V cross(const V& a, const V& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

constexpr double kRadius = 0.5;
constexpr double kMass = 1.0;
constexpr double kInertiaFactor = 0.4;  // fix nve/sphere: I = 0.4 m R^2

struct Body {
  V x{}, v{}, w{}, f{}, t{};
};

// Relative contact-point velocity of 1 with respect to 2 along normal n (from 2 to 1).
V contact_velocity(const Body& b1, const Body& b2, const V& n) {
  return b1.v - b2.v - cross(kRadius * (b1.w + b2.w), n);
}

// Instant (as a multiple of 1) along the free flight r(t) = r0 + g t where |r| = 2R,
// choosing the root that enters (first) or leaves (second).
double touch_time(const V& r0, const V& g, bool entering) {
  const double a = dot(g, g), b = 2 * dot(r0, g), c = dot(r0, r0) - 4 * kRadius * kRadius;
  const double disc = std::sqrt(std::fmax(b * b - 4 * a * c, 0.0));
  return entering ? (-b - disc) / (2 * a) : (-b + disc) / (2 * a);
}

// pair gran/hooke/history on bodies 1 (i) and 2 (j), identical spheres, shear update on.
void pair_force(const DampedContact& c, double dt, Body& i, Body& j, V& shear, bool& touching) {
  i.f = i.t = j.f = j.t = V{};
  const V del = i.x - j.x;
  const double rsq = dot(del, del);
  const double radsum = 2 * kRadius;
  if (rsq >= radsum * radsum) {
    shear = V{};
    touching = false;
    return;
  }
  touching = true;
  const double r = std::sqrt(rsq), rinv = 1 / r, rsqinv = 1 / rsq;
  const V vr = i.v - j.v;
  const double vnnr = dot(vr, del);
  const V vn = (vnnr * rsqinv) * del;
  const V vt = vr - vn;
  const V wr = (rinv * kRadius) * (i.w + j.w);
  const double meff = kMass * kMass / (2 * kMass);
  const double damp = meff * c.gamma_n * vnnr * rsqinv;
  double ccel = c.kn * (radsum - r) * rinv - damp;
  if (c.limit_damping && ccel < 0) ccel = 0;
  const V vtr = vt + cross(del, wr);
  shear = shear + dt * vtr;
  const double rsht = dot(shear, del) * rsqinv;
  shear = shear - rsht * del;
  const V fs = -1.0 * (c.kt * shear + (meff * c.gamma_t) * vtr);
  const V fpair = ccel * del + fs;
  const V tor = rinv * cross(del, fs);
  i.f = fpair;
  j.f = -1.0 * fpair;
  i.t = -kRadius * tor;
  j.t = -kRadius * tor;
}

void half_kick(Body& b, double dtf) {
  b.v = b.v + (dtf / kMass) * b.f;
  b.w = b.w + (dtf / (kInertiaFactor * kRadius * kRadius * kMass)) * b.t;
}

}  // namespace

Restitution verlet_collision(const DampedContact& c, double dt, double angle, double speed, double phase) {
  // Body 2 at rest at the origin; body 1 approaches along -x with impact
  // parameter b = 2R sin(angle), so it touches at angle `angle` to the line of centres.
  Body b1, b2;
  const double dtf = 0.5 * dt;
  const double bparam = 2 * kRadius * std::sin(angle);
  // Start so that the free flight touches after (2 + phase) steps.
  const double x_touch = 2 * kRadius * std::cos(angle);
  b1.x = {x_touch + speed * dt * (2.0 + phase), bparam, 0.0};
  b1.v = {-speed, 0.0, 0.0};
  const V g0 = b1.v - b2.v;
  const V r_touch_in = b1.x + touch_time(b1.x, g0, true) * g0;
  const V n_in = (1 / std::sqrt(dot(r_touch_in, r_touch_in))) * r_touch_in;
  const V gc_in = contact_velocity(b1, b2, n_in);
  const double gn_in = dot(gc_in, n_in);
  const V gt_in = gc_in - gn_in * n_in;

  V shear{};
  bool touching = false, touched = false;
  double steps = 0;
  pair_force(c, dt, b1, b2, shear, touching);  // setup (no contact yet)
  const long max_steps = 1000000;
  for (long s = 0; s < max_steps; ++s) {
    half_kick(b1, dtf);
    half_kick(b2, dtf);
    b1.x = b1.x + dt * b1.v;
    b2.x = b2.x + dt * b2.v;
    pair_force(c, dt, b1, b2, shear, touching);
    half_kick(b1, dtf);
    half_kick(b2, dtf);
    if (touching) {
      touched = true;
      steps += 1;
    } else if (touched) {
      break;
    }
  }
  const V rel = b1.x - b2.x;
  const V g1 = b1.v - b2.v;
  const V r_out = rel + touch_time(rel, g1, false) * g1;
  const V n_out = (1 / std::sqrt(dot(r_out, r_out))) * r_out;
  const V gc_out = contact_velocity(b1, b2, n_out);
  const double gn_out = dot(gc_out, n_out);
  const V gt_out = gc_out - gn_out * n_out;
  Restitution res{};
  res.en = -gn_out / gn_in;
  const double gt_mag = std::sqrt(dot(gt_in, gt_in));
  res.et = gt_mag > 1e-12 * std::fabs(gn_in) ? -dot(gt_out, gt_in) / (gt_mag * gt_mag)
                                               : std::numeric_limits<double>::quiet_NaN();
  res.steps = steps;
  return res;
}

Restitution verlet_collision_mean(const DampedContact& c, double dt, double angle, double speed,
                                  std::size_t phases) {
  Restitution sum{0, 0, 0};
  const std::size_t n = phases == 0 ? 1 : phases;
  for (std::size_t k = 0; k < n; ++k) {
    const auto r = verlet_collision(c, dt, angle, speed, (static_cast<double>(k) + 0.5) / static_cast<double>(n));
    sum.en += r.en;
    sum.et += r.et;
    sum.steps += r.steps;
  }
  const double nn = static_cast<double>(n);
  return {sum.en / nn, sum.et / nn, sum.steps / nn};
}

namespace {
// Root of f(x) = target on [lo, hi] for a decreasing f, by bisection.
template <class F>
double solve_decreasing(F f, double target, double lo, double hi, const char* what) {
  double flo = f(lo), fhi = f(hi);
  if (!(flo >= target && fhi <= target))
    throw std::invalid_argument(std::string("calibrate_damping: cannot reach the target ") + what +
                                " = " + std::to_string(target) + " (reachable " + std::to_string(fhi) + " to " +
                                std::to_string(flo) + ")");
  for (int it = 0; it < 60 && hi - lo > 1e-12 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (f(mid) > target) lo = mid; else hi = mid;
  }
  return 0.5 * (lo + hi);
}
}  // namespace

DampedContact calibrate_damping(const DampedContact& start, double dt, double en, double et, double angle) {
  if (!(dt > 0)) throw std::invalid_argument("calibrate_damping: dt must be > 0");
  if (!(en > 0 && en <= 1)) throw std::invalid_argument("calibrate_damping: e_n must be in (0, 1]");
  DampedContact c = start;
  const double gmax_n = 2 * std::sqrt(c.kn / 0.5);  // critical damping
  c.gamma_t = 0;
  c.gamma_n = solve_decreasing(
      [&](double g) {
        DampedContact t = c;
        t.gamma_n = g;
        return verlet_collision_mean(t, dt, 0.0).en;
      },
      en, 0.0, 0.999 * gmax_n, "e_n");
  if (et <= -1.0 || c.kt == 0.0) {
    c.gamma_t = 0;
    return c;
  }
  c.gamma_t = solve_decreasing(
      [&](double g) {
        DampedContact t = c;
        t.gamma_t = g;
        return verlet_collision_mean(t, dt, angle).et;
      },
      et, 0.0, 4 * c.gamma_n + 1.0, "e_t");
  return c;
}

}  // namespace bagnold::diagnostics
