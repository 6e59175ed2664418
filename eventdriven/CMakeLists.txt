# eventdriven: the ED engine for rough inelastic hard spheres (shared/DESIGN.md).
# Depends on schema only (never on theory: engine and theory meet in apps/analysis).
bagnold_library(ed SOURCES src/chute_engine.cpp src/chute_start.cpp src/checkpoint_file.cpp src/gravity.cpp src/cooling.cpp src/engine.cpp src/engine_checkpoint.cpp src/event_queue.cpp src/initial_state.cpp
                           src/measurements.cpp src/run.cpp)
target_link_libraries(bagnold_ed PUBLIC bagnold::schema)
# Eigen (header-only) for the fits of g(r) and their covariance; never in a
# public header, so an installed bagnold::ed does not need it.
target_link_libraries(bagnold_ed PRIVATE $<BUILD_INTERFACE:Eigen3::Eigen>)
# The engine's hot loop: no position-independent code (it is never linked into a shared object).
set_target_properties(bagnold_ed PROPERTIES POSITION_INDEPENDENT_CODE OFF)
# The engine never reads errno: let sqrt inline without its error branch.
target_compile_options(bagnold_ed PRIVATE -fno-math-errno)
