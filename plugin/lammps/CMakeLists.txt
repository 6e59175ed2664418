# plugin/lammps/: our styles compiled against Debian's LAMMPS into the
# `bagnold-lmp` executable and, where LAMMPS' plugin header is fetched,
# bagnold_plugin.so.
#
# Debian's liblammps-dev ships only part of LAMMPS' headers (no bundled fmt
# v7, command.h, neigh_request.h, GRANULAR/*). The headers of exactly the
# installed version come from Debian's source package, fetched by
# scripts/setup.sh (cmake/fetch_lammps_source.sh) into .cache/lammps-src.
# They are read from there, never copied into the repository.

find_package(LAMMPS REQUIRED CONFIG)
find_package(MPI REQUIRED COMPONENTS CXX)

set(BAGNOLD_LAMMPS_SOURCE_DIR "${PROJECT_SOURCE_DIR}/.cache/lammps-src/src" CACHE PATH
    "LAMMPS source tree (src/) of exactly the installed liblammps-dev version")
get_filename_component(_lammps_src_root "${BAGNOLD_LAMMPS_SOURCE_DIR}" DIRECTORY)
if(NOT EXISTS "${BAGNOLD_LAMMPS_SOURCE_DIR}/fmt/format.h"
   OR NOT EXISTS "${BAGNOLD_LAMMPS_SOURCE_DIR}/command.h"
   OR NOT EXISTS "${BAGNOLD_LAMMPS_SOURCE_DIR}/GRANULAR/pair_gran_hooke_history.h")
  message(FATAL_ERROR
    "LAMMPS internal headers not found in BAGNOLD_LAMMPS_SOURCE_DIR=${BAGNOLD_LAMMPS_SOURCE_DIR}.\n"
    "Run scripts/setup.sh (it fetches Debian's lammps source package of the installed version), "
    "or configure with -DBAGNOLD_LAMMPS_SOURCE_DIR=<lammps-src>/src, or -DBAGNOLD_BUILD_LAMMPS=OFF.")
endif()
execute_process(COMMAND dpkg-query -W -f=\${Version} liblammps-dev
                OUTPUT_VARIABLE _lammps_installed_version RESULT_VARIABLE _dpkg_rc ERROR_QUIET)
if(EXISTS "${_lammps_src_root}/VERSION")
  file(STRINGS "${_lammps_src_root}/VERSION" _lammps_source_version LIMIT_COUNT 1)
else()
  set(_lammps_source_version "")
endif()
if(_dpkg_rc EQUAL 0 AND NOT _lammps_source_version STREQUAL _lammps_installed_version)
  message(FATAL_ERROR
    "LAMMPS headers in ${_lammps_src_root} are version '${_lammps_source_version}' but the installed "
    "liblammps-dev is '${_lammps_installed_version}'. Re-run scripts/setup.sh to fetch the matching source.")
endif()
message(STATUS "bagnold plugin: LAMMPS ${_lammps_installed_version}, headers from ${BAGNOLD_LAMMPS_SOURCE_DIR}")

# The LAMMPS styles, compiled once for both bagnold-lmp and the loadable plugin.
add_library(bagnold_lammps_styles OBJECT
  register_styles.cpp
  lammps_adapter.cpp
  bagnold_silbert.cpp
  ${BAGNOLD_STYLES_DIR}/fix_bagnold_shear.cpp
  ${BAGNOLD_STYLE_SOURCES})
# LAMMPS' own headers (with their bundled fmt v7) come first, so Debian's fmt 9 is never seen.
target_include_directories(bagnold_lammps_styles BEFORE PUBLIC
  "${BAGNOLD_LAMMPS_SOURCE_DIR}" "${BAGNOLD_LAMMPS_SOURCE_DIR}/GRANULAR" "${CMAKE_CURRENT_SOURCE_DIR}"
  "${BAGNOLD_STYLES_DIR}")
target_include_directories(bagnold_lammps_styles SYSTEM PUBLIC
  $<TARGET_PROPERTY:LAMMPS::lammps,INTERFACE_INCLUDE_DIRECTORIES>
  $<TARGET_PROPERTY:MPI::MPI_CXX,INTERFACE_INCLUDE_DIRECTORIES>)
# As LAMMPS itself builds: no MPI C++ bindings, so the plugin needs only the C MPI of its host.
target_compile_definitions(bagnold_lammps_styles PUBLIC LAMMPS_SMALLBIG OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
target_link_libraries(bagnold_lammps_styles PUBLIC bagnold::diagnostics bagnold::theory)
target_compile_options(bagnold_lammps_styles PRIVATE -Wall -Wextra -Wno-unused-parameter)
set_target_properties(bagnold_lammps_styles PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(bagnold-lmp main.cpp)
bagnold_engine_sanitize(bagnold-lmp)
target_link_libraries(bagnold-lmp PRIVATE bagnold_lammps_styles LAMMPS::lammps MPI::MPI_CXX)
target_compile_options(bagnold-lmp PRIVATE -Wall -Wextra -Wno-unused-parameter)
install(TARGETS bagnold-lmp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The loadable plugin (`plugin load bagnold_plugin.so` in a LAMMPS built with
# the PLUGIN package; docs/styles/README.md). Built when LAMMPS' plugin header
# is among the fetched sources. It links neither liblammps nor MPI: like
# LAMMPS' own examples/plugins, it takes both from the LAMMPS that loads it,
# so exactly one copy of LAMMPS is in the process.
find_file(BAGNOLD_LAMMPSPLUGIN_HEADER lammpsplugin.h PATHS "${BAGNOLD_LAMMPS_SOURCE_DIR}" NO_DEFAULT_PATH)
option(BAGNOLD_BUILD_LAMMPS_PLUGIN "Build bagnold_plugin.so for LAMMPS' `plugin load` (needs lammpsplugin.h)" ON)
if(BAGNOLD_BUILD_LAMMPS_PLUGIN AND BAGNOLD_LAMMPSPLUGIN_HEADER)
  add_library(bagnold_plugin MODULE lammps_plugin.cpp)
  target_link_libraries(bagnold_plugin PRIVATE bagnold_lammps_styles)
  target_compile_options(bagnold_plugin PRIVATE -Wall -Wextra -Wno-unused-parameter)
  set_target_properties(bagnold_plugin PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden)
  install(TARGETS bagnold_plugin LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/bagnold)
  message(STATUS "bagnold plugin: building bagnold_plugin.so (header ${BAGNOLD_LAMMPSPLUGIN_HEADER})")
elseif(BAGNOLD_BUILD_LAMMPS_PLUGIN)
  message(STATUS "bagnold plugin: bagnold_plugin.so not built: lammpsplugin.h not found in "
                 "${BAGNOLD_LAMMPS_SOURCE_DIR} (bagnold-lmp carries the same styles)")
else()
  message(STATUS "bagnold plugin: bagnold_plugin.so not built (BAGNOLD_BUILD_LAMMPS_PLUGIN=OFF)")
endif()

