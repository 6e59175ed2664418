// bagnold_plugin.so: what `plugin load` opens. It checks the version of the
// LAMMPS that loads it and only then opens the styles, bagnold_plugin_styles.so
// (lammps_plugin.cpp) from its own folder, which registers them.
//
// Why two files: LAMMPS opens a plugin with dlopen(RTLD_NOW | RTLD_GLOBAL), so
// every symbol a library needs from liblammps must exist there before any of
// its code runs. The styles need LAMMPS' C++ internals, whose symbols differ
// between versions: the bundled fmt's inline namespace (v7_lmp in LAMMPS 29
// Sep 2021, v10_lmp in 4 Feb 2025) is part of the names of Error::_all and
// utils::fmtargs_logmesg, and Error::all gained an argument, so each
// version's styles library needs symbols the other's liblammps lacks and
// would fail in dlopen, before a version check inside it could run. This file uses LAMMPS'
// C library interface only (lammps_version(), lammps_extract_setting()),
// which both versions export unchanged, so it loads into any LAMMPS with the
// PLUGIN package and can refuse a mismatch itself: nothing registered, a
// message that names both versions.
#include <dlfcn.h>

#include <cstdio>
#include <string>

#include "library.h"

#ifndef BAGNOLD_LAMMPS_DATE
#error "BAGNOLD_LAMMPS_DATE (the LAMMPS version compiled against, YYYYMMDD) is set by plugin/lammps/CMakeLists.txt"
#endif
#ifndef BAGNOLD_LAMMPS_VERSION_TEXT
#error "BAGNOLD_LAMMPS_VERSION_TEXT (LAMMPS_VERSION of that tree) is set by plugin/lammps/CMakeLists.txt"
#endif

namespace {

// "4 Feb 2025" from 20250204, as LAMMPS writes its version.
std::string version_text(int date)
{
  static const char *const months[] = {"Jan", "Feb", "Mar", "Apr", "May", "Jun",
                                       "Jul", "Aug", "Sep", "Oct", "Nov", "Dec"};
  const int month = date / 100 % 100;
  if (date < 19000101 || month < 1 || month > 12) return "of unknown date";
  return std::to_string(date % 100) + " " + months[month - 1] + " " + std::to_string(date / 10000);
}

// The folder of this library, with a trailing '/' ("" if unknown).
std::string own_folder()
{
  Dl_info info{};
  if (dladdr(reinterpret_cast<void *>(&version_text), &info) == 0 || info.dli_fname == nullptr) return "";
  const std::string path = info.dli_fname;
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? "" : path.substr(0, slash + 1);
}

}    // namespace

extern "C" __attribute__((visibility("default"))) void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  const bool rank0 = lammps_extract_setting(lmp, "world_rank") == 0;
  const int host = lammps_version(lmp);
  if (host != BAGNOLD_LAMMPS_DATE) {
    if (rank0)
      std::fprintf(stderr,
                   "bagnold_plugin.so: compiled against LAMMPS %s (%d) but loaded into LAMMPS %s (%d); no "
                   "bagnold/ style is registered. Rebuild bagnold against the source or build tree of this LAMMPS "
                   "(-D BAGNOLD_PLUGIN_LAMMPS=<tree>, docs/styles/README.md)\n",
                   BAGNOLD_LAMMPS_VERSION_TEXT, BAGNOLD_LAMMPS_DATE, version_text(host).c_str(), host);
    return;
  }
  const std::string styles = own_folder() + "bagnold_plugin_styles.so";
  // Kept open for the life of the process: the styles' creators stay in
  // LAMMPS' maps until `plugin unload` or `clear`, and a later `plugin load`
  // gets the same library back.
  dlerror();
  void *library = dlopen(styles.c_str(), RTLD_NOW | RTLD_LOCAL);
  void *entry = library ? dlsym(library, "bagnold_plugin_register") : nullptr;
  if (entry == nullptr) {
    const char *why = dlerror();
    if (rank0)
      std::fprintf(stderr, "bagnold_plugin.so: cannot load the styles %s (%s); no bagnold/ style is registered\n",
                   styles.c_str(), why ? why : "no bagnold_plugin_register");
    return;
  }
  // The styles register under this library's handle, the one LAMMPS closes
  // when the last of them is unloaded.
  reinterpret_cast<void (*)(void *, void *, void *)>(entry)(lmp, handle, regfunc);
}
