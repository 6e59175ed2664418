# Tests that drive bagnold-lmp. Without LAMMPS_EXCEPTIONS an error ends the
# process, so every test runs bagnold-lmp as a subprocess and reads its output.
bagnold_add_gtest(lammps_tests
  SOURCES lmp_runner.cpp test_collision.cpp test_styles.cpp
  LIBS bagnold::diagnostics bagnold::theory
  LABELS lammps
  TIMEOUT 900)
target_compile_definitions(lammps_tests PRIVATE
  BAGNOLD_LMP="$<TARGET_FILE:bagnold-lmp>" BAGNOLD_DECKS="${CMAKE_CURRENT_SOURCE_DIR}/decks"
  BAGNOLD_INPUTS="${PROJECT_SOURCE_DIR}/inputs")
add_dependencies(lammps_tests bagnold-lmp)

# `bagnold chute` end to end (the quick preset takes minutes: lammps;slow).
bagnold_add_gtest(lammps_chute_tests
  SOURCES lmp_runner.cpp test_chute.cpp
  LIBS nlohmann_json::nlohmann_json
  LABELS "lammps;slow"
  TIMEOUT 3600)
target_compile_definitions(lammps_chute_tests PRIVATE
  BAGNOLD_LMP="$<TARGET_FILE:bagnold-lmp>" BAGNOLD_CLI="$<TARGET_FILE:bagnold>")
add_dependencies(lammps_chute_tests bagnold-lmp bagnold)
