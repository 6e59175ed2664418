# plugin/lammps/: our styles compiled against Debian's LAMMPS into the
# `bagnold-lmp` executable and, where LAMMPS' plugin header is fetched,
# bagnold_plugin.so; and the same plugin against every other LAMMPS tree
# named in BAGNOLD_PLUGIN_LAMMPS (below).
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

include(BagnoldLammpsTree)

bagnold_lammps_tree_version("${BAGNOLD_LAMMPS_SOURCE_DIR}" _debian_lammps_date _debian_lammps_text)
set_property(GLOBAL PROPERTY BAGNOLD_DEBIAN_LAMMPS_DATE ${_debian_lammps_date})
set_property(GLOBAL PROPERTY BAGNOLD_DEBIAN_LAMMPS_TEXT "${_debian_lammps_text}")

# The LAMMPS styles of one LAMMPS source tree (its src/), as an object
# library: compiled once there for both bagnold-lmp and the loadable plugin.
# BAGNOLD_LAMMPS_DATE (YYYYMMDD of the tree's version.h) selects the few
# version-dependent calls (lammps_adapter.cpp).
function(bagnold_lammps_styles target src date sizes)
  add_library(${target} OBJECT
    register_styles.cpp
    lammps_adapter.cpp
    bagnold_silbert.cpp
    ${BAGNOLD_STYLES_DIR}/fix_bagnold_shear.cpp
    ${BAGNOLD_STYLE_SOURCES})
  # LAMMPS' own headers (with their bundled fmt) come first, so Debian's fmt 9 is never seen.
  target_include_directories(${target} BEFORE PUBLIC
    "${src}" "${src}/GRANULAR" "${CMAKE_CURRENT_SOURCE_DIR}" "${BAGNOLD_STYLES_DIR}")
  target_include_directories(${target} SYSTEM PUBLIC $<TARGET_PROPERTY:MPI::MPI_CXX,INTERFACE_INCLUDE_DIRECTORIES>)
  # As LAMMPS itself builds: no MPI C++ bindings, so the plugin needs only the C MPI of its host.
  target_compile_definitions(${target} PUBLIC LAMMPS_${sizes} OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX
                             BAGNOLD_LAMMPS_DATE=${date})
  target_link_libraries(${target} PUBLIC bagnold::diagnostics bagnold::theory)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wno-unused-parameter)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

# The loadable plugin of one styles library: bagnold_plugin.so (plugin_loader.cpp,
# LAMMPS' C interface only: checks the version) and bagnold_plugin_styles.so
# (the styles), side by side in `dir`. Neither links liblammps nor MPI: like
# LAMMPS' own examples/plugins, they take both from the LAMMPS that loads
# them, so exactly one copy of LAMMPS is in the process.
function(bagnold_lammps_plugin suffix styles src date text dir install_dir)
  add_library(bagnold_plugin_styles${suffix} MODULE lammps_plugin.cpp)
  target_link_libraries(bagnold_plugin_styles${suffix} PRIVATE ${styles})
  add_library(bagnold_plugin${suffix} MODULE plugin_loader.cpp)
  target_include_directories(bagnold_plugin${suffix} PRIVATE "${src}")
  target_compile_definitions(bagnold_plugin${suffix} PRIVATE BAGNOLD_LAMMPS_DATE=${date}
                             BAGNOLD_LAMMPS_VERSION_TEXT="${text}")
  target_link_libraries(bagnold_plugin${suffix} PRIVATE ${CMAKE_DL_LIBS})
  add_dependencies(bagnold_plugin${suffix} bagnold_plugin_styles${suffix})
  foreach(t bagnold_plugin${suffix} bagnold_plugin_styles${suffix})
    target_compile_options(${t} PRIVATE -Wall -Wextra -Wno-unused-parameter)
    string(REGEX REPLACE "_[0-9]+$" "" _name "${t}")
    set_target_properties(${t} PROPERTIES PREFIX "" OUTPUT_NAME ${_name} CXX_VISIBILITY_PRESET hidden
                                          LIBRARY_OUTPUT_DIRECTORY "${dir}")
    install(TARGETS ${t} LIBRARY DESTINATION ${install_dir})
  endforeach()
endfunction()

bagnold_lammps_styles(bagnold_lammps_styles "${BAGNOLD_LAMMPS_SOURCE_DIR}" ${_debian_lammps_date} SMALLBIG)
target_include_directories(bagnold_lammps_styles SYSTEM PUBLIC
  $<TARGET_PROPERTY:LAMMPS::lammps,INTERFACE_INCLUDE_DIRECTORIES>)

add_executable(bagnold-lmp main.cpp)
bagnold_engine_sanitize(bagnold-lmp)
target_link_libraries(bagnold-lmp PRIVATE bagnold_lammps_styles LAMMPS::lammps MPI::MPI_CXX)
target_compile_options(bagnold-lmp PRIVATE -Wall -Wextra -Wno-unused-parameter)
install(TARGETS bagnold-lmp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The loadable plugin (`plugin load bagnold_plugin.so` in a LAMMPS built with
# the PLUGIN package; docs/styles/README.md) of Debian's version. Built when
# LAMMPS' plugin header is among the fetched sources.
find_file(BAGNOLD_LAMMPSPLUGIN_HEADER lammpsplugin.h PATHS "${BAGNOLD_LAMMPS_SOURCE_DIR}" NO_DEFAULT_PATH)
option(BAGNOLD_BUILD_LAMMPS_PLUGIN "Build bagnold_plugin.so for LAMMPS' `plugin load` (needs lammpsplugin.h)" ON)
if(BAGNOLD_BUILD_LAMMPS_PLUGIN AND BAGNOLD_LAMMPSPLUGIN_HEADER)
  bagnold_lammps_plugin("" bagnold_lammps_styles "${BAGNOLD_LAMMPS_SOURCE_DIR}" ${_debian_lammps_date}
                        "${_debian_lammps_text}" "${CMAKE_CURRENT_BINARY_DIR}" ${CMAKE_INSTALL_LIBDIR}/bagnold)
  message(STATUS "bagnold plugin: building bagnold_plugin.so for LAMMPS ${_debian_lammps_text} "
                 "(header ${BAGNOLD_LAMMPSPLUGIN_HEADER})")
elseif(BAGNOLD_BUILD_LAMMPS_PLUGIN)
  message(STATUS "bagnold plugin: bagnold_plugin.so not built: lammpsplugin.h not found in "
                 "${BAGNOLD_LAMMPS_SOURCE_DIR} (bagnold-lmp carries the same styles)")
else()
  message(STATUS "bagnold plugin: bagnold_plugin.so not built (BAGNOLD_BUILD_LAMMPS_PLUGIN=OFF)")
endif()

# The plugin for other LAMMPS versions: one per tree in BAGNOLD_PLUGIN_LAMMPS,
# a LAMMPS CMake build tree (its CMakeCache.txt names the source and the
# build's settings, and its lmp is what the tests load the plugin into) or a
# source tree (the folder with src/, or src/ itself). "auto", the default,
# takes the LAMMPS builds scripts/build-lammps.sh made on this machine
# (build-lammps.sh --list) of a version other than Debian's; "" takes none.
# Each is built into plugin/lammps/lammps-<YYYYMMDD>/ and installed into
# lib/bagnold/lammps-<YYYYMMDD>/. The global property BAGNOLD_LAMMPS_PLUGINS
# lists them as <YYYYMMDD>|<loader target>|<lmp or "">, for the tests.
set(BAGNOLD_PLUGIN_LAMMPS "auto" CACHE STRING
    "LAMMPS source or build trees to build bagnold_plugin.so against besides Debian's (list; auto: scripts/build-lammps.sh's builds)")
set(_trees "${BAGNOLD_PLUGIN_LAMMPS}")
if(NOT BAGNOLD_BUILD_LAMMPS_PLUGIN)
  set(_trees "")
elseif(_trees STREQUAL "auto")
  set(_trees "")
  execute_process(COMMAND bash "${PROJECT_SOURCE_DIR}/scripts/build-lammps.sh" --list
                  OUTPUT_VARIABLE _builds OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  string(REPLACE "\n" ";" _builds "${_builds}")
  foreach(_line IN LISTS _builds)
    string(REGEX REPLACE "^[^ ]+ " "" _dir "${_line}")
    if(EXISTS "${_dir}/RECIPE" AND EXISTS "${_dir}/build/CMakeCache.txt")
      list(APPEND _trees "${_dir}/build")
    endif()
  endforeach()
  set(_auto TRUE)
else()
  set(_auto FALSE)
endif()
set_property(GLOBAL PROPERTY BAGNOLD_LAMMPS_PLUGINS "")
set(_dates "")
foreach(_tree IN LISTS _trees)
  bagnold_lammps_tree("${_tree}" _src _lmp _sizes)
  bagnold_lammps_tree_version("${_src}" _date _text)
  if(_date STREQUAL _debian_lammps_date)
    if(NOT _auto)
      message(STATUS "bagnold plugin: ${_tree} is LAMMPS ${_text}, Debian's version: its plugin is "
                     "plugin/lammps/bagnold_plugin.so")
    endif()
    continue()
  endif()
  if(_date IN_LIST _dates)
    message(FATAL_ERROR "BAGNOLD_PLUGIN_LAMMPS names two trees of LAMMPS ${_text} (${_date}); give one of them")
  endif()
  list(APPEND _dates ${_date})
  bagnold_lammps_styles(bagnold_lammps_styles_${_date} "${_src}" ${_date} ${_sizes})
  bagnold_lammps_plugin(_${_date} bagnold_lammps_styles_${_date} "${_src}" ${_date} "${_text}"
                        "${CMAKE_CURRENT_BINARY_DIR}/lammps-${_date}" ${CMAKE_INSTALL_LIBDIR}/bagnold/lammps-${_date})
  set_property(GLOBAL APPEND PROPERTY BAGNOLD_LAMMPS_PLUGINS "${_date}|bagnold_plugin_${_date}|${_lmp}")
  set(_lmp_note "")
  if(_lmp)
    set(_lmp_note "; lmp ${_lmp}")
  endif()
  message(STATUS "bagnold plugin: building lammps-${_date}/bagnold_plugin.so for LAMMPS ${_text} "
                 "(${_src}${_lmp_note})")
endforeach()
