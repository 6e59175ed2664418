#pragma once
// Launching a LAMMPS deck, shared by the DE routes (bagnold chute, bagnold
// shear): the MPI launcher, the engine's executable check, the run folder,
// the progress line, and reading the estimates a bagnold/ fix writes.
#include <atomic>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "bagnold/schema/estimate.hpp"

namespace bagnold::apps {

namespace fs = std::filesystem;

// The MPI launcher of a run on np > 1 ranks, as the words of a command prefix:
// $BAGNOLD_MPIRUN split on whitespace with {np} replaced by the rank count
// (e.g. "srun --mpi=pmix -n {np}" inside a Slurm allocation, docs/cluster.md);
// unset: mpirun -np {np} --oversubscribe (with --allow-run-as-root as root).
// A value without {np} is refused (UsageError): it would run on some other rank count.
std::vector<std::string> mpi_launcher(int np);

// The engine must exist before a run folder is made: a missing one would
// only show as "exited with 127" after the set-up. UsageError naming `what`.
void check_executable(const std::string& what, const std::string& exe);

// A number of a fix's JSON; NaN when absent or null.
double number(const nlohmann::json& j);
// An estimate of a fix's JSON ({"mean": .., "err": ..}); NaN when absent or null.
schema::Estimate estimate_of(const nlohmann::json& doc, const char* key);

// The folder a run works in: --workdir (kept), or a temporary one that goes
// once the run is over unless --keep.
class RunDir {
 public:
  // prefix: the temporary folder's name before its random suffix.
  RunDir(const std::string& workdir, bool keep, const std::string& prefix) : temporary_(!keep && workdir.empty()) {
    if (workdir.empty()) {
      std::string tmpl = (fs::temp_directory_path() / (prefix + "-XXXXXX")).string();
      if (mkdtemp(tmpl.data()) == nullptr) throw std::runtime_error("cannot create a temporary directory");
      path_ = tmpl;
    } else {
      fs::create_directories(workdir);
      path_ = fs::absolute(workdir).string();  // the engine runs inside it: every path it is given must be absolute
    }
  }
  const std::string& path() const { return path_; }
  bool temporary() const { return temporary_; }
  void remove_if_temporary() const {
    std::error_code ec;
    if (temporary_) fs::remove_all(path_, ec);
  }

 private:
  std::string path_;
  bool temporary_;
};

// Progress on a terminal: the decks print `step time ...` thermo lines of their
// flow stages with `thermo_modify flush yes`; the simulated time of the last
// one against the run's planned length (in `unit`: tau for a chute, strain
// for homogeneous shear at gammadot = 1) is shown on one rewritten stderr line
// until the run ends.
class EngineProgress {
 public:
  EngineProgress(std::string log, double planned, std::string label, std::string unit);
  ~EngineProgress();
  EngineProgress(const EngineProgress&) = delete;
  EngineProgress& operator=(const EngineProgress&) = delete;

 private:
  void loop();
  std::string log_;
  double planned_;
  std::string label_, unit_;
  std::atomic<bool> done_{false};
  std::thread thread_;
};

}  // namespace bagnold::apps
