// The engine-generic half of BagnoldAdapter (bagnold_adapter.h), compiled once
// against LAMMPS and once against LIGGGHTS.
#include "bagnold_adapter.h"

#include <mpi.h>

#include "atom.h"
#include "bagnold/diagnostics/engine_atoms.hpp"
#include "bagnold/diagnostics/slab_json.hpp"
#include "comm.h"
#include "domain.h"
#include "input.h"
#include "lammps.h"
#include "neighbor.h"
#include "update.h"
#include "variable.h"

using namespace LAMMPS_NS;
namespace bd = bagnold::diagnostics;

void BagnoldAdapter::require_orthogonal(LAMMPS *lmp, const std::string &who)
{
  if (lmp->domain->triclinic) fail(lmp, who + " requires an orthogonal simulation box");
}

void BagnoldAdapter::require_writable(LAMMPS *lmp, const std::string &who, const std::string &file)
{
  int writable = 1;
  if (lmp->comm->me == 0) writable = bd::can_write_file_atomically(file) ? 1 : 0;
  MPI_Bcast(&writable, 1, MPI_INT, 0, lmp->world);
  if (!writable) fail(lmp, who + ": file = " + file + " cannot be written (missing folder or no permission)");
}

void BagnoldAdapter::gather_particles(LAMMPS *lmp, int groupbit, bool with_ghosts, std::vector<bd::Particle> &out)
{
  const int n = lmp->atom->nlocal + (with_ghosts ? lmp->atom->nghost : 0);
  bd::particles_from_atoms(*lmp->atom, n, groupbit, out);
}

BagnoldAdapter::StepKey BagnoldAdapter::step_key(LAMMPS *lmp)
{
  StepKey k;
  k.lmp = lmp;
  k.step = lmp->update->ntimestep;
  k.lastcall = lmp->neighbor->lastcall;
  k.nlocal = lmp->atom->nlocal;
  k.nghost = lmp->atom->nghost;
  return k;
}

const std::vector<bd::Contact> &BagnoldAdapter::step_contacts(LAMMPS *lmp)
{
  static StepKey key;
  static std::vector<bd::Contact> contacts;
  const StepKey now = step_key(lmp);
  if (!(now == key)) {
    gather_contacts(lmp, contacts);
    key = now;
  }
  return contacts;
}

bool BagnoldAdapter::equal_variable(LAMMPS *lmp, const std::string &name, double &value)
{
  Variable *variable = lmp->input->variable;
  std::string buffer = name;    // LIGGGHTS' Variable::find takes a char *
  const int ivar = variable->find(&buffer[0]);
  if (ivar < 0 || !variable->equalstyle(ivar)) return false;
  value = variable->compute_equal(ivar);
  return true;
}

std::vector<std::string> BagnoldAdapter::words(int first, int narg, char **arg)
{
  return first < narg ? std::vector<std::string>(arg + first, arg + narg) : std::vector<std::string>();
}

std::vector<std::string> BagnoldAdapter::compute_arguments(int narg, char **arg)
{
  return words(3, narg, arg);
}

std::vector<std::string> BagnoldAdapter::compute_arguments(int &iarg, int narg, char **arg)
{
  const auto out = words(iarg, narg, arg);
  iarg = narg;
  return out;
}
