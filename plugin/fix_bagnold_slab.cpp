#include "fix_bagnold_slab.h"

#include "bagnold/diagnostics/slab_json.hpp"
#include "bagnold/diagnostics/slab_output.hpp"

#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "atom.h"
#include "comm.h"
#include "compute.h"
#include "domain.h"
#include "error.h"
#include "fmt/format.h"
#include "lammps_adapter.h"
#include "modify.h"
#include "update.h"
#include "utils.h"

using namespace LAMMPS_NS;
using namespace FixConst;
namespace bd = bagnold::diagnostics;

FixBagnoldSlab::FixBagnoldSlab(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), style_name(std::string("fix ") + arg[2])
{
  if (narg < 7)
    error->all(FLERR, "{}: expected 'fix ID group bagnold/slab Nevery ylo yhi nslab [keywords]', got {} arguments",
               style_name, narg);
  nevery = utils::inumeric(FLERR, arg[3], false, lmp);
  if (nevery < 1) error->all(FLERR, "{}: Nevery = {} must be >= 1", style_name, arg[3]);
  grid.y_lo = utils::numeric(FLERR, arg[4], false, lmp);
  grid.y_hi = utils::numeric(FLERR, arg[5], false, lmp);
  if (!(grid.y_lo < grid.y_hi)) error->all(FLERR, "{}: ylo = {} must be below yhi = {}", style_name, arg[4], arg[5]);
  const int nslab = utils::inumeric(FLERR, arg[6], false, lmp);
  if (nslab < 1) error->all(FLERR, "{}: nslab = {} must be >= 1", style_name, arg[6]);
  grid.slabs = static_cast<std::size_t>(nslab);

  for (int iarg = 7; iarg < narg;) {
    const std::string key = arg[iarg];
    auto need = [&](int n, const char *what) {
      if (iarg + n >= narg) error->all(FLERR, "{}: keyword {} needs {}", style_name, key, what);
    };
    if (key == "bulk") {
      need(2, "two values (lo hi)");
      bulk.lo = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      bulk.hi = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      if (!(bulk.lo < bulk.hi))
        error->all(FLERR, "{}: bulk lo = {} must be below bulk hi = {}", style_name, arg[iarg + 1], arg[iarg + 2]);
      bulk_given = true;
      iarg += 3;
    } else if (key == "exclude") {
      need(1, "a value (distance in d, >= 0)");
      exclude = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(exclude >= 0.0)) error->all(FLERR, "{}: exclude = {} must be >= 0", style_name, arg[iarg + 1]);
      iarg += 2;
    } else if (key == "block") {
      need(1, "a value (samples per block, >= 1)");
      block_size = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (block_size < 1) error->all(FLERR, "{}: block = {} must be >= 1", style_name, arg[iarg + 1]);
      iarg += 2;
    } else if (key == "coord" || key == "forceratio") {
      need(1, "a compute ID");
      std::string id = arg[iarg + 1];
      if (utils::strmatch(id, "^c_")) id = id.substr(2);
      (key == "coord" ? coord_id : forceratio_id) = id;
      iarg += 2;
    } else if (key == "file") {
      need(1, "a file name");
      file = arg[iarg + 1];
      iarg += 2;
    } else {
      error->all(FLERR, "{}: unknown keyword {} (valid: bulk exclude block coord forceratio file)", style_name, key);
    }
  }

  averager = std::make_unique<bd::SlabAverager>(grid, bulk, static_cast<std::size_t>(block_size));
  z_series = bd::BlockSeries(static_cast<std::size_t>(block_size));
  fr_series = bd::BlockSeries(static_cast<std::size_t>(block_size));
  fr_multi_series = bd::BlockSeries(static_cast<std::size_t>(block_size));

  vector_flag = 1;
  size_vector = kVector;
  array_flag = 1;
  size_array_rows = nslab;
  size_array_cols = kColumns;
  extvector = 0;
  extarray = 0;
  global_freq = nevery;
  bulk_vector.assign(kVector, 0.0);
}

int FixBagnoldSlab::setmask()
{
  return END_OF_STEP | POST_RUN;
}

void FixBagnoldSlab::init()
{
  BagnoldAdapter::require_granular(lmp, style_name);
  BagnoldAdapter::require_orthogonal(lmp, style_name);
  grid.area = domain->xprd * domain->zprd;
  grid.y_period = domain->yperiodic ? domain->yprd : 0.0;
  for (const auto &id : {coord_id, forceratio_id}) {
    if (id.empty()) continue;
    const int icompute = modify->find_compute(id);
    if (icompute < 0) error->all(FLERR, "{}: compute ID {} does not exist", style_name, id);
    Compute *c = modify->compute[icompute];
    const std::string wanted = id == coord_id ? "bagnold/coord" : "bagnold/forceratio";
    if (wanted != c->style)
      error->all(FLERR, "{}: compute {} is style {}, expected {}", style_name, id, c->style, wanted);
  }
  // The grid's area enters the averager's slab volume: rebuild it if the box
  // changed before any sample was taken.
  if (averager->samples() == 0)
    averager = std::make_unique<bd::SlabAverager>(grid, bulk, static_cast<std::size_t>(block_size));
}

void FixBagnoldSlab::end_of_step()
{
  BagnoldAdapter::gather_particles(lmp, groupbit, true, particles);
  const auto &contacts = BagnoldAdapter::step_contacts(lmp);
  bd::SlabSums local = bd::sample_slabs(grid, particles, static_cast<std::size_t>(atom->nlocal), contacts);
  bd::SlabSums global(grid.slabs);
  MPI_Allreduce(local.data().data(), global.data().data(), static_cast<int>(local.data().size()), MPI_DOUBLE,
                MPI_SUM, world);
  averager->add(global);

  auto vector_of = [&](const std::string &id) -> double * {
    Compute *c = modify->compute[modify->find_compute(id)];
    if (c->invoked_vector != update->ntimestep) c->compute_vector();
    return c->vector;
  };
  modify->clearstep_compute();
  if (!coord_id.empty()) {
    const double *v = vector_of(coord_id);
    z_series.add(v[0]);
    const int nz = modify->compute[modify->find_compute(coord_id)]->size_vector - 2;
    if (pz_sum.empty()) pz_sum.assign(nz, 0.0);
    for (int k = 0; k < nz; ++k) pz_sum[k] += v[2 + k];
  }
  if (!forceratio_id.empty()) {
    const double *v = vector_of(forceratio_id);
    fr_series.add(v[0]);
    if (v[3] > 0) fr_multi_series.add(v[1]);
  }
  modify->addstep_compute(update->ntimestep + nevery);
  if (first_step < 0) first_step = update->ntimestep;
  last_step = update->ntimestep;
}

bd::YRange FixBagnoldSlab::bulk_range(const std::vector<bd::SlabProfile> &p) const
{
  return bd::slab_bulk_range(grid, bulk_given, bulk, exclude, p);
}

void FixBagnoldSlab::refresh()
{
  if (cached_samples == static_cast<long>(averager->samples())) return;
  cached_samples = static_cast<long>(averager->samples());
  profile = averager->profile();
  averager->set_bulk(bulk_range(profile));
  bulk_vector = bd::slab_bulk_vector(*averager, profile);
}

double FixBagnoldSlab::compute_vector(int i)
{
  refresh();
  return bulk_vector[i];
}

double FixBagnoldSlab::compute_array(int i, int j)
{
  refresh();
  return bd::slab_profile_column(profile[i], j);
}

void FixBagnoldSlab::post_run()
{
  if (!file.empty()) write_json();
}

void FixBagnoldSlab::write_json() const
{
  if (comm->me != 0) return;
  // The same document as the LIGGGHTS adapter writes (core slab_json).
  bd::SlabAverager copy = *averager;
  copy.set_bulk(bulk_range(copy.profile()));
  bd::SlabRunInfo info;
  info.block_size = static_cast<std::size_t>(block_size);
  info.nevery = nevery;
  info.dt = update->dt;
  info.first_step = first_step;
  info.last_step = last_step;
  bd::SlabContactSeries series;
  if (!coord_id.empty()) {
    series.z = &z_series;
    series.pz_sum = &pz_sum;
  }
  if (!forceratio_id.empty()) {
    series.force_ratio = &fr_series;
    series.force_ratio_multi = &fr_multi_series;
  }
  if (!bd::write_file_atomically(file, bd::slab_json(copy, info, series)))
    error->warning(FLERR, "{}: cannot write {}", style_name, file);
}
