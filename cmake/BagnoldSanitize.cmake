# BAGNOLD_SANITIZE=<list>: every target of the build, ours and the tests',
# compiled and linked with these sanitizers (comma- or semicolon-separated),
# stopping at the first report. Only the ones that run beside the
# uninstrumented OpenMPI, LAMMPS, LIGGGHTS and HDF5 libraries are offered.
set(BAGNOLD_SANITIZE "" CACHE STRING
    "Sanitizers for the whole build, e.g. address,undefined (valid: address, undefined, leak)")
set(BAGNOLD_SANITIZERS_VALID address undefined leak)
set(BAGNOLD_SANITIZE_FLAGS "")
set(BAGNOLD_ASAN OFF)
if(BAGNOLD_SANITIZE)
  string(REPLACE "," ";" _bagnold_sanitizers "${BAGNOLD_SANITIZE}")
  foreach(_s IN LISTS _bagnold_sanitizers)
    if(NOT _s IN_LIST BAGNOLD_SANITIZERS_VALID)
      list(JOIN BAGNOLD_SANITIZERS_VALID ", " _valid)
      message(FATAL_ERROR "BAGNOLD_SANITIZE='${BAGNOLD_SANITIZE}': '${_s}' is not a sanitizer of this build "
                          "(valid: ${_valid}; several comma-separated, e.g. -DBAGNOLD_SANITIZE=address,undefined)")
    endif()
  endforeach()
  if("address" IN_LIST _bagnold_sanitizers AND "leak" IN_LIST _bagnold_sanitizers)
    # AddressSanitizer already carries LeakSanitizer; naming both links two runtimes.
    list(REMOVE_ITEM _bagnold_sanitizers leak)
  endif()
  if("address" IN_LIST _bagnold_sanitizers)
    set(BAGNOLD_ASAN ON)
  endif()
  list(JOIN _bagnold_sanitizers "," _bagnold_sanitize_joined)
  set(BAGNOLD_SANITIZE_FLAGS -fsanitize=${_bagnold_sanitize_joined} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(${BAGNOLD_SANITIZE_FLAGS})
  add_link_options(${BAGNOLD_SANITIZE_FLAGS})
  message(STATUS "bagnold: sanitizers ${_bagnold_sanitize_joined} (${BAGNOLD_SANITIZE_FLAGS})")
endif()

# BAGNOLD_FUZZ=ON (clang only): the libFuzzer harnesses of tests/fuzz, built
# with -fsanitize=fuzzer. Without it the same harnesses are built with a
# replay main that runs the committed corpus (ctest -L fuzz).
option(BAGNOLD_FUZZ "Build the libFuzzer harnesses (clang; with BAGNOLD_SANITIZE=address,undefined)" OFF)
if(BAGNOLD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "BAGNOLD_FUZZ=ON needs clang (libFuzzer); CMAKE_CXX_COMPILER is "
                        "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER}. Configure with -DCMAKE_CXX_COMPILER=clang++-14 "
                        "-DCMAKE_C_COMPILER=clang-14, or leave BAGNOLD_FUZZ off (the corpus replay needs no fuzzer).")
  endif()
  # Coverage instrumentation everywhere, so the fuzzer sees our libraries' branches.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# bagnold_engine_sanitize(target): an executable that runs OpenMPI and an
# engine library gets the AddressSanitizer defaults of plugin/sanitize_options.cpp.
function(bagnold_engine_sanitize target)
  if(BAGNOLD_ASAN)
    target_sources(${target} PRIVATE ${PROJECT_SOURCE_DIR}/plugin/sanitize_options.cpp)
  endif()
endfunction()
