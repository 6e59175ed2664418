// bagnold chute: where a dump goes and what it needs (chute_run.hpp).
#include "chute_run.hpp"

namespace bagnold::apps::chute {

// --dump: <out>.dump, beside the result file (its extension replaced).
std::string dump_path(const ChuteOptions& o) { return fs::path(o.out).replace_extension(".dump").string(); }

// --dump needs --out (the dump goes beside it) and a run whose frames are
// evenly spaced in tau: a --kn-start ramp changes dt after the interval is
// counted in steps.
void check_dump(const ChuteOptions& o) {
  if (!o.dump_given) return;
  if (o.engine == "liggghts") throw UsageError("--dump: written by --engine lammps and ed only, not by liggghts");
  if (o.out.empty()) throw UsageError("--dump: give --out as well (the dump is written beside it, as <out>.dump)");
  if (o.kn_start > 0)
    throw UsageError("--dump and --kn-start: the ramp changes the time step, so frames would not be EVERY tau apart");
  check_writable_file("--dump (beside --out)", dump_path(o));
}

// The dump beside the result (by name: the folder may move) and its interval.
void write_dump_parameters(analysis::ResultWriter& w, const ChuteOptions& o) {
  if (!o.dump_given) return;
  w.parameter("dump", fs::path(dump_path(o)).filename().string());
  w.parameter("dump_every", o.dump_every);
}

}  // namespace bagnold::apps::chute
