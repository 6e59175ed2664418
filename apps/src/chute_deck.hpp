#pragma once
// The chute decks a campaign run uses, and their fingerprint: `bagnold chute`
// records the deck's fingerprint in the result file, and a campaign re-runs a
// "complete" chute whose deck has changed since (a result from an older deck
// is stale, not finished work).
#include <string>

namespace bagnold::apps {

// inputs/lammps/chute.lmp or inputs/liggghts/chute.liggghts
// (BAGNOLD_INPUTS_DIR when compiled in). engine: "lammps" or "liggghts".
std::string default_chute_deck(const std::string& engine);
// inputs/lammps/chute_continue.lmp: one stage of a stiffness ladder.
std::string default_continue_deck();
// inputs/lammps/chute_state.lmp: a restart's spheres as text dumps (the ED chute's DE start).
std::string default_state_deck();
// inputs/<engine>/chute_from_state.{lmp,liggghts}: a chute continued from a
// state data file by either engine (the engine cross-check, --state-in).
std::string default_from_state_deck(const std::string& engine);

// FNV-1a 64 of the file's bytes as 16 hex digits; "" if it cannot be read.
std::string deck_fingerprint(const std::string& path);

}  // namespace bagnold::apps
