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
// The fingerprint of restarts and states, and of a deck's bytes (what results
// written before the physics fingerprint recorded, still compared for them).
std::string deck_fingerprint(const std::string& path);

// The deck as far as it can change numbers, one normalised command a line:
// `&` continuations joined, comments (a # outside quotes) and blank lines
// dropped, runs of blanks outside quotes made one space, and the commands that
// only write output left out:
// - print, log, echo, dump, undump, dump_modify, write_dump, thermo,
//   thermo_style, thermo_modify — but a thermo_modify with lost, lost/bond,
//   temp or press stays (an ignored lost atom changes the flow, the others
//   choose computes), and none is left out if such a line names, itself or
//   through the variables it reads, a compute of a style not known to be
//   stateless (c_ID of
//   other than reduce, reduce/region, ke, temp, pe, pressure, count/type,
//   property/atom: invoking a counting compute more often changes what it
//   counts). A thermo step is also when LAMMPS recounts lost atoms (under
//   thermo_modify lost ignore): a chute that loses atoms has left its flow.
// - a variable read only by lines left out (found to a fixed point).
// - an `if` whose every command (then, elif, else) is one of these.
// Everything else stays whole (an `if` with any other command, `jump`, `next`).
std::string deck_physics_text(const std::string& deck_text);

// "physics1:" and FNV-1a 64 of deck_physics_text as 16 hex digits; "" if the
// file cannot be read. A deck edit that leaves the numbers of every run
// unchanged (a comment, a blank line, a thermo or dump line) leaves it alone.
std::string deck_physics_fingerprint(const std::string& path);

}  // namespace bagnold::apps
