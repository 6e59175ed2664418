# The `bagnold` command line: one source file per subcommand, in a library
# (bagnold_apps) that the executable and the tests link, so no test compiles
# the subcommands again.
add_library(bagnold_apps STATIC
  src/cli_support.cpp
  src/cmd_theory.cpp
  src/cmd_contact.cpp
  src/cmd_chute.cpp
  src/chute_de.cpp
  src/chute_state.cpp
  src/chute_dump.cpp
  src/chute_ed_run.cpp
  src/chute_until_steady.cpp
  src/chute_liggghts.cpp
  src/chute_ed.cpp
  src/chute_ed_measure.cpp
  src/chute_deck.cpp
  src/cmd_ed.cpp
  src/ed_output.cpp
  src/cmd_shear.cpp
  src/de_launch.cpp
  src/cmd_report.cpp
  src/cmd_campaign.cpp
  src/campaign.cpp
  src/campaign_estimate.cpp
  src/preset.cpp
  src/slurm.cpp
  src/process.cpp
  src/figures.cpp
  src/locations.cpp
  src/run_arguments.cpp)
add_library(bagnold::apps ALIAS bagnold_apps)
find_package(Threads REQUIRED)
target_include_directories(bagnold_apps PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(bagnold_apps PUBLIC Threads::Threads bagnold::theory bagnold::analysis bagnold::ed bagnold::diagnostics CLI11::CLI11
  nlohmann_json::nlohmann_json fmt::fmt tomlplusplus::tomlplusplus)
target_compile_definitions(bagnold_apps PRIVATE BAGNOLD_INPUTS_DIR="${PROJECT_SOURCE_DIR}/inputs"
  BAGNOLD_PLOTS_DEFAULT="${PROJECT_SOURCE_DIR}/analysis/plots/figures.py")
bagnold_warnings(bagnold_apps)
# bagnold chute runs the build's bagnold-lmp (and bagnold-liggghts) by default.
if(TARGET bagnold-lmp)
  target_compile_definitions(bagnold_apps PRIVATE BAGNOLD_LMP_PATH="$<TARGET_FILE:bagnold-lmp>")
endif()
if(TARGET bagnold-liggghts)
  target_compile_definitions(bagnold_apps PRIVATE BAGNOLD_LIGGGHTS_PATH="$<TARGET_FILE:bagnold-liggghts>")
endif()

add_executable(bagnold src/main.cpp)
target_link_libraries(bagnold PRIVATE bagnold::apps)
target_compile_definitions(bagnold PRIVATE BAGNOLD_VERSION="${PROJECT_VERSION}")
bagnold_warnings(bagnold)
install(TARGETS bagnold RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
