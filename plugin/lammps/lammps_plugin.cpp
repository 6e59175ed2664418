// bagnold_plugin_styles.so: the bagnold/ styles for a LAMMPS built with the
// PLUGIN package. `plugin load /path/bagnold_plugin.so` (docs/styles/README.md)
// opens plugin_loader.cpp's library, which checks the LAMMPS version and then
// calls bagnold_plugin_register() here with LAMMPS itself, its own dlopen()
// handle and LAMMPS' registration callback (PLUGIN/plugin.cpp: plugin_load,
// plugin_register). Each style is handed over as a lammpsplugin_t, as in
// LAMMPS' examples/plugins. The styles are the ones bagnold-lmp compiles in.
#include "lammpsplugin.h"
#include "register_styles.h"
#include "version.h"

using namespace LAMMPS_NS;

extern "C" __attribute__((visibility("default"))) void bagnold_plugin_register(void *lmp, void *handle,
                                                                               void *regfunc)
{
  auto register_style = reinterpret_cast<lammpsplugin_regfunc>(regfunc);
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
