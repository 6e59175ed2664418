# plugin/: our LAMMPS styles for the two engines that run them.
#   styles/    the styles written once (fix bagnold/slab, compute bagnold/coord,
#              compute bagnold/forceratio, the bagnold/silbert start), compiled
#              by each engine against its own headers and adapter
#              (styles/bagnold_adapter.h); their arithmetic is the diagnostics room
#   lammps/    bagnold-lmp (Debian's LAMMPS has no PLUGIN package) and, where the
#              LAMMPS sources have lammpsplugin.h, bagnold_plugin.so
#   liggghts/  bagnold-liggghts, never linked with LAMMPS
# Each engine has its own option (BAGNOLD_BUILD_LAMMPS, BAGNOLD_BUILD_LIGGGHTS).
set(BAGNOLD_STYLES_DIR ${CMAKE_CURRENT_SOURCE_DIR}/styles)
set(BAGNOLD_STYLE_SOURCES
  ${BAGNOLD_STYLES_DIR}/bagnold_adapter.cpp
  ${BAGNOLD_STYLES_DIR}/bagnold_silbert_start.cpp
  ${BAGNOLD_STYLES_DIR}/compute_bagnold_contact_base.cpp
  ${BAGNOLD_STYLES_DIR}/compute_bagnold_coord.cpp
  ${BAGNOLD_STYLES_DIR}/compute_bagnold_forceratio.cpp
  ${BAGNOLD_STYLES_DIR}/fix_bagnold_slab.cpp)

if(BAGNOLD_BUILD_LAMMPS)
  add_subdirectory(lammps)
endif()
if(BAGNOLD_BUILD_LIGGGHTS)
  add_subdirectory(liggghts)
endif()
