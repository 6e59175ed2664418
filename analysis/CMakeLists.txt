# analysis: result files, statistics, cross-route comparison. Depends on
# schema, theory and HDF5; never on the engines.
# The commit is read at every build (not at configure time): see cmake/git_commit.cmake.
set(git_commit_cpp ${CMAKE_CURRENT_BINARY_DIR}/git_commit.cpp)
add_custom_target(bagnold_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${git_commit_cpp}
          -P ${PROJECT_SOURCE_DIR}/cmake/git_commit.cmake
  BYPRODUCTS ${git_commit_cpp}
  COMMENT "Recording the git commit")

bagnold_library(analysis SOURCES src/result_file.cpp src/statistics.cpp src/study.cpp src/verdict.cpp src/matched_phi.cpp src/stiff_end.cpp src/like_for_like.cpp src/equal_i.cpp src/starts.cpp src/engine_check.cpp src/shear_ruler.cpp src/claims.cpp src/steady.cpp src/seeds.cpp src/report.cpp src/report_tables.cpp src/rheology.cpp ${git_commit_cpp})
add_dependencies(bagnold_analysis bagnold_git_commit)
target_link_libraries(bagnold_analysis PUBLIC bagnold::schema bagnold::theory PRIVATE hdf5::hdf5)
# Eigen (header-only) for the mu(I) and phi(I) fits and their covariance; never in a public header.
target_link_libraries(bagnold_analysis PRIVATE $<BUILD_INTERFACE:Eigen3::Eigen>)
target_compile_definitions(bagnold_analysis PRIVATE BAGNOLD_VERSION="${PROJECT_VERSION}")
