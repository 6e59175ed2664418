// bagnold_plugin.so: the bagnold/ styles for a LAMMPS built with the PLUGIN
// package (`plugin load /path/bagnold_plugin.so`, docs/styles/README.md).
// LAMMPS calls lammpsplugin_init() with itself, the dlopen() handle and its
// registration callback (PLUGIN/plugin.cpp: plugin_load, plugin_register);
// each style is handed over as a lammpsplugin_t, as in LAMMPS'
// examples/plugins. The styles are the ones bagnold-lmp compiles in.
#include <cstdio>

#include "lammpsplugin.h"
#include "library.h"
#include "register_styles.h"
#include "utils.h"
#include "version.h"

using namespace LAMMPS_NS;

extern "C" __attribute__((visibility("default"))) void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  auto register_style = reinterpret_cast<lammpsplugin_regfunc>(regfunc);
  // The styles use LAMMPS internals (the granular pair's members, the history
  // fix, neighbor requests) whose layout changes between versions, so a LAMMPS
  // of another version gets no styles rather than a crash. lammps_version() is
  // the C library interface: stable across versions, unlike the LAMMPS class.
  const int host = lammps_version(lmp);
  const int built = utils::date2num(LAMMPS_VERSION);
  if (host != built) {
    std::fprintf(stderr,
                 "bagnold_plugin.so: compiled against LAMMPS %s (%d) but loaded into LAMMPS %d; no bagnold/ style is "
                 "registered. Rebuild bagnold against the source of this LAMMPS (docs/styles/README.md)\n",
                 LAMMPS_VERSION, built, host);
    return;
  }
  // From here on LAMMPS' plugin registry owns the style maps' entries.
  bagnold_styles_loaded_as_plugin();
  for (const auto &s : bagnold_styles()) {
    lammpsplugin_t plugin{};
    plugin.version = LAMMPS_VERSION;
    plugin.style = bagnold_style_kind(s.kind);
    plugin.name = s.name;
    plugin.info = s.info;
    plugin.author = "bagnold project";
    // plugin_register() casts these back to the creator type of the style's kind.
    switch (s.kind) {
      case BagnoldStyle::command:
        plugin.creator.v1 = reinterpret_cast<lammpsplugin_factory1 *>(s.create_command);
        break;
      case BagnoldStyle::compute:
        plugin.creator.v2 = reinterpret_cast<lammpsplugin_factory2 *>(s.create_compute);
        break;
      case BagnoldStyle::fix: plugin.creator.v2 = reinterpret_cast<lammpsplugin_factory2 *>(s.create_fix); break;
    }
    plugin.handle = handle;
    (*register_style)(&plugin, lmp);
  }
}
