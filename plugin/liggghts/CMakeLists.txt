# plugin/liggghts/: the LIGGGHTS 3.8 adapter of the diagnostic core, compiled
# into `bagnold-liggghts` (LIGGGHTS' own `liggghts` with the bagnold/ styles
# registered). LIGGGHTS and LAMMPS both define namespace LAMMPS_NS, so this
# executable links libliggghts and the diagnostics only, never liblammps;
# nothing here includes a LAMMPS header or one from plugin/lammps/. The styles
# in plugin/styles/ (BAGNOLD_STYLE_SOURCES) are compiled here a second time,
# against LIGGGHTS' headers and liggghts_adapter.cpp. Builds without LAMMPS
# (-DBAGNOLD_BUILD_LAMMPS=OFF).
#
# Debian's libliggghts-dev ships the complete headers in /usr/include/liggghts.

find_path(BAGNOLD_LIGGGHTS_INCLUDE_DIR pair_gran.h PATHS /usr/include/liggghts NO_DEFAULT_PATH)
find_library(BAGNOLD_LIGGGHTS_LIBRARY NAMES liggghts)
find_package(MPI COMPONENTS CXX)

if(NOT BAGNOLD_LIGGGHTS_INCLUDE_DIR OR NOT BAGNOLD_LIGGGHTS_LIBRARY OR NOT MPI_CXX_FOUND)
  message(WARNING
    "bagnold-liggghts not built: LIGGGHTS headers (pair_gran.h: ${BAGNOLD_LIGGGHTS_INCLUDE_DIR}), "
    "library (${BAGNOLD_LIGGGHTS_LIBRARY}) or MPI not found. Install libliggghts-dev, or configure "
    "with -DBAGNOLD_BUILD_LIGGGHTS=OFF to silence this.")
  return()
endif()
message(STATUS "bagnold-liggghts: headers ${BAGNOLD_LIGGGHTS_INCLUDE_DIR}, library ${BAGNOLD_LIGGGHTS_LIBRARY}")

add_executable(bagnold-liggghts
  main.cpp
  register_styles.cpp
  liggghts_adapter.cpp
  bagnold_silbert.cpp
  ${BAGNOLD_STYLE_SOURCES})
bagnold_engine_sanitize(bagnold-liggghts)
target_include_directories(bagnold-liggghts BEFORE PRIVATE
  "${CMAKE_CURRENT_SOURCE_DIR}" "${BAGNOLD_STYLES_DIR}" "${BAGNOLD_LIGGGHTS_INCLUDE_DIR}")
target_link_libraries(bagnold-liggghts PRIVATE bagnold::diagnostics bagnold::theory
  "${BAGNOLD_LIGGGHTS_LIBRARY}" MPI::MPI_CXX)
# LIGGGHTS' headers predate C++17 idioms; their own warnings are not ours.
target_compile_options(bagnold-liggghts PRIVATE -Wall -Wextra -Wno-unused-parameter)
set_target_properties(bagnold-liggghts PROPERTIES BUILD_RPATH_USE_ORIGIN ON)
install(TARGETS bagnold-liggghts RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
