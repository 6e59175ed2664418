#include "chute_liggghts.hpp"

#include "locations.hpp"

#include "chute_deck.hpp"

#include <cstdlib>
#include <filesystem>

namespace bagnold::apps {

namespace fs = std::filesystem;

std::string default_liggghts_deck() { return default_chute_deck("liggghts"); }

ChuteEngine liggghts_engine(const std::string& executable, const std::string& deck) {
  return {"liggghts", executable.empty() ? default_liggghts_executable() : executable,
          deck.empty() ? default_liggghts_deck() : deck, "log.liggghts"};
}

long prime_seed_above(long n) {
  auto is_prime = [](long v) {
    if (v < 2) return false;
    for (long d = 2; d * d <= v; ++d)
      if (v % d == 0) return false;
    return true;
  };
  long v = n > 10000 ? n + 1 : 10001;
  while (!is_prime(v)) ++v;
  return v;
}

DeckVars liggghts_chute_vars(const DeckVars& lammps_vars) {
  DeckVars out;
  for (const auto& [name, value] : lammps_vars) {
    if (name != "seed") {
      out.emplace_back(name, value);
      continue;
    }
    // seed 52391 (the LAMMPS default) gives 52391's successors: distinct primes, reproducible.
    long seed = std::strtol(value.c_str(), nullptr, 10);
    if (seed < 0) seed = -seed;
    long p = prime_seed_above(seed > 10000 ? seed - 1 : seed);
    for (const char* v : {"seed_base", "seed_flow", "seed_vel", "seed_vel_y", "seed_vel_z"}) {
      out.emplace_back(v, std::to_string(p));
      p = prime_seed_above(p);
    }
  }
  return out;
}

}  // namespace bagnold::apps
