#include "lmp_runner.hpp"

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace bagnold::test {

namespace {
std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

LmpRun run_lmp(const std::string& deck, const std::vector<std::pair<std::string, std::string>>& vars, int ranks) {
  return run_program({BAGNOLD_LMP}, deck, vars, ranks);
}

LmpRun run_program(const std::vector<std::string>& program, const std::string& deck,
                   const std::vector<std::pair<std::string, std::string>>& vars, int ranks) {
  char tmpl[] = "/tmp/bagnold-lmp-test-XXXXXX";
  const char* dir = mkdtemp(tmpl);
  if (dir == nullptr) throw std::runtime_error("mkdtemp failed");
  LmpRun run;
  run.dir = dir;
  if (std::getenv("BAGNOLD_KEEP_TEST_DIRS") == nullptr)
    run.cleanup = std::shared_ptr<void>(nullptr, [d = run.dir](void*) {
      std::error_code ec;
      std::filesystem::remove_all(d, ec);
    });
  std::string cmd = "cd " + quote(run.dir) + " && ";
  if (ranks > 1) cmd += "mpirun --allow-run-as-root --oversubscribe -np " + std::to_string(ranks) + " ";
  for (const auto& word : program) cmd += quote(word) + " ";
  cmd += "-in " + quote(deck) + " -log none -echo none";
  for (const auto& [name, value] : vars) cmd += " -var " + name + " " + quote(value);
  cmd += " > out.txt 2>&1";
  const int status = std::system(cmd.c_str());
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.output = read_text(run.dir + "/out.txt");
  return run;
}

std::vector<double> numbers_after(const std::string& output, const std::string& tag) {
  std::istringstream lines(output);
  std::string line, last;
  bool found = false;
  while (std::getline(lines, line))
    if (line.rfind(tag, 0) == 0) {
      last = line;
      found = true;
    }
  if (found) {
    std::istringstream words(last.substr(tag.size()));
    std::vector<double> out;
    std::string w;
    while (words >> w) {
      try {
        out.push_back(std::stod(w));
      } catch (...) {
        // labels between numbers are skipped
      }
    }
    return out;
  }
  return {};
}

}  // namespace bagnold::test
