# eventdriven: the ED engine for rough inelastic hard spheres (shared/DESIGN.md).
# Depends on std only (never on theory: engine and theory meet in apps/analysis).
add_library(bagnold_ed
  src/cooling.cpp
  src/engine.cpp
  src/event_queue.cpp
  src/initial_state.cpp
  src/measurements.cpp
  src/run.cpp)
add_library(bagnold::ed ALIAS bagnold_ed)
target_include_directories(bagnold_ed PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(bagnold_ed PUBLIC cxx_std_17)
bagnold_warnings(bagnold_ed)
# The engine never reads errno: let sqrt inline without its error branch.
target_compile_options(bagnold_ed PRIVATE -fno-math-errno)
