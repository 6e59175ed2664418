#include "figures.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "locations.hpp"
#include "process.hpp"

namespace bagnold::apps {

namespace fs = std::filesystem;

analysis::FigureDrawer python_figures(std::string python, std::string script) {
  return [python, script](const std::string& summary_h5, const std::string& dir, std::vector<std::string>& figures) {
    const std::string path = script.empty() ? default_plots_script() : script;
    if (path.empty() || !fs::exists(path)) return "figure script not found ('" + path + "')";
    const std::string log = (fs::path(dir) / "figures.log").string();
    Launch launch;
    launch.argv = {python, path, summary_h5, dir};
    launch.stdout_file = launch.stderr_file = log;
    launch.die_with_parent = true;
    try {
      if (!run(launch).ok()) return "figures.py failed (see " + log + ")";
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    std::ifstream in(log);
    for (std::string line; std::getline(in, line);)
      if (line.rfind("wrote ", 0) == 0) figures.push_back(line.substr(6));
    return std::string();
  };
}

}  // namespace bagnold::apps
