# GoogleTest suites, one executable per room. Labels (ctest -L / -LE):
#   unit      fast, no external engine
#   ed        event-driven engine physics (seconds to a few minutes)
#   lammps    drives bagnold-lmp (needs the plugin build)
#   liggghts  drives bagnold-liggghts
#   slow      long runs, skipped by the default suite (ctest -LE slow)
find_package(GTest REQUIRED)
include(GoogleTest)

# Under BAGNOLD_SANITIZE every test runs with the sanitizers' options: stop at
# the first report, leak detection on, the leaks of OpenMPI and LAMMPS that are
# not ours suppressed (tests/sanitize/lsan.supp, one reason a line). The
# programs a test starts (bagnold, bagnold-lmp, bagnold-liggghts) inherit them.
# The sanitized code runs ~2-3x slower: timeouts scale by BAGNOLD_TIMEOUT_SCALE.
set(BAGNOLD_TEST_ENV "")
set(BAGNOLD_TIMEOUT_SCALE 1)
if(BAGNOLD_SANITIZE)
  set(BAGNOLD_TEST_ENV
    "ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:abort_on_error=0:detect_stack_use_after_return=0"
    "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1"
    "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitize/lsan.supp:print_suppressions=0"
    # OpenMPI unloads its components at MPI_Finalize; kept loaded, their frames
    # in a leak's stack are named (lsan.supp matches by library).
    "OMPI_MCA_mca_base_component_disable_dlclose=1")
  set(BAGNOLD_TIMEOUT_SCALE 4)
endif()

# bagnold_sanitize_tests(): the tests of the calling directory registered with
# add_test (scripts, gtest filters, the fuzz corpus replay) get the
# sanitizers' environment and scaled timeouts; the discovered gtest cases
# carry theirs (bagnold_add_gtest). Called at the end of each tests/ CMakeLists
# (CMake 3.25 sets test properties of the current directory only).
function(bagnold_sanitize_tests)
  if(NOT BAGNOLD_SANITIZE)
    return()
  endif()
  get_property(tests DIRECTORY PROPERTY TESTS)
  foreach(t IN LISTS tests)
    get_test_property(${t} TIMEOUT timeout)
    if(timeout)
      math(EXPR timeout "${timeout} * ${BAGNOLD_TIMEOUT_SCALE}")
      set_tests_properties(${t} PROPERTIES TIMEOUT ${timeout})
    endif()
    set_property(TEST ${t} APPEND PROPERTY ENVIRONMENT ${BAGNOLD_TEST_ENV})
  endforeach()
endfunction()

# bagnold_add_gtest(NAME SOURCES ... LIBS ... LABELS ... [TIMEOUT s])
# One executable; every TEST() becomes its own ctest entry carrying LABELS.
function(bagnold_add_gtest name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    BAGNOLD_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BAGNOLD_BINARY_DIR="${PROJECT_BINARY_DIR}")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  bagnold_warnings(${name})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  if(BAGNOLD_TEST_ENV)
    # gtest_discover_tests splits a list-valued ENVIRONMENT into separate
    # properties; run through `cmake -E env` instead (discovery included).
    set_property(TARGET ${name} PROPERTY CROSSCOMPILING_EMULATOR ${CMAKE_COMMAND} -E env ${BAGNOLD_TEST_ENV})
  endif()
  list(LENGTH T_LABELS n_labels)
  if(n_labels GREATER 1)
    # gtest_discover_tests splits a list-valued property into separate
    # arguments (a test labelled "lammps;slow" got only "lammps"); scanning
    # the sources keeps the whole list.
    gtest_add_tests(TARGET ${name} SOURCES ${T_SOURCES} TEST_LIST discovered)
    set_tests_properties(${discovered} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT})
  else()
    # (the gtest_add_tests cases above are scaled by bagnold_sanitize_tests)
    math(EXPR T_TIMEOUT "${T_TIMEOUT} * ${BAGNOLD_TIMEOUT_SCALE}")
    gtest_discover_tests(${name} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT}
                         DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

bagnold_add_gtest(schema_tests
  SOURCES schema/test_schema.cpp schema/test_atomic_file.cpp schema/test_blocking.cpp
  LIBS bagnold::schema
  LABELS unit)

bagnold_add_gtest(theory_tests
  SOURCES theory/test_kinetic.cpp theory/test_pair_distribution.cpp theory/test_enskog.cpp
          theory/test_contact.cpp
  LIBS bagnold::theory
  LABELS unit)

# Event-driven engine (eventdriven/): collision rule, queue, invariants and
# physics against the literature. Whole suite ~2-3 min on 2 cores (Release).
bagnold_add_gtest(ed_tests
  SOURCES ed/test_collision_rule.cpp ed/test_event_queue.cpp ed/test_cell_grid.cpp ed/test_engine.cpp
          ed/test_equilibrium.cpp ed/test_cooling.cpp ed/test_shear.cpp ed/test_checkpoint.cpp
          ed/test_measurements.cpp ed/test_extremes.cpp ed/test_cooling_run.cpp ed/test_checkpoint_compat.cpp
  LIBS bagnold::ed
  LABELS ed
  TIMEOUT 300)

# The event-driven chute (eventdriven/chute_engine.hpp): closed forms of a
# bouncing sphere, the quartic root, energy, invariants, resume (~30 s).
bagnold_add_gtest(ed_chute_tests
  SOURCES ed/test_chute_engine.cpp
  LIBS bagnold::ed
  LABELS ed
  TIMEOUT 300)

# Command-line tests: run the built `bagnold` and check its output and exit codes.
add_subdirectory(cli)

# Fuzz harnesses of the readers of outside bytes; here their corpus replay (label fuzz).
add_subdirectory(fuzz)

bagnold_add_gtest(analysis_tests
  SOURCES analysis/test_result_file.cpp analysis/test_study.cpp analysis/test_seeds.cpp analysis/test_rheology.cpp
          analysis/test_shear_ruler.cpp analysis/test_steady.cpp
  LIBS bagnold::analysis hdf5::hdf5
  LABELS unit)
# The report's figures on a synthetic summary.h5: every axis labelled with units
# and >= 3 tick labels, error bars on every simulation series, one symbol and
# colour per angle (~6 s, Debian's matplotlib).
add_test(NAME analysis.figures_readable
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/analysis/figures_test.py
                 ${PROJECT_SOURCE_DIR}/analysis/plots/figures.py)
set_tests_properties(analysis.figures_readable PROPERTIES LABELS unit TIMEOUT 60)

# apps/: campaign bookkeeping without simulations.
bagnold_add_gtest(apps_tests
  SOURCES apps/test_campaign.cpp apps/test_process.cpp apps/test_chute_ed.cpp apps/test_until_steady.cpp
  LIBS bagnold::apps hdf5::hdf5
  LABELS unit)
target_compile_definitions(apps_tests PRIVATE BAGNOLD_INPUTS_DIR="${PROJECT_SOURCE_DIR}/inputs")

# Diagnostics (diagnostics/): engine-independent, hand-built particles and contacts.
bagnold_add_gtest(diagnostics_tests
  SOURCES diagnostics/test_contacts.cpp diagnostics/test_statistics.cpp diagnostics/test_slab.cpp
          diagnostics/test_verlet_collision.cpp diagnostics/test_shear.cpp
  LIBS bagnold::diagnostics bagnold::theory nlohmann_json::nlohmann_json
  LABELS unit)

# LAMMPS styles through bagnold-lmp (run as a subprocess, also under mpirun -np 2).
if(TARGET bagnold-lmp)
  add_subdirectory(plugin)
endif()

# LIGGGHTS adapter (plugin/liggghts): cross-engine static configuration,
# binary collisions, short chutes. Runs bagnold-liggghts (and bagnold-lmp when
# built) as subprocesses, under mpirun for the 2-rank cases.
if(TARGET bagnold-liggghts)
  if(TARGET bagnold-lmp)
    set(_bagnold_lmp_exe "$<TARGET_FILE:bagnold-lmp>")
  else()
    set(_bagnold_lmp_exe "")
  endif()
  bagnold_add_gtest(liggghts_tests
    SOURCES liggghts/test_liggghts.cpp
    LIBS nlohmann_json::nlohmann_json
    LABELS liggghts
    TIMEOUT 300)
  target_compile_definitions(liggghts_tests PRIVATE
    BAGNOLD_LIGGGHTS_EXE="$<TARGET_FILE:bagnold-liggghts>" BAGNOLD_LMP_EXE="${_bagnold_lmp_exe}")
  add_dependencies(liggghts_tests bagnold-liggghts)
  # The full quick-preset LIGGGHTS chute on 2 ranks (~2-5 min): slow only.
  add_test(NAME LiggghtsChuteDeck.QuickPresetTwoRanks_slow
           COMMAND liggghts_tests --gtest_filter=LiggghtsChuteDeck.DISABLED_QuickPresetTwoRanks
                   --gtest_also_run_disabled_tests)
  set_tests_properties(LiggghtsChuteDeck.QuickPresetTwoRanks_slow PROPERTIES LABELS "liggghts;slow" TIMEOUT 1200)
  bagnold_add_gtest(chute_liggghts_tests
    SOURCES liggghts/test_chute_liggghts.cpp
    LIBS bagnold::apps
    LABELS unit)
  target_compile_definitions(chute_liggghts_tests PRIVATE BAGNOLD_INPUTS_DIR="${PROJECT_SOURCE_DIR}/inputs")
  if(TARGET bagnold-lmp)
    add_dependencies(liggghts_tests bagnold-lmp)
  endif()
endif()

# The installed rooms found by a project outside the tree (find_package(bagnold)).
# The consumer is built with this build's compiler and sanitizer flags (its
# static bagnold libraries need the same runtime).
list(JOIN BAGNOLD_SANITIZE_FLAGS " " _consumer_flags)
add_test(NAME install.find_package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_BINARY_DIR}
                                           ${CMAKE_CXX_COMPILER} "${_consumer_flags}")
set_tests_properties(install.find_package PROPERTIES LABELS unit TIMEOUT 300)
# The build options' and build-lammps.sh's refusals of a bad value.
add_test(NAME install.build_option_refusals
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/build_option_refusals_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CXX_COMPILER})
set_tests_properties(install.build_option_refusals PROPERTIES LABELS unit TIMEOUT 120)

bagnold_sanitize_tests()
