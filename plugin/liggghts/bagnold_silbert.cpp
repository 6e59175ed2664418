#include "bagnold_silbert.h"

#include <cmath>
#include <cstdio>
#include <exception>
#include <string>

#include "atom.h"
#include "bagnold/diagnostics/verlet_collision.hpp"
#include "bagnold/theory/contact.hpp"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "input.h"
#include "lammps.h"
#include "liggghts_adapter.h"
#include "parse_args.h"
#include "register_styles.h"
#include "update.h"

using namespace LAMMPS_NS;
namespace bd = bagnold::diagnostics;
using BagnoldAdapter::format;

namespace {

const char *const kWho = "bagnold/silbert";

// The same "no Coulomb limit" as on the LAMMPS side, whose gran/hooke/history
// refuses xmu > 1e4: at 1e4 the cap never acts in these flows (|F_t|/|F_n| =
// O(1)); one value for both engines keeps the contact law identical.
constexpr double kMaxXmu = 1.0e4;

struct SilbertArgs {
  double kn = -1.0;
  double en = -1.0;
  double et = -2.0;    // default: = en
  double kt_ratio = 2.0 / 7.0;
  double dt_fraction = 50.0;
  bool calibrated = false;
  bool limit_damping = false;
  double xmu = kMaxXmu;
  bool set_timestep = true;
  double warn_fraction = 25.0;
  double mass = 1.0;
};

double parse_ratio(LAMMPS *lmp, const std::string &text)
{
  const auto slash = text.find('/');
  if (slash == std::string::npos) return BagnoldArgs::number(lmp, kWho, "kt_ratio", text);
  const double num = BagnoldArgs::number(lmp, kWho, "kt_ratio", text.substr(0, slash));
  const double den = BagnoldArgs::number(lmp, kWho, "kt_ratio", text.substr(slash + 1));
  if (den == 0.0) BagnoldArgs::fail(lmp, kWho, "kt_ratio " + text + " divides by zero");
  return num / den;
}

SilbertArgs parse(LAMMPS *lmp, int narg, char **arg)
{
  using namespace BagnoldArgs;
  SilbertArgs a;
  for (int iarg = 0; iarg < narg; iarg += 2) {
    const std::string key = arg[iarg];
    if (iarg + 1 >= narg) fail(lmp, kWho, "keyword " + key + " needs a value");
    const std::string val = arg[iarg + 1];
    if (key == "kn") {
      a.kn = number(lmp, kWho, key, val);
      if (!(a.kn > 0.0)) fail(lmp, kWho, "kn = " + val + " must be > 0");
    } else if (key == "en") {
      a.en = number(lmp, kWho, key, val);
      if (!(a.en > 0.0 && a.en <= 1.0)) fail(lmp, kWho, "en = " + val + " must be in (0, 1]");
    } else if (key == "et") {
      a.et = number(lmp, kWho, key, val);
      if (!(a.et >= -1.0 && a.et <= 1.0)) fail(lmp, kWho, "et = " + val + " must be in [-1, 1]");
    } else if (key == "kt_ratio") {
      a.kt_ratio = parse_ratio(lmp, val);
      if (!(a.kt_ratio >= 0.0)) fail(lmp, kWho, "kt_ratio = " + val + " must be >= 0");
    } else if (key == "dt_fraction") {
      a.dt_fraction = number(lmp, kWho, key, val);
      if (!(a.dt_fraction >= 1.0))
        fail(lmp, kWho, "dt_fraction = " + val + " must be >= 1 (dt = t_c / dt_fraction)");
    } else if (key == "calibrated") {
      a.calibrated = yes_no(lmp, kWho, key, val);
    } else if (key == "limit_damping") {
      a.limit_damping = yes_no(lmp, kWho, key, val);
    } else if (key == "xmu") {
      a.xmu = number(lmp, kWho, key, val);
      if (!(a.xmu > 0.0 && a.xmu <= kMaxXmu))
        fail(lmp, kWho, "xmu = " + val + " must be in (0, 1e4] (1e4: no Coulomb limit)");
    } else if (key == "timestep") {
      a.set_timestep = yes_no(lmp, kWho, key, val);
    } else if (key == "warn_fraction") {
      a.warn_fraction = number(lmp, kWho, key, val);
      if (!(a.warn_fraction >= 1.0)) fail(lmp, kWho, "warn_fraction = " + val + " must be >= 1");
    } else if (key == "mass") {
      a.mass = number(lmp, kWho, key, val);
      if (!(a.mass > 0.0)) fail(lmp, kWho, "mass = " + val + " must be > 0");
    } else {
      fail(lmp, kWho,
           "unknown keyword " + key +
               " (valid: kn en et kt_ratio dt_fraction calibrated limit_damping xmu timestep warn_fraction mass)");
    }
  }
  if (a.kn < 0.0) fail(lmp, kWho, "missing required keyword kn (normal stiffness, > 0)");
  if (a.en < 0.0) fail(lmp, kWho, "missing required keyword en (normal restitution, (0,1])");
  if (a.et < -1.5) a.et = a.en;
  if (a.calibrated && a.mass != 1.0)
    fail(lmp, kWho, format("calibrated yes assumes mass 1 (reduced units); got mass %g", a.mass));
  return a;
}

// "N v v ... v" (N^2 copies) for a peratomtypepair property.
std::string per_type_pair(int ntypes, double value)
{
  std::string s = std::to_string(ntypes);
  const std::string v = format(" %.17g", value);
  for (int k = 0; k < ntypes * ntypes; ++k) s += v;
  return s;
}

void run_command(LAMMPS *lmp, const std::string &line)
{
  // Input::one() tokenizes its argument in place.
  std::string copy = line;
  lmp->input->one(&copy[0]);
}

}    // namespace

void BagnoldSilbert::command(int narg, char **arg)
{
  bagnold_register_styles(lmp);
  if (!domain->box_exist)
    error->all(FLERR, "bagnold/silbert must come after the simulation box is defined (it issues pair_coeff)");
  const SilbertArgs a = parse(lmp, narg, arg);

  bagnold::theory::SpringDashpot exact{};
  try {
    exact = bagnold::theory::silbert_contact(a.kn, a.en, a.et, a.kt_ratio, a.mass);
  } catch (std::exception &e) {
    BagnoldArgs::fail(lmp, kWho, e.what());
  }
  const double dt = a.set_timestep ? bagnold::theory::recommended_timestep(exact.t_c, a.dt_fraction) : update->dt;

  bd::DampedContact used{exact.kn, exact.kt, exact.gamma_n, exact.gamma_t, a.limit_damping};
  if (a.calibrated) {
    try {
      used = bd::calibrate_damping(used, dt, a.en, a.et);
    } catch (std::exception &e) {
      BagnoldArgs::fail(lmp, kWho, std::string("calibrated: ") + e.what());
    }
  }
  const double t_c = bagnold::theory::contact_duration(used.kn, used.gamma_n, a.mass);
  const auto achieved = bd::verlet_collision_mean(used, dt, 0.5235987755982988);
  const auto head_on = bd::verlet_collision_mean(used, dt, 0.0);

  if (comm->me == 0) {
    const std::string msg = format(
        "bagnold/silbert: k_n = %.6g, k_t = %.6g, gamma_n = %.8g, gamma_t = %.8g%s\n"
        "  t_c = %.6g, dt = %.6g = t_c/%.4g%s\n"
        "  target e_n = %g, e_t = %g; velocity Verlet at this dt gives e_n = %.5f, e_t = %.5f with LAMMPS' lever "
        "arm R\n  (LIGGGHTS uses R - delta/2: e_t is ~0.002 higher, docs/liggghts.md)\n",
        used.kn, used.kt, used.gamma_n, used.gamma_t,
        a.calibrated ? " (calibrated for this dt)" : " (exact-integration damping)", t_c, dt, t_c / dt,
        a.set_timestep ? "" : " (timestep not changed)", a.en, a.et, head_on.en, achieved.et);
    if (screen) fputs(msg.c_str(), screen);
    if (logfile) fputs(msg.c_str(), logfile);
  }
  if (dt > t_c / a.warn_fraction && comm->me == 0)
    error->warning(FLERR, format("bagnold/silbert: dt = %.6g exceeds t_c/%g = %.6g: contacts are under-resolved",
                                 dt, a.warn_fraction, t_c / a.warn_fraction)
                              .c_str());

  // arg[] points into the input buffer that input->one() reuses: all parsed above.
  const int ntypes = atom->ntypes;
  run_command(lmp, "fix bagnold_kn all property/global kn peratomtypepair " + per_type_pair(ntypes, used.kn));
  run_command(lmp, "fix bagnold_kt all property/global kt peratomtypepair " + per_type_pair(ntypes, used.kt));
  run_command(lmp,
              "fix bagnold_gn all property/global gamman peratomtypepair " + per_type_pair(ntypes, used.gamma_n));
  run_command(lmp,
              "fix bagnold_gt all property/global gammat peratomtypepair " + per_type_pair(ntypes, used.gamma_t));
  run_command(lmp, "fix bagnold_xmu all property/global coefficientFriction peratomtypepair " +
                       per_type_pair(ntypes, a.xmu));
  run_command(lmp, std::string("pair_style gran model hooke/stiffness tangential history absolute_damping off "
                               "tangential_damping on limitForce ") +
                       (a.limit_damping ? "on" : "off"));
  run_command(lmp, "pair_coeff * *");
  if (a.set_timestep) run_command(lmp, format("timestep %.17g", dt));
  run_command(lmp, format("variable bagnold_tc equal %.17g", t_c));
  run_command(lmp, format("variable bagnold_dt equal %.17g", dt));
  run_command(lmp, format("variable bagnold_gamma_n equal %.17g", used.gamma_n));
  run_command(lmp, format("variable bagnold_gamma_t equal %.17g", used.gamma_t));
}

void BagnoldRegister::command(int narg, char ** /*arg*/)
{
  if (narg != 0) error->all(FLERR, format("bagnold/register takes no arguments (got %d)", narg).c_str());
  bagnold_register_styles(lmp);
}
