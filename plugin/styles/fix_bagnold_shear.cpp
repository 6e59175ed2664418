#include "fix_bagnold_shear.h"

#include <mpi.h>

#include <cmath>
#include <cstdint>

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

FixBagnoldShear::FixBagnoldShear(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), style_name(std::string("fix ") + arg[2]),
    recorder(BagnoldAdapter::parse_or_fail(
        lmp, [&] { return bd::parse_shear_fix_args(style_name, BagnoldAdapter::words(3, narg, arg)); }))
{
  if (!recorder.args().file.empty()) BagnoldAdapter::require_writable(lmp, style_name, recorder.args().file);
  nevery = recorder.args().nevery;
  vector_flag = 1;
  size_vector = bd::ShearRecorder::kVector;
  extvector = 0;
  global_freq = nevery;
}

int FixBagnoldShear::setmask()
{
  return END_OF_STEP | POST_RUN;
}

void FixBagnoldShear::init()
{
  BagnoldAdapter::require_granular(lmp, style_name);
  if (!domain->triclinic || !domain->xperiodic || !domain->yperiodic || !domain->zperiodic)
    BagnoldAdapter::fail(lmp, style_name + " requires a fully periodic triclinic box (prism) sheared by "
                                           "fix deform xy erate ... remap v");
  if (!domain->deform_vremap)
    BagnoldAdapter::fail(lmp, style_name + " requires fix deform with remap v (Lees-Edwards velocities)");
  if (!comm->ghost_velocity)
    BagnoldAdapter::fail(lmp, style_name + " requires comm_modify vel yes (ghost velocities across the "
                                           "sheared boundary)");
  const auto &id = recorder.args().coord_id;
  if (!id.empty()) {
    const int icompute = modify->find_compute(id.c_str());
    if (icompute < 0) BagnoldAdapter::fail(lmp, style_name + ": compute ID " + id + " does not exist");
    const std::string style = modify->compute[icompute]->style;
    if (style != "bagnold/coord")
      BagnoldAdapter::fail(lmp, style_name + ": compute " + id + " is style " + style + ", expected bagnold/coord");
  }
  rate_checked = false;
}

// The rate the box shears at is fix deform's (h_rate of xy over the y period);
// B is taken at the rate given here, so the two must be the same.
void FixBagnoldShear::check_shear_rate()
{
  if (rate_checked) return;
  rate_checked = true;
  const double rate = domain->h_rate[5] / domain->yprd;
  const double g = recorder.args().gammadot;
  if (!(std::fabs(rate - g) <= 1e-6 * g))
    BagnoldAdapter::fail(lmp, style_name + ": gammadot = " + std::to_string(g) + " but the box shears at " +
                                  std::to_string(rate) + " (fix deform xy erate)");
}

// Every touching pair once, gathered on rank 0, which tracks births and ends.
void FixBagnoldShear::track_lifetimes()
{
  const auto &contacts = BagnoldAdapter::step_contacts(lmp);
  const auto *tag = atom->tag;
  std::vector<std::uint64_t> keys;
  keys.reserve(contacts.size());
  for (const auto &c : contacts) keys.push_back(bd::pair_key(tag[c.i], tag[c.j]));
  int n = static_cast<int>(keys.size());
  std::vector<int> counts(comm->nprocs), offsets(comm->nprocs);
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, world);
  std::vector<std::uint64_t> all;
  if (comm->me == 0) {
    int total = 0;
    for (int p = 0; p < comm->nprocs; ++p) {
      offsets[p] = total;
      total += counts[p];
    }
    all.resize(total);
  }
  MPI_Gatherv(keys.data(), n, MPI_UINT64_T, all.data(), counts.data(), offsets.data(), MPI_UINT64_T, 0, world);
  if (comm->me != 0) return;
  const std::size_t before = lifetimes.births();
  const long long previous = last_tracked;
  lifetimes.update(std::move(all), update->ntimestep);
  last_tracked = update->ntimestep;
  // The first sample has no earlier one to be new against.
  if (previous >= 0 && sampled_particles > 0)
    recorder.add_birth_rate(2.0 * static_cast<double>(lifetimes.births() - before) /
                            (sampled_particles * static_cast<double>(update->ntimestep - previous) * update->dt));
}

void FixBagnoldShear::end_of_step()
{
  check_shear_rate();
  BagnoldAdapter::gather_particles(lmp, groupbit, false, particles);
  const auto &contacts = BagnoldAdapter::step_contacts(lmp);
  const bd::ShearSums local = bd::sample_shear(particles, static_cast<std::size_t>(atom->nlocal), contacts);
  bd::ShearSums global;
  MPI_Allreduce(local.data(), global.data(), static_cast<int>(bd::ShearSums::kSize), MPI_DOUBLE, MPI_SUM, world);
  const double volume = domain->xprd * domain->yprd * domain->zprd;
  const bd::ShearSample sample = bd::reduce_shear(global, volume);
  sampled_particles = sample.particles;
  recorder.add(sample, update->ntimestep);
  if (recorder.args().lifetimes) track_lifetimes();

  const auto &id = recorder.args().coord_id;
  if (!id.empty()) {
    Compute *c = modify->compute[modify->find_compute(id.c_str())];
    modify->clearstep_compute();
    if (c->invoked_vector != update->ntimestep) c->compute_vector();
    recorder.add_coordination(c->vector, c->size_vector);
    modify->addstep_compute(update->ntimestep + nevery);
  }
}

double FixBagnoldShear::compute_vector(int i)
{
  return BagnoldAdapter::parse_or_fail(lmp, [&] { return recorder.vector(i); });
}

void FixBagnoldShear::post_run()
{
  const std::string &file = recorder.args().file;
  if (file.empty()) return;
  double tc = 0.0;
  BagnoldAdapter::equal_variable(lmp, "bagnold_tc", tc);
  int written = 1;
  std::string why;
  if (comm->me == 0) {
    recorder.add_lifetimes(lifetimes.lifetimes(), lifetimes.births());
    lifetimes.clear_lifetimes();
    const std::string text = BagnoldAdapter::parse_or_fail(lmp, [&] { return recorder.json(update->dt, tc); });
    written = bd::write_file_atomically(file, text, why) ? 1 : 0;
  }
  MPI_Bcast(&written, 1, MPI_INT, 0, world);
  if (!written) BagnoldAdapter::fail(lmp, style_name + ": cannot write file = " + file + (why.empty() ? "" : " (" + why + ")"));
}
