#pragma once
// Restitution achieved by a binary collision of two identical solid spheres
// integrated exactly as LAMMPS does it: fix nve/sphere (velocity Verlet,
// I = 0.4 m R^2) with pair gran/hooke/history (forces from the half-step
// velocities, shear history updated by v_t dt and projected on the tangent
// plane, no Coulomb cap). The closed forms of bagnold::theory assume exact
// time integration; at dt = t_c/50 velocity Verlet gives e_n = 0.9036 for a
// 0.9 target, so calibrate_damping() finds the gamma_n, gamma_t that hit the
// targets at the chosen dt. Reduced units m = d = 1 (R = 1/2).
//
// The contact starts at an arbitrary point within a step; e_n depends
// slightly on that phase, so results are averaged over `phases` evenly
// spaced start offsets.
#include <cstddef>

namespace bagnold::diagnostics {

struct DampedContact {
  double kn = 2e5;
  double kt = 2e5 * 2.0 / 7.0;
  double gamma_n = 0.0;  // LAMMPS gamman (per unit m_eff)
  double gamma_t = 0.0;  // LAMMPS gammat
  bool limit_damping = false;  // LAMMPS limit_damping: no attractive normal force
};

struct Restitution {
  double en;      // -(g.n)' / (g.n), n at the instants of touching and leaving
  double et;      // -(g_t' . t) / |g_t|, NaN for a head-on impact
  double steps;   // contact duration in steps
};

// Impact angle: between the relative velocity and the line of centres at
// touch (0 = head-on), in radians; speed in (gd)^1/2; phase in [0, 1).
Restitution verlet_collision(const DampedContact& c, double dt, double impact_angle, double speed = 1.0,
                             double phase = 0.0);
// Averaged over `phases` evenly spaced phases.
Restitution verlet_collision_mean(const DampedContact& c, double dt, double impact_angle, double speed = 1.0,
                                  std::size_t phases = 16);

// gamma_n, gamma_t for which verlet_collision_mean gives en (head-on) and et
// (at calibration_angle) to better than 1e-6. Starts from the given contact's
// kn, kt, limit_damping. Throws std::invalid_argument if unreachable.
DampedContact calibrate_damping(const DampedContact& start, double dt, double en, double et,
                                double calibration_angle = 0.5235987755982988 /* 30 deg */);

}  // namespace bagnold::diagnostics
