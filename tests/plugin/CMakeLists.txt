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

# The loadable plugin in a real LAMMPS, two versions (test_plugin.cpp): `lmp`
# built with PLUGIN by scripts/build-lammps.sh from Debian's source of the
# installed version (against bagnold-lmp, bit for bit) and from trixie's
# LAMMPS 4 Feb 2025 (against bagnold-lmp to round-off and within errors), and
# each version's plugin refused by the other's LAMMPS. The tests find the lmp
# themselves ($BAGNOLD_PLUGIN_LMP, $BAGNOLD_PLUGIN_LMP_20250204, the tree the
# 2025 plugin was configured against, or build-lammps.sh --print) and skip
# where a LAMMPS or its plugin is not built (the 2025 plugin is built when
# configure finds that LAMMPS: plugin/lammps/CMakeLists.txt,
# BAGNOLD_PLUGIN_LAMMPS); .ci/run builds both and sets
# BAGNOLD_REQUIRE_PLUGIN_LMP=1 so that they run. Labels lammps and plugin
# (add_test per case for the two-label list, see above); Plugin.* are
# Debian's version, Plugin2025.* need LAMMPS 2025, PluginVersions.* both.
if(TARGET bagnold_plugin)
  get_property(_plugins GLOBAL PROPERTY BAGNOLD_LAMMPS_PLUGINS)
  get_property(_debian_date GLOBAL PROPERTY BAGNOLD_DEBIAN_LAMMPS_DATE)
  get_property(_debian_text GLOBAL PROPERTY BAGNOLD_DEBIAN_LAMMPS_TEXT)
  set(_so_2025 "")
  set(_lmp_2025 "")
  foreach(_p IN LISTS _plugins)
    string(REPLACE "|" ";" _p "${_p}")
    list(GET _p 0 _date)
    if(_date STREQUAL "20250204")
      list(GET _p 1 _target)
      list(GET _p 2 _lmp_2025)
      set(_so_2025 "$<TARGET_FILE:${_target}>")
      set(_target_2025 ${_target})
    endif()
  endforeach()
  add_executable(lammps_plugin_tests lmp_runner.cpp test_plugin.cpp)
  target_link_libraries(lammps_plugin_tests PRIVATE bagnold::analysis nlohmann_json::nlohmann_json GTest::gtest
                        GTest::gtest_main)
  target_compile_definitions(lammps_plugin_tests PRIVATE
    BAGNOLD_LMP="$<TARGET_FILE:bagnold-lmp>" BAGNOLD_DECKS="${CMAKE_CURRENT_SOURCE_DIR}/decks"
    BAGNOLD_INPUTS="${PROJECT_SOURCE_DIR}/inputs" BAGNOLD_PLUGIN_SO="$<TARGET_FILE:bagnold_plugin>"
    BAGNOLD_DEBIAN_LAMMPS_DATE=${_debian_date} BAGNOLD_DEBIAN_LAMMPS_TEXT="${_debian_text}"
    BAGNOLD_PLUGIN_SO_20250204="${_so_2025}" BAGNOLD_PLUGIN_LMP_20250204_HINT="${_lmp_2025}"
    BAGNOLD_BUILD_LAMMPS_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/build-lammps.sh")
  if(BAGNOLD_ASAN)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE _asan_runtime
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    target_compile_definitions(lammps_plugin_tests PRIVATE BAGNOLD_ASAN_RUNTIME="${_asan_runtime}")
  endif()
  bagnold_warnings(lammps_plugin_tests)
  add_dependencies(lammps_plugin_tests bagnold-lmp bagnold_plugin)
  if(_so_2025)
    add_dependencies(lammps_plugin_tests ${_target_2025})
  endif()
  # ctest name = gtest filter
  set(_cases
    "Plugin.PluginChute.SummaryEqualsBagnoldLmpBitForBit=Ranks/PluginChute.SummaryEqualsBagnoldLmpBitForBit/*"
    "Plugin.PluginStatic.ReloadedPluginGivesTheBuiltInResults=RanksAndNewton/PluginStatic.ReloadedPluginGivesTheBuiltInResults/Debian_*"
    "Plugin.PluginLmp.ShearHistoryAcrossRestart=Versions/PluginLmp.ShearHistoryAcrossRestart/Debian"
    "Plugin.PluginLmp.WithoutThePluginTheStylesAreUnknown=Versions/PluginLmp.WithoutThePluginTheStylesAreUnknown/Debian"
    "Plugin.PluginLmp.ABadPluginPathIsReported=Versions/PluginLmp.ABadPluginPathIsReported/Debian"
    "Plugin2025.PluginChuteAcrossVersions.Lammps2025AgreesWithBagnoldLmpWithinErrorsOn1And2Ranks=Lengths/PluginChuteAcrossVersions.Lammps2025AgreesWithBagnoldLmpWithinErrorsOn1And2Ranks/Short"
    "Plugin2025.PluginStatic.ReloadedPluginGivesTheBuiltInResults=RanksAndNewton/PluginStatic.ReloadedPluginGivesTheBuiltInResults/Lammps20250204_*"
    "Plugin2025.PluginLmp.ShearHistoryAcrossRestart=Versions/PluginLmp.ShearHistoryAcrossRestart/Lammps20250204"
    "Plugin2025.PluginLmp.WithoutThePluginTheStylesAreUnknown=Versions/PluginLmp.WithoutThePluginTheStylesAreUnknown/Lammps20250204"
    "Plugin2025.PluginLmp.ABadPluginPathIsReported=Versions/PluginLmp.ABadPluginPathIsReported/Lammps20250204"
    "PluginVersions.PluginMismatch.PluginOfDebianInLammps20250204=Versions/PluginMismatch.IsRefusedNamingBothVersions/PluginOfDebian_InLammps20250204"
    "PluginVersions.PluginMismatch.PluginOfLammps20250204InDebian=Versions/PluginMismatch.IsRefusedNamingBothVersions/PluginOfLammps20250204_InDebian")
  foreach(_case IN LISTS _cases)
    string(REGEX REPLACE "=.*" "" _name "${_case}")
    string(REGEX REPLACE "^[^=]*=" "" _filter "${_case}")
    add_test(NAME ${_name} COMMAND lammps_plugin_tests --gtest_filter=${_filter})
    set_tests_properties(${_name} PROPERTIES LABELS "lammps;plugin" TIMEOUT 900 SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
  endforeach()
  # The same comparison at the quick preset's lengths (80 + 60 tau): minutes, label slow.
  set(_name Plugin2025.PluginChuteAcrossVersions.QuickPresetLengthsAgreeWithinErrorsOn1And2Ranks)
  add_test(NAME ${_name} COMMAND lammps_plugin_tests
           --gtest_filter=Lengths/PluginChuteAcrossVersions.Lammps2025AgreesWithBagnoldLmpWithinErrorsOn1And2Ranks/QuickPreset)
  set_tests_properties(${_name} PROPERTIES LABELS "lammps;plugin;slow" TIMEOUT 3600
                       SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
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
