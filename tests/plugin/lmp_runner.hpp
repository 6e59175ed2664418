#pragma once
// Runs bagnold-lmp as a subprocess (optionally under mpirun) in a fresh
// temporary directory and returns its exit code and combined output.
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace bagnold::test {

struct LmpRun {
  int exit_code = -1;
  std::string output;
  std::string dir;  // working directory (files written by the deck)
  // Removes `dir` when the last copy of this run goes away (set
  // BAGNOLD_KEEP_TEST_DIRS=1 to keep it for debugging).
  std::shared_ptr<void> cleanup;
};

// vars: -var NAME VALUE pairs. ranks > 1 runs under mpirun --oversubscribe.
LmpRun run_lmp(const std::string& deck, const std::vector<std::pair<std::string, std::string>>& vars,
               int ranks = 1);
// The same with another LAMMPS executable: program = its path and its own options.
LmpRun run_program(const std::vector<std::string>& program, const std::string& deck,
                   const std::vector<std::pair<std::string, std::string>>& vars, int ranks = 1);

// Whitespace-separated numbers on the last line starting with `tag` (words that are not numbers skipped).
std::vector<double> numbers_after(const std::string& output, const std::string& tag);
std::string read_text(const std::string& path);

}  // namespace bagnold::test
