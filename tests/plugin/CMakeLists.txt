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

# Homogeneous shear of soft spheres (inputs/lammps/shear.lmp, fix bagnold/shear)
# through bagnold-lmp and `bagnold shear` (~3 min: 1/2 ranks, drift, dilute DE
# against ED, refusals).
bagnold_add_gtest(lammps_shear_tests
  SOURCES lmp_runner.cpp test_shear.cpp
  LIBS nlohmann_json::nlohmann_json
  LABELS lammps
  TIMEOUT 900)
target_compile_definitions(lammps_shear_tests PRIVATE
  BAGNOLD_LMP="$<TARGET_FILE:bagnold-lmp>" BAGNOLD_CLI="$<TARGET_FILE:bagnold>"
  BAGNOLD_DECKS="${CMAKE_CURRENT_SOURCE_DIR}/decks" BAGNOLD_INPUTS="${PROJECT_SOURCE_DIR}/inputs")
add_dependencies(lammps_shear_tests bagnold-lmp bagnold)

# The loadable plugin in a real LAMMPS: `lmp` built from Debian's source of the
# installed version with PLUGIN (scripts/build-lammps.sh), against bagnold-lmp
# (test_plugin.cpp). The tests find that lmp themselves ($BAGNOLD_PLUGIN_LMP or
# build-lammps.sh --print) and skip where it is not built; .ci/run builds it and
# sets BAGNOLD_REQUIRE_PLUGIN_LMP=1 so that they run. Labels lammps and plugin
# (add_test per case for the two-label list, see above).
if(TARGET bagnold_plugin)
  add_executable(lammps_plugin_tests lmp_runner.cpp test_plugin.cpp)
  target_link_libraries(lammps_plugin_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
  target_compile_definitions(lammps_plugin_tests PRIVATE
    BAGNOLD_LMP="$<TARGET_FILE:bagnold-lmp>" BAGNOLD_DECKS="${CMAKE_CURRENT_SOURCE_DIR}/decks"
    BAGNOLD_INPUTS="${PROJECT_SOURCE_DIR}/inputs" BAGNOLD_PLUGIN_SO="$<TARGET_FILE:bagnold_plugin>"
    BAGNOLD_BUILD_LAMMPS_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/build-lammps.sh")
  if(BAGNOLD_ASAN)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE _asan_runtime
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    target_compile_definitions(lammps_plugin_tests PRIVATE BAGNOLD_ASAN_RUNTIME="${_asan_runtime}")
  endif()
  bagnold_warnings(lammps_plugin_tests)
  add_dependencies(lammps_plugin_tests bagnold-lmp bagnold_plugin)
  foreach(case PluginChute/SummaryEqualsBagnoldLmpBitForBit PluginStatic/ReloadedPluginGivesTheBuiltInResults
               PluginLmp.ShearHistoryAcrossRestart PluginLmp.WithoutThePluginTheStylesAreUnknown
               PluginLmp.ABadPluginPathIsReported)
    string(REGEX REPLACE "[/.].*" "" _suite "${case}")
    string(REGEX REPLACE "^[^/.]*[/.]" "" _name "${case}")
    if(case MATCHES "/")
      set(_filter "*/${_suite}.${_name}/*")
    else()
      set(_filter "${_suite}.${_name}")
    endif()
    add_test(NAME Plugin.${_suite}.${_name} COMMAND lammps_plugin_tests --gtest_filter=${_filter})
    set_tests_properties(Plugin.${_suite}.${_name} PROPERTIES LABELS "lammps;plugin" TIMEOUT 900 SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
  endforeach()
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
