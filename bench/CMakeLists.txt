# bench: timing programs (not run by ctest).
# bench_ed: collisions/s of the ED engine vs N and phi (docs/performance.md).
add_executable(bench_ed bench_ed.cpp)
target_link_libraries(bench_ed PRIVATE bagnold::ed)
bagnold_warnings(bench_ed)
# de_timestep_binary: binary e_n, e_t and elastic energy error vs dt (docs/accuracy.md).
if(TARGET bagnold::diagnostics)
  add_executable(de_timestep_binary de_timestep_binary.cpp)
  target_link_libraries(de_timestep_binary PRIVATE bagnold::diagnostics bagnold::theory)
  bagnold_warnings(de_timestep_binary)
endif()
