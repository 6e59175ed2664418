#pragma once
// `bagnold chute --engine liggghts`: the LIGGGHTS route of one chute run.
//
// inputs/liggghts/chute.liggghts takes the same -var names as
// inputs/lammps/chute.lmp and its fix bagnold/slab writes the same JSON
// (diagnostics slab_json), so cmd_chute.cpp runs it exactly like the LAMMPS
// deck: only the executable, the deck, the seed variables and the log name
// differ. These helpers supply those differences; nothing else changes, so
// the result file and the JSON keys are identical for both engines.
#include <string>
#include <utility>
#include <vector>

#include "locations.hpp"

namespace bagnold::apps {

using DeckVars = std::vector<std::pair<std::string, std::string>>;

struct ChuteEngine {
  std::string name;        // "lammps" or "liggghts" (the result file's `engine` parameter)
  std::string executable;  // bagnold-lmp / bagnold-liggghts
  std::string deck;        // inputs/<engine>/chute.*
  std::string log_file;    // -log name in the run directory
};

// inputs/liggghts/chute.liggghts (BAGNOLD_INPUTS_DIR when compiled in).
std::string default_liggghts_deck();
// The LIGGGHTS engine with its defaults (empty arguments: use the defaults).
ChuteEngine liggghts_engine(const std::string& executable = "", const std::string& deck = "");

// Smallest prime > max(n, 10000): LIGGGHTS' random generators accept only
// primes above 10000.
long prime_seed_above(long n);

// The LAMMPS deck's variables translated for chute.liggghts: every name is
// passed through unchanged except `seed`, which becomes the five distinct
// prime seeds of the LIGGGHTS deck (seed_base, seed_flow, seed_vel,
// seed_vel_y, seed_vel_z), derived deterministically from it.
DeckVars liggghts_chute_vars(const DeckVars& lammps_vars);

}  // namespace bagnold::apps
