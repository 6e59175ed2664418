#include "fix_bagnold_slab.h"

#include <mpi.h>

#include <cmath>
#include <cstring>

#include "atom.h"
#include "bagnold/diagnostics/slab_json.hpp"
#include "bagnold/diagnostics/slab_output.hpp"
#include "comm.h"
#include "compute.h"
#include "domain.h"
#include "error.h"
#include "liggghts_adapter.h"
#include "modify.h"
#include "parse_args.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;
namespace bd = bagnold::diagnostics;

FixBagnoldSlab::FixBagnoldSlab(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), style_name(std::string("fix ") + arg[2])
{
  using namespace BagnoldArgs;
  if (narg < 7)
    fail(lmp, style_name,
         BagnoldAdapter::format(
             "expected 'fix ID group bagnold/slab Nevery ylo yhi nslab [keywords]', got %d arguments", narg));
  nevery = integer(lmp, style_name, "Nevery", arg[3]);
  if (nevery < 1) fail(lmp, style_name, std::string("Nevery = ") + arg[3] + " must be >= 1");
  grid.y_lo = number(lmp, style_name, "ylo", arg[4]);
  grid.y_hi = number(lmp, style_name, "yhi", arg[5]);
  if (!(grid.y_lo < grid.y_hi))
    fail(lmp, style_name, std::string("ylo = ") + arg[4] + " must be below yhi = " + arg[5]);
  const int nslab = integer(lmp, style_name, "nslab", arg[6]);
  if (nslab < 1) fail(lmp, style_name, std::string("nslab = ") + arg[6] + " must be >= 1");
  grid.slabs = static_cast<std::size_t>(nslab);

  for (int iarg = 7; iarg < narg;) {
    const std::string key = arg[iarg];
    auto need = [&](int n, const char *what) {
      if (iarg + n >= narg) fail(lmp, style_name, "keyword " + key + " needs " + what);
    };
    if (key == "bulk") {
      need(2, "two values (lo hi)");
      bulk.lo = number(lmp, style_name, "bulk lo", arg[iarg + 1]);
      bulk.hi = number(lmp, style_name, "bulk hi", arg[iarg + 2]);
      if (!(bulk.lo < bulk.hi))
        fail(lmp, style_name,
             std::string("bulk lo = ") + arg[iarg + 1] + " must be below bulk hi = " + arg[iarg + 2]);
      bulk_given = true;
      iarg += 3;
    } else if (key == "exclude") {
      need(1, "a value (distance in d, >= 0)");
      exclude = number(lmp, style_name, "exclude", arg[iarg + 1]);
      if (!(exclude >= 0.0)) fail(lmp, style_name, std::string("exclude = ") + arg[iarg + 1] + " must be >= 0");
      iarg += 2;
    } else if (key == "block") {
      need(1, "a value (samples per block, >= 1)");
      block_size = integer(lmp, style_name, "block", arg[iarg + 1]);
      if (block_size < 1) fail(lmp, style_name, std::string("block = ") + arg[iarg + 1] + " must be >= 1");
      iarg += 2;
    } else if (key == "coord" || key == "forceratio") {
      need(1, "a compute ID");
      std::string id = arg[iarg + 1];
      if (id.compare(0, 2, "c_") == 0) id = id.substr(2);
      (key == "coord" ? coord_id : forceratio_id) = id;
      iarg += 2;
    } else if (key == "file") {
      need(1, "a file name");
      file = arg[iarg + 1];
      iarg += 2;
    } else {
      fail(lmp, style_name, "unknown keyword " + key + " (valid: bulk exclude block coord forceratio file)");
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

Compute *FixBagnoldSlab::compute_by_id(const std::string &id) const
{
  const int icompute = modify->find_compute(id.c_str());
  return icompute < 0 ? nullptr : modify->compute[icompute];
}

void FixBagnoldSlab::init()
{
  BagnoldAdapter::require_granular(lmp, style_name);
  BagnoldAdapter::require_orthogonal(lmp, style_name);
  grid.area = domain->xprd * domain->zprd;
  grid.y_period = domain->yperiodic ? domain->yprd : 0.0;
  for (const auto &id : {coord_id, forceratio_id}) {
    if (id.empty()) continue;
    Compute *c = compute_by_id(id);
    if (c == nullptr) BagnoldArgs::fail(lmp, style_name, "compute ID " + id + " does not exist");
    const std::string wanted = id == coord_id ? "bagnold/coord" : "bagnold/forceratio";
    if (wanted != c->style)
      BagnoldArgs::fail(lmp, style_name, "compute " + id + " is style " + c->style + ", expected " + wanted);
  }
  if (averager->samples() == 0)
    averager = std::make_unique<bd::SlabAverager>(grid, bulk, static_cast<std::size_t>(block_size));
}

void FixBagnoldSlab::end_of_step()
{
  BagnoldAdapter::gather_particles(lmp, groupbit, true, particles);
  BagnoldAdapter::gather_contacts(lmp, contacts);
  bd::SlabSums local = bd::sample_slabs(grid, particles, static_cast<std::size_t>(atom->nlocal), contacts);
  bd::SlabSums global(grid.slabs);
  MPI_Allreduce(local.data().data(), global.data().data(), static_cast<int>(local.data().size()), MPI_DOUBLE,
                MPI_SUM, world);
  averager->add(global);

  auto vector_of = [&](Compute *c) -> double * {
    if (c->invoked_vector != update->ntimestep) c->compute_vector();
    return c->vector;
  };
  modify->clearstep_compute();
  if (!coord_id.empty()) {
    Compute *c = compute_by_id(coord_id);
    const double *v = vector_of(c);
    z_series.add(v[0]);
    const int nz = c->size_vector - 2;
    if (pz_sum.empty()) pz_sum.assign(static_cast<std::size_t>(nz), 0.0);
    for (int k = 0; k < nz; ++k) pz_sum[k] += v[2 + k];
  }
  if (!forceratio_id.empty()) {
    const double *v = vector_of(compute_by_id(forceratio_id));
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
  bd::SlabAverager copy = *averager;
  copy.set_bulk(bulk_range(copy.profile()));
  bd::SlabRunInfo run;
  run.block_size = static_cast<std::size_t>(block_size);
  run.nevery = nevery;
  run.dt = update->dt;
  run.first_step = first_step;
  run.last_step = last_step;
  bd::SlabContactSeries series;
  if (!coord_id.empty()) {
    series.z = &z_series;
    series.pz_sum = &pz_sum;
  }
  if (!forceratio_id.empty()) {
    series.force_ratio = &fr_series;
    series.force_ratio_multi = &fr_multi_series;
  }
  if (!bd::write_file_atomically(file, bd::slab_json(copy, run, series)))
    error->warning(FLERR, (style_name + ": cannot write " + file).c_str());
}
