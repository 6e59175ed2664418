cmake_minimum_required(VERSION 3.20)
project(bagnold VERSION 0.1.0 DESCRIPTION "Kinetic theory vs dense granular flow: LAMMPS styles, event-driven engine, harness" LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

string(COMPARE EQUAL "${CMAKE_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}" BAGNOLD_TOP_LEVEL)
option(BAGNOLD_BUILD_TESTS "Build the GoogleTest suite" ${BAGNOLD_TOP_LEVEL})
option(BAGNOLD_BUILD_BENCH "Build the bench/ programs" ${BAGNOLD_TOP_LEVEL})
option(BAGNOLD_BUILD_LAMMPS "Build the LAMMPS styles: bagnold-lmp (and bagnold_plugin.so)" ON)
option(BAGNOLD_BUILD_LIGGGHTS "Build the LIGGGHTS adapter bagnold-liggghts" ON)

include(BagnoldWarnings)
include(BagnoldSanitize)
include(BagnoldLibrary)
include(GNUInstallDirs)

find_package(HDF5 REQUIRED COMPONENTS C)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt 9 REQUIRED)
find_package(tomlplusplus 3 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# Rooms, in dependency order (docs/design.md): schema and theory <- analysis
# <- apps; eventdriven depends on schema only; diagnostics on schema and
# theory; plugin (the engines' styles) on diagnostics.
add_subdirectory(schema)
add_subdirectory(theory)
add_subdirectory(eventdriven)
add_subdirectory(diagnostics)
add_subdirectory(analysis)
if(BAGNOLD_BUILD_LAMMPS OR BAGNOLD_BUILD_LIGGGHTS)
  add_subdirectory(plugin)
endif()
add_subdirectory(apps)

if(BAGNOLD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
elseif(BAGNOLD_FUZZ)
  # The fuzzers alone (no GoogleTest suite): tests/fuzz.
  add_subdirectory(tests/fuzz)
endif()
if(BAGNOLD_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# Installed for other projects: the rooms' libraries and headers, found with
# find_package(bagnold) as bagnold::schema, bagnold::theory, bagnold::ed,
# bagnold::diagnostics and bagnold::analysis.
include(CMakePackageConfigHelpers)
install(TARGETS bagnold_schema bagnold_theory bagnold_ed bagnold_diagnostics bagnold_analysis
        EXPORT bagnoldTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(room schema theory eventdriven diagnostics analysis)
  install(DIRECTORY ${room}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
install(EXPORT bagnoldTargets NAMESPACE bagnold:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/bagnold)
configure_package_config_file(cmake/bagnoldConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/bagnoldConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/bagnold)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/bagnoldConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/bagnoldConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/bagnoldConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/bagnold)
