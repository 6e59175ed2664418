#pragma once
// Free flight under one uniform acceleration a (gravity, tilted by the
// incline): r(t) = r + v t + a t^2/2, v(t) = v + a t. Every flowing sphere
// feels the same a, so the relative motion of two of them is linear and the
// pair prediction of the sheared engine applies to it unchanged; what meets a
// sphere on a parabola is a plane (a cell face, the floor: a quadratic in t)
// or a sphere at rest (a frozen base sphere: a quartic in t).
//
// The roots here never miss an event inside the interval they are asked
// about: quadratics by the stable formula with the sign of the start fixed
// (a sphere on the inside of a face has not crossed it, whatever round-off
// says), the quartic by bracketing on intervals where it is monotonic.
#include <cmath>

#include "bagnold/ed/core/event_queue.hpp"
#include "bagnold/ed/core/vec3.hpp"

namespace bagnold::ed {

struct Gravity {
  Vec3 a;  // acceleration, g (sin theta, -cos theta, 0) on the incline
  Vec3 position(const Vec3& r, const Vec3& v, double dt) const { return r + v * dt + (0.5 * dt * dt) * a; }
  Vec3 velocity(const Vec3& v, double dt) const { return v + dt * a; }
};

// The earliest t >= 0 at which A t^2 + B t + C rises through 0, given that it
// starts at or below 0 (C > 0 by round-off is taken as 0: the point is on the
// inside or on the face). kNever when it never does.
inline double first_rise(double A, double B, double C) {
  if (C > 0.0) C = 0.0;
  if (B > 0.0) {
    const double disc = B * B - 4.0 * A * C;  // >= B^2 when A >= 0
    if (disc < 0.0) return kNever;
    return -2.0 * C / (B + std::sqrt(disc));  // the smaller positive root, stable
  }
  if (A > 0.0) {
    const double disc = B * B - 4.0 * A * C;
    return (-B + std::sqrt(disc)) / (2.0 * A);  // both terms >= 0: stable
  }
  return kNever;  // B <= 0 and A <= 0: the value only falls
}

// When x(t) = x + v t + a t^2/2, inside [lo, hi], first reaches lo or hi;
// upper says which. Either face may be absent (an unbounded side).
inline double exit_time(double x, double v, double a, double lo, double hi, bool has_lo, bool has_hi, bool& upper) {
  const double t_hi = has_hi ? first_rise(0.5 * a, v, x - hi) : kNever;
  const double t_lo = has_lo ? first_rise(-0.5 * a, -v, lo - x) : kNever;
  upper = t_hi <= t_lo;
  return upper ? t_hi : t_lo;
}

// The first contact of a sphere on a parabola with a sphere at rest (both of
// diameter 1): the first t in [0, t_max] at which
//   f(t) = |d + u t + a t^2/2|^2 - 1
// falls through 0, d = r_i - r_b and u = v_i now. kNever when there is none
// in the interval; 0 when the two touch (|d| <= 1 by round-off) and approach.
// Method: the roots of f'' (a quadratic) split [0, t_max] into pieces on
// which f' is monotonic; the root of f' on each (bisection) splits them into
// pieces on which f is monotonic; the first piece on which f goes from > 0
// to <= 0 holds the contact, found by Newton's method kept inside its
// bracket; a piece that starts in contact (f <= 0, by round-off) with f
// falling is a contact at its start. A grazing contact whose minimum of f
// lies below 0 is found however shallow it is; none is skipped by a step size.
double frozen_contact_time(const Vec3& d, const Vec3& u, const Vec3& a, double t_max);

}  // namespace bagnold::ed
