#include "de_launch.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <fstream>
#include <cstdlib>
#include <sstream>

#include <fmt/core.h>

#include "cli_support.hpp"

namespace bagnold::apps {

std::vector<std::string> mpi_launcher(int np) {
  std::string prefix = geteuid() == 0 ? "mpirun -np {np} --allow-run-as-root --oversubscribe"
                                      : "mpirun -np {np} --oversubscribe";
  if (const char* env = std::getenv("BAGNOLD_MPIRUN")) {
    prefix = env;
    if (prefix.find("{np}") == std::string::npos)
      throw UsageError(fmt::format(
          "BAGNOLD_MPIRUN = '{}': expected an MPI launcher with {{np}} where the rank count goes, e.g. "
          "'srun --mpi=pmix -n {{np}}' (unset it for the default 'mpirun -np {{np}} --oversubscribe')",
          prefix));
  }
  std::vector<std::string> words;
  std::istringstream in(prefix);
  for (std::string w; in >> w;) {
    for (std::size_t at; (at = w.find("{np}")) != std::string::npos;) w.replace(at, 4, std::to_string(np));
    words.push_back(w);
  }
  return words;
}

void check_executable(const std::string& what, const std::string& exe) {
  if (exe.find('/') != std::string::npos) {
    if (!(fs::is_regular_file(exe) && ::access(exe.c_str(), X_OK) == 0))
      throw UsageError(fmt::format("{} {}: no such executable file", what, exe));
    return;
  }
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string d; std::getline(dirs, d, ':');)
    if (!d.empty() && ::access((fs::path(d) / exe).c_str(), X_OK) == 0) return;
  throw UsageError(fmt::format("{} {}: not found on PATH", what, exe));
}

double number(const nlohmann::json& j) { return j.is_number() ? j.get<double>() : std::nan(""); }

// A bulk estimate of fix bagnold/slab's JSON ({"mean": .., "err": ..}); NaN when absent or null.
schema::Estimate estimate_of(const nlohmann::json& doc, const char* key) {
  if (!doc.contains(key) || !doc[key].is_object()) return {std::nan(""), std::nan("")};
  return {number(doc[key].value("mean", nlohmann::json())), number(doc[key].value("err", nlohmann::json()))};
}

EngineProgress::EngineProgress(std::string log, double planned, std::string label, std::string unit)
    : log_(std::move(log)), planned_(planned), label_(std::move(label)), unit_(std::move(unit)) {
  if (isatty(STDERR_FILENO)) thread_ = std::thread([this] { loop(); });
}

EngineProgress::~EngineProgress() {
  done_ = true;
  if (thread_.joinable()) {
    thread_.join();
    fmt::print(stderr, "\r\033[K");
  }
}

void EngineProgress::loop() {
  const auto start = std::chrono::steady_clock::now();
  std::streamoff offset = 0;
  double tau = -1;
  bool flow = false;  // inside a `Step Time ...` thermo block
  while (!done_) {
    std::ifstream in(log_);
    if (in) {
      in.seekg(offset);
      std::string line;
      while (std::getline(in, line)) {
        if (in.eof()) break;  // a partial line: read it again next time
        offset = in.tellg();
        std::istringstream words(line);
        std::string a, b;
        words >> a >> b;
        if (a == "Step") {
          flow = b == "Time";
        } else if (flow && !a.empty() && std::isdigit(static_cast<unsigned char>(a[0]))) {
          try {
            tau = std::stod(b);
          } catch (...) {
          }
        }
      }
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (tau >= 0)
      fmt::print(stderr, "\r\033[K{}: t = {:.1f} of ~{:.0f} {} ({:.0f}%), {:.0f} s", label_, tau, planned_, unit_,
                 std::min(100.0, 100.0 * tau / planned_), wall);
    else
      fmt::print(stderr, "\r\033[K{}: building the packing, {:.0f} s", label_, wall);
    for (int k = 0; k < 10 && !done_; ++k) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

}  // namespace bagnold::apps
