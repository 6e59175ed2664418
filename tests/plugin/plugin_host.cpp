// A stand-in for LAMMPS' `plugin load` where LAMMPS has no PLUGIN package
// (Debian's): `bagnold-plugin-host [-plugin FILE] <lmp command line>` is
// LAMMPS' `lmp` that first loads FILE the way PLUGIN/plugin.cpp does
// (plugin_load: dlopen RTLD_NOW|RTLD_GLOBAL, dlsym "lammpsplugin_init", call it
// with the instance, the handle and a registration callback) and registers
// each style it hands over into this instance's style maps by its kind, as
// plugin_register() does for "command", "compute" and "fix". This program
// links LAMMPS only, none of the bagnold styles: whatever bagnold/ style a
// deck finds here came from FILE. Without -plugin nothing is loaded.
#include <dlfcn.h>
#include <mpi.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "input.h"
#include "lammps.h"
#include "lammpsplugin.h"
#include "modify.h"

using namespace LAMMPS_NS;

namespace {

int registered = 0;
// LAMMPS 29 Sep 2021 gives every rank screen = stdout (and prints on rank 0
// only); printing here on every rank would splice the other ranks' lines into
// rank 0's output, which the tests parse.
bool is_rank_zero = true;

void register_style(lammpsplugin_t *plugin, void *ptr)
{
  auto *lmp = static_cast<LAMMPS *>(ptr);
  const std::string kind = plugin->style;
  if (kind == "command")
    (*lmp->input->command_map)[plugin->name] = reinterpret_cast<Input::CommandCreator>(plugin->creator.v1);
  else if (kind == "compute")
    (*lmp->modify->compute_map)[plugin->name] = reinterpret_cast<Modify::ComputeCreator>(plugin->creator.v2);
  else if (kind == "fix")
    (*lmp->modify->fix_map)[plugin->name] = reinterpret_cast<Modify::FixCreator>(plugin->creator.v2);
  else {
    std::fprintf(stderr, "plugin host: style kind %s is not handled\n", plugin->style);
    return;
  }
  ++registered;
  if (lmp->screen && is_rank_zero)
    std::fprintf(lmp->screen, "Loading plugin: %s by %s (%s style %s, for LAMMPS %s)\n", plugin->info,
                 plugin->author, plugin->style, plugin->name, plugin->version);
}

}    // namespace

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  is_rank_zero = rank == 0;
  std::string plugin_file;
  std::vector<char *> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "-plugin") == 0 && i + 1 < argc) {
      plugin_file = argv[++i];
      continue;
    }
    args.push_back(argv[i]);
  }
  auto *lmp = new LAMMPS(static_cast<int>(args.size()), args.data(), MPI_COMM_WORLD);
  if (!plugin_file.empty()) {
    void *dso = dlopen(plugin_file.c_str(), RTLD_NOW | RTLD_GLOBAL);
    if (dso == nullptr) {
      std::fprintf(stderr, "plugin host: cannot open %s: %s\n", plugin_file.c_str(), dlerror());
      MPI_Abort(MPI_COMM_WORLD, 2);
    }
    void *init = dlsym(dso, "lammpsplugin_init");
    if (init == nullptr) {
      std::fprintf(stderr, "plugin host: %s has no lammpsplugin_init: %s\n", plugin_file.c_str(), dlerror());
      MPI_Abort(MPI_COMM_WORLD, 2);
    }
    (*reinterpret_cast<lammpsplugin_initfunc>(init))(lmp, dso, reinterpret_cast<void *>(&register_style));
    if (lmp->screen && is_rank_zero) std::fprintf(lmp->screen, "plugin host: %d styles registered\n", registered);
  }
  lmp->input->file();
  delete lmp;
  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Finalize();
  return 0;
}
