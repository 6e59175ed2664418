#pragma once
// Where the command finds what it did not build into itself: the inputs/
// folder (decks, presets), the figure script and the engine executables.
// Compiled-in paths of the build tree come first; environment variables
// override them where a user may point elsewhere.
#include <string>

namespace bagnold::apps {

// The source tree's inputs/ (BAGNOLD_INPUTS_DIR when compiled in, else ./inputs).
std::string inputs_dir();
// $BAGNOLD_INPUTS_DIR/presets, else inputs_dir()/presets.
std::string presets_dir();
// $BAGNOLD_PLOTS_DIR/figures.py, else the source tree's analysis/plots/figures.py.
std::string default_plots_script();

// The engine executables: $BAGNOLD_LMP / $BAGNOLD_LIGGGHTS, else the build's
// own, else one beside this executable (or in the build tree's plugin/), else
// the bare name (looked up on PATH when run).
std::string default_lmp();
std::string default_liggghts_executable();

}  // namespace bagnold::apps
