// bagnold-liggghts: LIGGGHTS' own `liggghts` (same command line, same MPI
// behaviour) with the bagnold/ styles registered at start-up, the LIGGGHTS
// twin of bagnold-lmp. Output to screen is unbuffered so that the message of
// an error->all is not lost when LIGGGHTS ends the job with MPI_Abort.
#include <mpi.h>

#include <csignal>
#include <cstdio>

#include "input.h"
#include "lammps.h"
#include "liggghts_adapter.h"
#include "register_styles.h"
#include "signal_handling.h"

int main(int argc, char **argv)
{
  std::signal(SIGINT, LAMMPS_NS::SignalHandler::int_handler);
  std::signal(SIGTERM, LAMMPS_NS::SignalHandler::int_handler);
  std::signal(SIGUSR1, LAMMPS_NS::SignalHandler::usr1_handler);
  std::setvbuf(stdout, nullptr, _IONBF, 0);

  MPI_Init(&argc, &argv);
  auto *lmp = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
  if (lmp->screen && lmp->screen != stdout) std::setvbuf(lmp->screen, nullptr, _IONBF, 0);
  LAMMPS_NS::bagnold_register_styles(lmp);
  lmp->input->file();
  LAMMPS_NS::BagnoldAdapter::release(lmp);
  delete lmp;
  MPI_Finalize();
  return 0;
}
