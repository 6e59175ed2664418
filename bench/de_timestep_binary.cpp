// Binary-collision restitution vs time step (docs/accuracy.md, "DE: time
// step"): e_n (head-on) and e_t (30 deg) averaged uniformly over 64 contact
// phases, by bagnold::diagnostics::verlet_collision (LAMMPS' integration
// sequence, equal to bagnold-lmp to 1e-7: tests/plugin/test_collision.cpp),
// at dt = t_c/F for F = 5, 10, 20, 50, 100, plain and calibrated damping; plus
// the energy error of an elastic smooth collision (e_n = 1, e_t = -1):
// 1 - e_n^2 = the fraction of the normal kinetic energy the integrator gains
// or loses per collision, its phase average and its largest value.
//
//   build-de/bench/de_timestep_binary [kn ...]     (default 2e5 2e8)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "bagnold/diagnostics/verlet_collision.hpp"
#include "bagnold/theory/contact.hpp"

namespace bd = bagnold::diagnostics;

int main(int argc, char** argv) {
  std::vector<double> kns;
  for (int i = 1; i < argc; ++i) kns.push_back(std::atof(argv[i]));
  if (kns.empty()) kns = {2e5, 2e8};
  const double oblique = 30.0 * 3.14159265358979323846 / 180.0;
  std::printf("| k_n | t_c/dt | steps per contact | e_n plain | e_t plain | e_n calibrated | e_t calibrated | "
              "elastic smooth: mean 1-e_n^2 | max abs(1-e_n^2) |\n|---|---|---|---|---|---|---|---|---|\n");
  for (double kn : kns) {
    const auto exact = bagnold::theory::silbert_contact(kn, 0.9, 0.9);
    const auto elastic = bagnold::theory::silbert_contact(kn, 1.0, -1.0);
    for (double f : {5.0, 10.0, 20.0, 50.0, 100.0}) {
      const double dt = exact.t_c / f;
      const bd::DampedContact plain{exact.kn, exact.kt, exact.gamma_n, exact.gamma_t, false};
      const auto p0 = bd::verlet_collision_mean(plain, dt, 0.0, 1.0, 64);
      const auto p30 = bd::verlet_collision_mean(plain, dt, oblique, 1.0, 64);
      double cn = std::nan(""), ct = std::nan("");
      try {
        const auto cal = bd::calibrate_damping(plain, dt, 0.9, 0.9);
        cn = bd::verlet_collision_mean(cal, dt, 0.0, 1.0, 64).en;
        ct = bd::verlet_collision_mean(cal, dt, oblique, 1.0, 64).et;
      } catch (const std::exception& e) {
        std::fprintf(stderr, "calibration at t_c/%g: %s\n", f, e.what());
      }
      const bd::DampedContact el{elastic.kn, 0.0, 0.0, 0.0, false};
      const double dte = elastic.t_c / f;
      double mean = 0, worst = 0;
      const int phases = 64;
      for (int k = 0; k < phases; ++k) {
        const auto r = bd::verlet_collision(el, dte, 0.0, 1.0, (k + 0.5) / phases);
        const double de = 1 - r.en * r.en;
        mean += de / phases;
        worst = std::max(worst, std::fabs(de));
      }
      std::printf("| %g | %g | %.1f | %.5f | %.5f | %.6f | %.6f | %.2e | %.2e |\n", kn, f, p0.steps, p0.en, p30.et, cn,
                  ct, mean, worst);
    }
  }
  return 0;
}
