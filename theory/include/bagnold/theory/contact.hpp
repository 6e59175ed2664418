#pragma once
// Linear spring-dashpot contact of identical solid spheres (Silbert et al.,
// PRE 64, 051302, 2001; LAMMPS gran/hooke/history convention):
//   F_n = k_n delta n - gamma_n m_eff v_n,   F_t = -k_t s_t - gamma_t m_eff v_t,
// m_eff = m/2, no Coulomb cap. Reduced units: d = m = 1, g = 1, k in mg/d,
// gamma in (g/d)^1/2, times in tau = (d/g)^1/2.
//
// Closed forms are for a binary collision with exact time integration; the
// velocity-Verlet restitution at finite dt is measured by the LAMMPS styles.

namespace bagnold::theory {

struct SpringDashpot {
  double kn;       // normal stiffness
  double kt;       // tangential stiffness
  double gamma_n;  // normal damping (per unit m_eff)
  double gamma_t;  // tangential damping (per unit m_eff)
  double t_c;      // contact duration (normal)
  double en;       // target normal restitution
  double et;       // target tangential restitution
};

// gamma_n = 2 |ln e_n| sqrt(k_n/m_eff) / sqrt(pi^2 + ln^2 e_n); e_n in (0,1], k_n > 0.
double normal_damping(double kn, double en, double mass = 1.0);
// Inverse: e_n from gamma_n (underdamped only: gamma_n < 2 sqrt(k_n/m_eff)).
double normal_restitution(double kn, double gamma_n, double mass = 1.0);
// t_c = pi / sqrt(k_n/m_eff - gamma_n^2/4).
double contact_duration(double kn, double gamma_n, double mass = 1.0);

// Tangential restitution of a sticking contact (no Coulomb limit) that lasts
// the normal contact duration: the tangential displacement obeys
// m_t s'' = -k_t s - gamma_t m_eff s' with m_t = (2/7) m_eff for solid spheres
// (I = m d^2/10). e_t = -(g_t after)/(g_t before); k_t = 0 gives e_t = -1.
double tangential_restitution(double kn, double kt, double gamma_n, double gamma_t, double mass = 1.0);
// gamma_t giving the target e_t for this k_t. k_t = (2/7) k_n and e_t = e_n gives
// exactly (2/7) gamma_n. e_t = -1 requires k_t = 0. Throws InvalidInput naming
// the reachable range (0, e_t(gamma_t = 0)] when e_t cannot be reached.
double tangential_damping(double kn, double kt, double gamma_n, double et, double mass = 1.0);

// Full set-up from (k_n, e_n, e_t, k_t/k_n). e_t = -1 is the smooth limit
// (k_t = gamma_t = 0, whatever kt_ratio).
SpringDashpot silbert_contact(double kn, double en, double et, double kt_ratio = 2.0 / 7.0,
                              double mass = 1.0);

// dt = t_c / fraction (fraction >= 1).
double recommended_timestep(double t_c, double fraction);

// Stiffness where t_c nu_c = 1 for a per-particle collision frequency nu_c
// (in 1/tau) at restitution e_n: k_n = m_eff (pi^2 + ln^2 e_n) nu_c^2.
// Below it contacts overlap in time (multibody); above it collisions are binary.
double crossover_stiffness(double nu_c, double en, double mass = 1.0);

// How long a binary collision counts as "young" for the collision-rate
// estimator of compute bagnold/coord: the overlap delta(t) =
// (v/w) exp(-gamma_n t/2) sin(w t), w = pi/t_c, has delta/delta' =
// 1/(w cot(w t) - gamma_n/2), which grows monotonically from 0 while delta
// grows, so the contact is young (delta/delta' < window) for
// t_y = atan(w W / (1 + gamma_n W/2)) / w, whatever the impact speed.
// Young contacts per particle / W then estimate nu_c t_y/W: t_y/W =
// 0.9689 (elastic) and 0.9594 (e_n = 0.9) at W = t_c/10. window > 0.
double young_contact_time(double kn, double gamma_n, double window, double mass = 1.0);

}  // namespace bagnold::theory
