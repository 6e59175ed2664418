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
option(BAGNOLD_BUILD_PLUGIN "Build the LAMMPS styles and bagnold-lmp" ON)
option(BAGNOLD_BUILD_LIGGGHTS "Build the LIGGGHTS adapter bagnold-liggghts" ON)

include(BagnoldWarnings)
include(GNUInstallDirs)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt 9 REQUIRED)

# Rooms, in dependency order (shared/DESIGN.md): theory <- analysis <- apps;
# eventdriven stands alone; plugin depends on theory only.
add_subdirectory(theory)
add_subdirectory(eventdriven)
add_subdirectory(analysis)
if(BAGNOLD_BUILD_PLUGIN)
  add_subdirectory(plugin)
endif()
add_subdirectory(apps)

if(BAGNOLD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BAGNOLD_BUILD_BENCH)
  add_subdirectory(bench)
endif()
