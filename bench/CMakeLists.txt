# bench: timing programs (not run by ctest).
# bench_ed: collisions/s of the ED engine vs N and phi (docs/performance.md).
add_executable(bench_ed bench_ed.cpp)
target_link_libraries(bench_ed PRIVATE bagnold::ed)
bagnold_warnings(bench_ed)
