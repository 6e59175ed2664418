# bench: timing programs (not run by ctest; only their argument errors are tested).
# bench_ed: collisions/s of the ED engine vs N and phi (docs/performance.md).
add_executable(bench_ed bench_ed.cpp)
target_link_libraries(bench_ed PRIVATE bagnold::ed CLI11::CLI11)
bagnold_warnings(bench_ed)
# bench_ed_chute: collisions per CPU second of the ED chute, narrow and paper geometry.
add_executable(bench_ed_chute bench_ed_chute.cpp)
target_link_libraries(bench_ed_chute PRIVATE bagnold::ed CLI11::CLI11)
bagnold_warnings(bench_ed_chute)
# de_timestep_binary: binary e_n, e_t and elastic energy error vs dt (docs/accuracy.md).
if(TARGET bagnold::diagnostics)
  add_executable(de_timestep_binary de_timestep_binary.cpp)
  target_link_libraries(de_timestep_binary PRIVATE bagnold::diagnostics bagnold::theory)
  bagnold_warnings(de_timestep_binary)
endif()
# bench_ed's argument errors (the timings themselves are not tests): each bad
# value is refused with exit 2 and a message naming it, before any packing.
if(BAGNOLD_BUILD_TESTS)
  function(bench_ed_error_test name regex)
    add_test(NAME bench.${name} COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/expect.sh 2 ${regex} $<TARGET_FILE:bench_ed> ${ARGN})
    set_tests_properties(bench.${name} PROPERTIES LABELS unit TIMEOUT 30)
  endfunction()
  bench_ed_error_test(ed_rounds_zero "--rounds: Value 0 not in range 1 to 1000" --rounds 0)
  bench_ed_error_test(ed_warmup_strain_negative "--warmup-strain: Value -1 not in range 0" --warmup-strain -1)
  bench_ed_error_test(ed_rounds_text "--rounds.*two" --rounds two)
  bench_ed_error_test(ed_n_text "--n.*abc" --n 500,abc)
  bench_ed_error_test(ed_n_small "--n: Value 10 not in range 64 to" --n 500,10)
  bench_ed_error_test(ed_collisions_zero "--collisions: must be > 0, got 0" --collisions 0)
  bench_ed_error_test(ed_queue_unknown "--queue: heap not in \\{tree,linear\\}" --queue heap)
  bench_ed_error_test(ed_flag_unknown "not expected:.*--fast" --fast 1)
  bench_ed_error_test(ed_flag_no_value "--rounds: 1 required INT.* missing" --rounds)
  # The A/B script without its five arguments: its usage, exit 2.
  add_test(NAME bench.ab_ed_usage
           COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/expect.sh 2 "usage: .*ab_ed.sh OLD NEW ROUNDS N CASE"
                   ${PROJECT_SOURCE_DIR}/bench/ab_ed.sh $<TARGET_FILE:bench_ed> $<TARGET_FILE:bench_ed> 1)
  set_tests_properties(bench.ab_ed_usage PROPERTIES LABELS unit TIMEOUT 30)
endif()
