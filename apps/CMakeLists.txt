# The `bagnold` command line: one source file per subcommand.
add_executable(bagnold
  src/main.cpp
  src/cli_support.cpp
  src/cmd_theory.cpp
  src/cmd_contact.cpp
  src/cmd_chute.cpp
  src/chute_liggghts.cpp
  src/chute_deck.cpp
  src/cmd_ed.cpp
  src/cmd_report.cpp
  src/cmd_campaign.cpp
  src/campaign.cpp)
find_package(Threads REQUIRED)
target_link_libraries(bagnold PRIVATE Threads::Threads bagnold::theory bagnold::analysis bagnold::ed CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt tomlplusplus::tomlplusplus)
target_compile_definitions(bagnold PRIVATE BAGNOLD_VERSION="${PROJECT_VERSION}"
  BAGNOLD_INPUTS_DIR="${PROJECT_SOURCE_DIR}/inputs")
bagnold_warnings(bagnold)
install(TARGETS bagnold RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# bagnold chute runs the build's bagnold-lmp by default.
if(TARGET bagnold-lmp)
  target_compile_definitions(bagnold PRIVATE BAGNOLD_LMP_PATH="$<TARGET_FILE:bagnold-lmp>")
endif()
# bagnold chute --engine liggghts runs the build's bagnold-liggghts by default.
if(TARGET bagnold-liggghts)
  target_compile_definitions(bagnold PRIVATE BAGNOLD_LIGGGHTS_PATH="$<TARGET_FILE:bagnold-liggghts>")
endif()
