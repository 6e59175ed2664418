# analysis: result files, statistics, cross-route comparison. Depends on
# theory, HDF5 and Eigen; never on the engines.
# The commit is read at every build (not at configure time): see cmake/git_commit.cmake.
set(git_commit_cpp ${CMAKE_CURRENT_BINARY_DIR}/git_commit.cpp)
add_custom_target(bagnold_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${git_commit_cpp}
          -P ${PROJECT_SOURCE_DIR}/cmake/git_commit.cmake
  BYPRODUCTS ${git_commit_cpp}
  COMMENT "Recording the git commit")

add_library(bagnold_analysis
  src/result_file.cpp
  src/statistics.cpp
  src/study.cpp
  src/report.cpp
  ${git_commit_cpp})
add_dependencies(bagnold_analysis bagnold_git_commit)
add_library(bagnold::analysis ALIAS bagnold_analysis)
target_include_directories(bagnold_analysis PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(bagnold_analysis PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_link_libraries(bagnold_analysis PUBLIC bagnold::theory Eigen3::Eigen PRIVATE ${HDF5_C_LIBRARIES})
target_compile_definitions(bagnold_analysis PRIVATE ${HDF5_DEFINITIONS}
  BAGNOLD_VERSION="${PROJECT_VERSION}")
target_compile_features(bagnold_analysis PUBLIC cxx_std_17)
bagnold_warnings(bagnold_analysis)
