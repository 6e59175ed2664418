# analysis: result files, statistics, cross-route comparison. Depends on
# theory, HDF5 and Eigen; never on the engines.
find_package(Git QUIET)
set(BAGNOLD_GIT_COMMIT "unknown")
if(GIT_FOUND AND EXISTS "${PROJECT_SOURCE_DIR}/.git")
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --abbrev=12
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE BAGNOLD_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()

add_library(bagnold_analysis
  src/result_file.cpp
  src/statistics.cpp
  src/study.cpp
  src/report.cpp)
add_library(bagnold::analysis ALIAS bagnold_analysis)
target_include_directories(bagnold_analysis PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(bagnold_analysis PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_link_libraries(bagnold_analysis PUBLIC bagnold::theory Eigen3::Eigen PRIVATE ${HDF5_C_LIBRARIES})
target_compile_definitions(bagnold_analysis PRIVATE ${HDF5_DEFINITIONS}
  BAGNOLD_VERSION="${PROJECT_VERSION}" BAGNOLD_GIT_COMMIT="${BAGNOLD_GIT_COMMIT}"
  BAGNOLD_PLOTS_DEFAULT="${CMAKE_CURRENT_SOURCE_DIR}/plots/figures.py")
target_compile_features(bagnold_analysis PUBLIC cxx_std_17)
bagnold_warnings(bagnold_analysis)
