# Fuzz harnesses of the readers of outside bytes (docs/errors.md "Sanitizers and fuzzing"):
# one LLVMFuzzerTestOneInput per reader. With BAGNOLD_FUZZ=ON (clang) each is
# a libFuzzer program fuzz_<name>; otherwise each is linked with
# replay_main.cpp and the test fuzz.<name> (label fuzz, in the default suite)
# replays the committed corpus corpus/<name>/ through it.

if(NOT BAGNOLD_FUZZ)
  add_library(bagnold_fuzz_replay STATIC replay_main.cpp)
  bagnold_warnings(bagnold_fuzz_replay)
endif()

# bagnold_fuzz_harness(NAME LIBS ...)
function(bagnold_fuzz_harness name)
  cmake_parse_arguments(F "" "" "LIBS" ${ARGN})
  if(BAGNOLD_FUZZ)
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_link_libraries(fuzz_${name} PRIVATE bagnold_fuzz_replay)
    add_test(NAME fuzz.${name} COMMAND fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 120)
  endif()
  target_link_libraries(fuzz_${name} PRIVATE ${F_LIBS})
  bagnold_warnings(fuzz_${name})
endfunction()

bagnold_fuzz_harness(ed_checkpoint LIBS bagnold::ed)
bagnold_fuzz_harness(ed_chute_checkpoint LIBS bagnold::apps)
bagnold_fuzz_harness(preset LIBS bagnold::apps)
bagnold_fuzz_harness(gc_table LIBS bagnold::theory bagnold::ed)
bagnold_fuzz_harness(style_args LIBS bagnold::diagnostics bagnold::ed)
bagnold_fuzz_harness(result_file LIBS bagnold::analysis bagnold::ed hdf5::hdf5)

# The checkpoint seeds (make_seeds.cpp), run by hand.
add_executable(fuzz_make_seeds EXCLUDE_FROM_ALL make_seeds.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE bagnold::apps)
bagnold_warnings(fuzz_make_seeds)

if(COMMAND bagnold_sanitize_tests)
  bagnold_sanitize_tests()
endif()
