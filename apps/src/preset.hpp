#pragma once
// A campaign preset: a TOML file in inputs/presets/ (or a user's copy) and the
// runs it expands into (inputs/presets/README.md has the keys).
#include <string>
#include <vector>

#include "locations.hpp"

namespace bagnold::apps {

struct RunSpec {
  std::string id;                 // result file stem, unique in the campaign
  std::string kind;               // "ed", "chute" or "shear"
  std::vector<std::string> args;  // subcommand and its flags, without --out/--format
  int ranks = 1;                  // MPI ranks the run uses
  // A stage of a stiffness ladder starts from the final state (restart) of
  // the run `after`; empty for a run that starts from nothing.
  std::string after;
  // Starts from the spheres of `after`'s final state without continuing it
  // (bagnold chute --state-in: a data file, no contact history), rather
  // than as a stage (--restart-in).
  bool from_state = false;
};

struct Preset {
  std::string name, description, path;
  std::vector<RunSpec> runs;
};

// "quick", "paper" (inputs/presets/<name>.toml) or a path to a TOML file.
// np is the MPI rank count for every chute run. Throws UsageError naming
// the file, the key and the valid range on any bad value.
Preset load_preset(const std::string& name_or_path, int np);

}  // namespace bagnold::apps
