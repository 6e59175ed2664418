#include "fix_bagnold_slab.h"

#include <mpi.h>

#include "atom.h"
#include "bagnold/diagnostics/slab_json.hpp"
#include "bagnold_adapter.h"
#include "comm.h"
#include "compute.h"
#include "domain.h"
#include "modify.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;
namespace bd = bagnold::diagnostics;

FixBagnoldSlab::FixBagnoldSlab(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), style_name(std::string("fix ") + arg[2]),
    recorder(BagnoldAdapter::parse_or_fail(
        lmp, [&] { return bd::parse_slab_fix_args(style_name, BagnoldAdapter::words(3, narg, arg)); }))
{
  if (!recorder.args().file.empty()) BagnoldAdapter::require_writable(lmp, style_name, recorder.args().file);
  nevery = recorder.args().nevery;
  vector_flag = 1;
  size_vector = bd::SlabRecorder::kVector;
  array_flag = 1;
  size_array_rows = recorder.args().slabs;
  size_array_cols = bd::SlabRecorder::kColumns;
  extvector = 0;
  extarray = 0;
  global_freq = nevery;
}

int FixBagnoldSlab::setmask()
{
  return END_OF_STEP | POST_RUN;
}

Compute *FixBagnoldSlab::compute_by_id(const std::string &id) const
{
  const int icompute = modify->find_compute(id.c_str());
  return icompute < 0 ? nullptr : modify->compute[icompute];
}

void FixBagnoldSlab::init()
{
  BagnoldAdapter::require_granular(lmp, style_name);
  BagnoldAdapter::require_orthogonal(lmp, style_name);
  recorder.set_box(domain->xprd * domain->zprd, domain->yperiodic ? domain->yprd : 0.0);
  const auto &args = recorder.args();
  for (const auto &id : {args.coord_id, args.forceratio_id}) {
    if (id.empty()) continue;
    Compute *c = compute_by_id(id);
    if (c == nullptr) BagnoldAdapter::fail(lmp, style_name + ": compute ID " + id + " does not exist");
    const std::string wanted = id == args.coord_id ? "bagnold/coord" : "bagnold/forceratio";
    if (wanted != c->style)
      BagnoldAdapter::fail(lmp, style_name + ": compute " + id + " is style " + c->style + ", expected " + wanted);
  }
}

void FixBagnoldSlab::end_of_step()
{
  const bd::SlabGrid &grid = recorder.grid();
  BagnoldAdapter::gather_particles(lmp, groupbit, true, particles);
  const auto &contacts = BagnoldAdapter::step_contacts(lmp);
  bd::SlabSums local = bd::sample_slabs(grid, particles, static_cast<std::size_t>(atom->nlocal), contacts);
  bd::SlabSums global(grid.slabs);
  MPI_Allreduce(local.data().data(), global.data().data(), static_cast<int>(local.data().size()), MPI_DOUBLE,
                MPI_SUM, world);
  recorder.add_slabs(global, update->ntimestep);

  auto vector_of = [&](Compute *c) -> double * {
    if (c->invoked_vector != update->ntimestep) c->compute_vector();
    return c->vector;
  };
  modify->clearstep_compute();
  if (!recorder.args().coord_id.empty()) {
    Compute *c = compute_by_id(recorder.args().coord_id);
    recorder.add_coordination(vector_of(c), c->size_vector);
  }
  if (!recorder.args().forceratio_id.empty())
    recorder.add_force_ratio(vector_of(compute_by_id(recorder.args().forceratio_id)));
  modify->addstep_compute(update->ntimestep + nevery);
}

double FixBagnoldSlab::compute_vector(int i)
{
  return BagnoldAdapter::parse_or_fail(lmp, [&] { return recorder.vector(i); });
}

double FixBagnoldSlab::compute_array(int i, int j)
{
  return BagnoldAdapter::parse_or_fail(lmp, [&] { return recorder.array(i, j); });
}

void FixBagnoldSlab::post_run()
{
  const std::string &file = recorder.args().file;
  if (file.empty()) return;
  // Every rank holds the same summed samples, so all agree on an empty bulk.
  const std::string text = BagnoldAdapter::parse_or_fail(lmp, [&] { return recorder.json(update->dt); });
  int written = 1;
  std::string why;  // known on rank 0, which writes
  if (comm->me == 0) written = bd::write_file_atomically(file, text, why) ? 1 : 0;
  MPI_Bcast(&written, 1, MPI_INT, 0, world);
  if (!written) BagnoldAdapter::fail(lmp, style_name + ": cannot write file = " + file + (why.empty() ? "" : " (" + why + ")"));
}
