#include "locations.hpp"

#include <cstdlib>
#include <filesystem>
#include <vector>

#ifndef BAGNOLD_INPUTS_DIR
#define BAGNOLD_INPUTS_DIR "inputs"
#endif
#ifndef BAGNOLD_PLOTS_DEFAULT
#define BAGNOLD_PLOTS_DEFAULT ""
#endif
#ifndef BAGNOLD_LMP_PATH
#define BAGNOLD_LMP_PATH ""
#endif
#ifndef BAGNOLD_LIGGGHTS_PATH
#define BAGNOLD_LIGGGHTS_PATH ""
#endif

namespace bagnold::apps {

namespace fs = std::filesystem;

std::string inputs_dir() { return BAGNOLD_INPUTS_DIR; }

std::string presets_dir() {
  if (const char* env = std::getenv("BAGNOLD_INPUTS_DIR")) return std::string(env) + "/presets";
  return inputs_dir() + "/presets";
}

std::string default_plots_script() {
  if (const char* env = std::getenv("BAGNOLD_PLOTS_DIR")) return std::string(env) + "/figures.py";
  return BAGNOLD_PLOTS_DEFAULT;
}

namespace {

std::string find_engine(const char* env_var, const std::string& built, const std::vector<std::string>& beside_self,
                        const std::string& name) {
  if (const char* env = std::getenv(env_var)) return env;
  if (!built.empty() && fs::exists(built)) return built;
  std::error_code ec;
  const auto self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec)
    for (const auto& relative : beside_self)
      if (fs::exists(self.parent_path() / relative)) return (self.parent_path() / relative).string();
  return name;
}

}  // namespace

std::string default_lmp() {
  return find_engine("BAGNOLD_LMP", BAGNOLD_LMP_PATH, {"bagnold-lmp", "../plugin/lammps/bagnold-lmp"}, "bagnold-lmp");
}

std::string default_liggghts_executable() {
  return find_engine("BAGNOLD_LIGGGHTS", BAGNOLD_LIGGGHTS_PATH,
                     {"bagnold-liggghts", "../plugin/liggghts/bagnold-liggghts"}, "bagnold-liggghts");
}

}  // namespace bagnold::apps
