// bagnold-lmp: LAMMPS' own `lmp` (same command line, same MPI behaviour) with
// the bagnold/ styles registered. Debian's LAMMPS has no PLUGIN package, so
// the styles are compiled in and inserted into LAMMPS' style maps at start-up.
#include <mpi.h>

#include <cstdio>

#include "accelerator_kokkos.h"
#include "fmt/format.h"
#include "input.h"
#include "lammps.h"
#include "lmppython.h"
#include "register_styles.h"

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  MPI_Comm comm = MPI_COMM_WORLD;
  try {
    auto *lmp = new LAMMPS_NS::LAMMPS(argc, argv, comm);
    LAMMPS_NS::bagnold_register_styles(lmp);
    lmp->input->file();
    delete lmp;
  } catch (fmt::format_error &fe) {
    fprintf(stderr, "fmt::format_error: %s\n", fe.what());
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  LAMMPS_NS::KokkosLMP::finalize();
  LAMMPS_NS::Python::finalize();
  MPI_Barrier(comm);
  MPI_Finalize();
  return 0;
}
