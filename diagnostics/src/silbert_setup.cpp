#include "bagnold/diagnostics/silbert_setup.hpp"

#include <cmath>
#include <cstdio>
#include <exception>

#include "bagnold/theory/contact.hpp"

namespace bagnold::diagnostics {

namespace {
constexpr double kObliqueAngle = 0.5235987755982988;  // 30 degrees

template <class... Args>
std::string format(const char* fmt, Args... args) {
  const int n = std::snprintf(nullptr, 0, fmt, args...);
  std::string out(n > 0 ? static_cast<std::size_t>(n) : 0, '\0');
  if (n > 0) std::snprintf(&out[0], out.size() + 1, fmt, args...);
  return out;
}
}  // namespace

namespace {
constexpr double kMinSetupDt = 1e-12;
constexpr double kMaxStepsPerContact = 1e5;
}  // namespace

SilbertSetup silbert_setup(const SilbertArgs& a, double current_dt) {
  const std::string who = "bagnold/silbert";
  theory::SpringDashpot exact{};
  try {
    exact = theory::silbert_contact(a.kn, a.en, a.et, a.kt_ratio, a.mass);
  } catch (const std::exception& e) {
    throw ArgumentError(who, e.what());
  }
  SilbertSetup s;
  s.dt = a.set_timestep ? theory::recommended_timestep(exact.t_c, a.dt_fraction) : current_dt;
  // The set-up collides two spheres (d = 1, speed 1) with velocity Verlet at
  // dt for the report's e_n and e_t, at most 1e6 steps a collision: below
  // 1e-12 a step moves a sphere by less than round-off and the spheres never
  // meet (each collision ran out its steps: minutes), above 1e5 steps a
  // contact the collision does not end within them.
  // ... and a contact so soft that spheres meeting at sqrt(g d) overlap by
  // half a diameter or more pass through each other: their contact never ends.
  const double peak_overlap = std::sqrt(0.5 / exact.kn);  // undamped, m_eff = 1/2, speed 1
  if (!(peak_overlap < 0.5))
    throw ArgumentError(who, format("kn = %g: spheres meeting at sqrt(g d) would overlap by %.3g d (the set-up's "
                                    "collision needs kn > 2, an overlap below d/2)",
                                    a.kn, peak_overlap));
  if (!(s.dt >= kMinSetupDt && exact.t_c / s.dt <= kMaxStepsPerContact))
    throw ArgumentError(who, format("dt = %.6g with t_c = %.6g (kn = %g): the contact needs 1e-12 <= dt and "
                                    "t_c/dt <= 1e5%s",
                                    s.dt, exact.t_c, a.kn,
                                    a.set_timestep ? "" : " (timestep no: the engine's time step is used)"));
  s.contact = DampedContact{exact.kn, exact.kt, exact.gamma_n, exact.gamma_t, a.limit_damping};
  if (a.calibrated) {
    try {
      s.contact = calibrate_damping(s.contact, s.dt, a.en, a.et);
    } catch (const std::exception& e) {
      throw ArgumentError(who, std::string("calibrated: ") + e.what());
    }
  }
  s.t_c = theory::contact_duration(s.contact.kn, s.contact.gamma_n, a.mass);
  s.oblique = verlet_collision_mean(s.contact, s.dt, kObliqueAngle);
  s.head_on = verlet_collision_mean(s.contact, s.dt, 0.0);
  return s;
}

std::string silbert_report(const SilbertArgs& a, const SilbertSetup& s) {
  const DampedContact& c = s.contact;
  return format(
      "bagnold/silbert: k_n = %.6g, k_t = %.6g, gamma_n = %.8g, gamma_t = %.8g%s\n"
      "  t_c = %.6g, dt = %.6g = t_c/%.4g%s\n"
      "  target e_n = %g, e_t = %g; velocity Verlet at this dt gives e_n = %.5f, e_t = %.5f\n",
      c.kn, c.kt, c.gamma_n, c.gamma_t, a.calibrated ? " (calibrated for this dt)" : " (exact-integration damping)",
      s.t_c, s.dt, s.t_c / s.dt, a.set_timestep ? "" : " (timestep not changed)", a.en, a.et, s.head_on.en,
      s.oblique.et);
}

std::string silbert_dt_warning(const SilbertArgs& a, const SilbertSetup& s) {
  if (!(s.dt > s.t_c / a.warn_fraction)) return "";
  return format("bagnold/silbert: dt = %.6g exceeds t_c/%g = %.6g: contacts are under-resolved", s.dt,
                a.warn_fraction, s.t_c / a.warn_fraction);
}

}  // namespace bagnold::diagnostics
