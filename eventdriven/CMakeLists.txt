# eventdriven: the ED engines for rough inelastic hard spheres (docs/ed.md has the rooms).
# Depends on schema only (never on theory: engine and theory meet in apps/analysis).
bagnold_library(ed SOURCES
  src/core/event_queue.cpp src/core/checkpoint_file.cpp src/core/validation.cpp
  src/dynamics/gravity.cpp src/interactions/collision_rule.cpp
  src/sheared/engine.cpp src/sheared/engine_checkpoint.cpp src/sheared/engine_validate.cpp
  src/chute/chute_engine.cpp src/chute/chute_checkpoint.cpp
  src/measurements/measurements.cpp
  src/setup/initial_state.cpp src/setup/chute_start.cpp
  src/runs/run.cpp src/runs/cooling.cpp)
target_link_libraries(bagnold_ed PUBLIC bagnold::schema)
# Eigen (header-only) for the fits of g(r) and their covariance; never in a
# public header, so an installed bagnold::ed does not need it.
target_link_libraries(bagnold_ed PRIVATE $<BUILD_INTERFACE:Eigen3::Eigen>)
# The engine's hot loop: no position-independent code (it is never linked into a shared object).
set_target_properties(bagnold_ed PROPERTIES POSITION_INDEPENDENT_CODE OFF)
# The engine never reads errno: let sqrt inline without its error branch.
target_compile_options(bagnold_ed PRIVATE -fno-math-errno)
