#include "chute_deck.hpp"

#include <cstdint>
#include <fstream>
#include <iterator>

#include <fmt/format.h>

#include "locations.hpp"

namespace bagnold::apps {

std::string default_chute_deck(const std::string& engine) {
  return inputs_dir() + (engine == "liggghts" ? "/liggghts/chute.liggghts" : "/lammps/chute.lmp");
}

std::string default_continue_deck() { return inputs_dir() + "/lammps/chute_continue.lmp"; }

std::string default_state_deck() { return inputs_dir() + "/lammps/chute_state.lmp"; }

std::string default_from_state_deck(const std::string& engine) {
  return inputs_dir() + (engine == "liggghts" ? "/liggghts/chute_from_state.liggghts" : "/lammps/chute_from_state.lmp");
}

std::string deck_fingerprint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  std::uint64_t h = 14695981039346656037ULL;  // FNV-1a 64 offset basis
  for (std::istreambuf_iterator<char> it(in), end; it != end; ++it) {
    h ^= static_cast<unsigned char>(*it);
    h *= 1099511628211ULL;
  }
  return fmt::format("{:016x}", h);
}

}  // namespace bagnold::apps
