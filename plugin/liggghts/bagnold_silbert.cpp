#include "bagnold_silbert.h"

#include <cstdio>
#include <string>

#include "atom.h"
#include "bagnold/diagnostics/silbert_setup.hpp"
#include "bagnold_silbert_start.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "input.h"
#include "lammps.h"
#include "liggghts_adapter.h"
#include "neighbor.h"
#include "register_styles.h"
#include "update.h"

using namespace LAMMPS_NS;
namespace bd = bagnold::diagnostics;
using BagnoldAdapter::format;

namespace {

constexpr double kContactDistanceFactor = 1.01;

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
  const auto start = bagnold_silbert_start(lmp, narg, arg,
                                           "  (e_t with LAMMPS' lever arm R; LIGGGHTS uses R - delta/2: e_t is "
                                           "~0.002 higher, docs/liggghts.md)\n");
  const bd::SilbertArgs &a = start.args;
  const bd::SilbertSetup &setup = start.setup;
  const bd::DampedContact &used = setup.contact;
  const double dt = setup.dt;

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
  // The Silbert model (as gran/hooke/history) starts every contact with a
  // zero tangential spring. LIGGGHTS zeroes a pair's spring (surfacesClose)
  // only while the pair lies within contact_distance_factor (R_i + R_j) and
  // does not touch; at its default factor 1 no pair ever does, so a contact
  // that ends keeps its spring, and a contact of the same pair before the
  // next neighbour-list rebuild starts with it. At 1.01 a separating pair spends at least one step in that shell
  // unless it moves 0.01 (R_i + R_j) in one step (a relative speed of
  // 0.01 d/dt, ~100 d/tau at k_n = 2e5). Measured: docs/liggghts.md.
  neighbor->register_contact_dist_factor(kContactDistanceFactor);
  if (a.set_timestep) run_command(lmp, format("timestep %.17g", dt));
  run_command(lmp, format("variable bagnold_tc equal %.17g", setup.t_c));
  run_command(lmp, format("variable bagnold_dt equal %.17g", dt));
  run_command(lmp, format("variable bagnold_gamma_n equal %.17g", used.gamma_n));
  run_command(lmp, format("variable bagnold_gamma_t equal %.17g", used.gamma_t));
}

void BagnoldRegister::command(int narg, char ** /*arg*/)
{
  if (narg != 0) error->all(FLERR, format("bagnold/register takes no arguments (got %d)", narg).c_str());
  bagnold_register_styles(lmp);
}
