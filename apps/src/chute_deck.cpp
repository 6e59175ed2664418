#include "chute_deck.hpp"

#include <cstdint>
#include <fstream>
#include <iterator>

#include <fmt/format.h>

namespace bagnold::apps {

std::string default_chute_deck(const std::string& engine) {
#ifdef BAGNOLD_INPUTS_DIR
  const std::string dir = BAGNOLD_INPUTS_DIR;
#else
  const std::string dir = "inputs";
#endif
  return engine == "liggghts" ? dir + "/liggghts/chute.liggghts" : dir + "/lammps/chute.lmp";
}

std::string default_continue_deck() {
#ifdef BAGNOLD_INPUTS_DIR
  return std::string(BAGNOLD_INPUTS_DIR) + "/lammps/chute_continue.lmp";
#else
  return "inputs/lammps/chute_continue.lmp";
#endif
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
