# Tests that drive bagnold-lmp. Without LAMMPS_EXCEPTIONS an error ends the
# process, so every test runs bagnold-lmp as a subprocess and reads its output.
bagnold_add_gtest(lammps_tests
  SOURCES lmp_runner.cpp collision_measure.cpp test_collision.cpp test_styles.cpp test_continuation.cpp test_restart.cpp
          test_collision_rate.cpp
  LIBS bagnold::diagnostics bagnold::theory nlohmann_json::nlohmann_json
  LABELS lammps
  TIMEOUT 900)
target_compile_definitions(lammps_tests PRIVATE
  BAGNOLD_LMP="$<TARGET_FILE:bagnold-lmp>" BAGNOLD_DECKS="${CMAKE_CURRENT_SOURCE_DIR}/decks"
  BAGNOLD_INPUTS="${PROJECT_SOURCE_DIR}/inputs")
add_dependencies(lammps_tests bagnold-lmp)

# `bagnold chute` end to end (the quick preset takes minutes): labels lammps
# and slow. Registered with add_test: through gtest_discover_tests (and so
# bagnold_add_gtest) a two-label list reaches set_tests_properties split into
# separate arguments ("LABELS lammps slow"), which drops the slow label.
add_executable(lammps_chute_tests lmp_runner.cpp test_chute.cpp)
target_link_libraries(lammps_chute_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_compile_definitions(lammps_chute_tests PRIVATE
  BAGNOLD_LMP="$<TARGET_FILE:bagnold-lmp>" BAGNOLD_CLI="$<TARGET_FILE:bagnold>")
bagnold_warnings(lammps_chute_tests)
add_dependencies(lammps_chute_tests bagnold-lmp bagnold)
add_test(NAME ChuteCommand.QuickPresetIsSteadyAndBalancesMomentum
         COMMAND lammps_chute_tests --gtest_filter=ChuteCommand.QuickPresetIsSteadyAndBalancesMomentum)
set_tests_properties(ChuteCommand.QuickPresetIsSteadyAndBalancesMomentum PROPERTIES LABELS "lammps;slow" TIMEOUT 3600)
add_test(NAME ChuteCommand.BadArgumentsAreUsageErrors
         COMMAND lammps_chute_tests --gtest_filter=ChuteCommand.BadArgumentsAreUsageErrors)
set_tests_properties(ChuteCommand.BadArgumentsAreUsageErrors PROPERTIES LABELS "lammps" TIMEOUT 120)

# The loadable plugin, loaded by a stand-in for LAMMPS' `plugin load` (Debian's
# LAMMPS has no PLUGIN package) and compared with bagnold-lmp (test_plugin.cpp).
if(TARGET bagnold_plugin)
  find_package(MPI REQUIRED COMPONENTS CXX)
  find_package(LAMMPS REQUIRED CONFIG)
  add_executable(bagnold-plugin-host plugin_host.cpp)
  bagnold_engine_sanitize(bagnold-plugin-host)
  target_include_directories(bagnold-plugin-host BEFORE PRIVATE "${BAGNOLD_LAMMPS_SOURCE_DIR}")
  target_link_libraries(bagnold-plugin-host PRIVATE LAMMPS::lammps MPI::MPI_CXX ${CMAKE_DL_LIBS})
  target_compile_definitions(bagnold-plugin-host PRIVATE LAMMPS_SMALLBIG)
  bagnold_add_gtest(lammps_plugin_tests
    SOURCES lmp_runner.cpp test_plugin.cpp
    LABELS lammps
    TIMEOUT 300)
  target_compile_definitions(lammps_plugin_tests PRIVATE
    BAGNOLD_LMP="$<TARGET_FILE:bagnold-lmp>" BAGNOLD_DECKS="${CMAKE_CURRENT_SOURCE_DIR}/decks"
    BAGNOLD_PLUGIN_HOST="$<TARGET_FILE:bagnold-plugin-host>" BAGNOLD_PLUGIN_SO="$<TARGET_FILE:bagnold_plugin>")
  add_dependencies(lammps_plugin_tests bagnold-lmp bagnold-plugin-host bagnold_plugin)
endif()

# DE extremes (docs/accuracy.md "DE: the extremes"): the two-sphere
# e_t = -1/+1 cases take seconds (lammps); the chutes about a minute each
# (lammps;slow). add_test per case for the two-label list (see above).
add_executable(lammps_extremes_tests lmp_runner.cpp collision_measure.cpp test_chute_extremes.cpp)
target_link_libraries(lammps_extremes_tests PRIVATE bagnold::diagnostics bagnold::theory nlohmann_json::nlohmann_json
                      GTest::gtest GTest::gtest_main)
target_compile_definitions(lammps_extremes_tests PRIVATE
  BAGNOLD_LMP="$<TARGET_FILE:bagnold-lmp>" BAGNOLD_DECKS="${CMAKE_CURRENT_SOURCE_DIR}/decks"
  BAGNOLD_INPUTS="${PROJECT_SOURCE_DIR}/inputs")
bagnold_warnings(lammps_extremes_tests)
add_dependencies(lammps_extremes_tests bagnold-lmp)
foreach(case SmoothSpheresKeepTheirTangentialVelocity PerfectlyRoughSpheresReverseTheirTangentialVelocity)
  add_test(NAME DeExtremes.${case} COMMAND lammps_extremes_tests --gtest_filter=DeExtremes.${case})
  set_tests_properties(DeExtremes.${case} PROPERTIES LABELS "lammps" TIMEOUT 300)
endforeach()
foreach(case ChuteBelowReposeStops ChuteAboveSteadyRangeAccelerates StiffChuteIsStableOverAMillionSteps)
  add_test(NAME DeExtremes.${case} COMMAND lammps_extremes_tests --gtest_filter=DeExtremes.${case})
  set_tests_properties(DeExtremes.${case} PROPERTIES LABELS "lammps;slow" TIMEOUT 3600)
endforeach()

bagnold_sanitize_tests()
