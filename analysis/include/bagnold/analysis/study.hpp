#pragma once
// A study: every result file of one campaign folder, read and grouped by
// route (ED states, chutes, DE shear), and ED's curve in phi that every
// ruler interpolates. The rulers that compare the routes are units of their
// own (rulers.hpp lists them); this unit computes no comparison.
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "bagnold/analysis/result_file.hpp"
#include "bagnold/analysis/statistics.hpp"
#include "bagnold/schema/summary.hpp"

namespace bagnold::analysis {

struct Bagnold {
  Estimate xx, yy, zz, xy;
};

// One sheared ED state of a study: its result file's summary
// (schema::EdSummary), or the seeds of one state combined (seeds.hpp), with
// error bars that include the run-to-run scatter.
struct EdRun : schema::EdSummary {
  std::string file;             // the result file; for several seeds, their files joined by ';'
  int seeds = 1;                // runs combined
  double scatter_factor = 1.0;  // the block errors' factor (seeds.hpp; 1 in a file as read)
  Bagnold B() const { return {Bxx, Byy, Bzz, Bxy}; }
  bool tc_model() const { return tc > 0; }  // TC-model duration (0: plain hard spheres)
};
// ED's mu: the block-by-block B_xy/B_yy where its file has it, else the
// ratio of B_xy and B_yy with their errors taken apart (an upper bound).
Estimate ed_mu(const EdRun& e);

// One bulk slab of a chute's time-averaged profile: its stresses
// (compression-positive normal stresses, shear stress of the sign of B_xy)
// and shear rate, so that B_slab = P / gammadot^2.
struct Slab {
  double y = 0, phi = 0, gammadot = 0, ux = 0;
  double T = 0;  // granular temperature per component, tr(P_kin) / (3 n), n = 6 phi / pi
  double Pxx = 0, Pyy = 0, Pzz = 0, Pxy = 0;
  // The slab's stress ratio -P_xy/P_yy and B_yy, with the block errors of
  // phi, B_yy and the stress ratio: present in files whose profile carries
  // them (NaN otherwise); the local rheology reads these slab by slab.
  double mu = std::numeric_limits<double>::quiet_NaN(), mu_err = std::numeric_limits<double>::quiet_NaN();
  double phi_err = std::numeric_limits<double>::quiet_NaN();
  double Byy = std::numeric_limits<double>::quiet_NaN(), Byy_err = std::numeric_limits<double>::quiet_NaN();
  // Whether the slab carries its own errors (mu and B_yy with positive errors, phi's finite).
  bool local() const;
};

// One chute of a study: its result file's summary (schema::ChuteSummary;
// `preset` is its geometry: quick, narrow or paper) and the slabs of its
// profile inside the bulk.
struct ChuteRun : schema::ChuteSummary {
  std::string file;
  std::vector<Slab> bulk_slabs;
  std::vector<Slab> profile;  // every slab, base to surface
  // An event-driven chute (engine "ed") started from a DE chute's final
  // state (--restart-in) rather than from its own packing.
  bool from_state = false;
  // A window of `bagnold chute --until-steady` (its --out): how the run
  // started (empty: not such a run), its index, and the flow at its end (tau).
  std::string start;
  int window = -1;
  double flow_tau = 0;
  // A DE chute started from another chute's final state (--state-in), and
  // that state file's fingerprint: runs with the same one began from one state.
  std::string state_fingerprint;
  Bagnold B() const { return {Bxx, Byy, Bzz, Bxy}; }
  // Built and equilibrated at a softer kn_start than its kn (== kn: started directly).
  bool continued() const { return kn_start > 0 && kn_start < kn; }
  // SPEC: no B_ij is believed before B_xy/B_yy = tan(theta) holds. believed()
  // is false when the status is not steady; load_study has made a chute that
  // fails SPEC's steady test (analysis/steady.hpp: force balance within
  // max(3 sigma, 1 %), no trend beyond 2 %) transient; rejection says why.
  bool believed() const;
  std::string rejection() const;
};

// One chute result file as the study reads it: judged by SPEC's steady test
// whatever status it was written with (analysis/steady.hpp).
ChuteRun chute_run_of(const ResultFile& r, const std::string& file);

// One DE homogeneous-shear run of a study (bagnold shear --engine lammps):
// its result file's summary.
struct ShearRun : schema::ShearSummary {
  std::string file;
  Bagnold B() const { return {Bxx, Byy, Bzz, Bxy}; }
};

struct Study {
  std::string dir;
  std::vector<EdRun> ed;        // one per state, seeds combined (seeds.hpp)
  std::vector<EdRun> ed_runs;   // every ED file as read, with its own block errors
  std::vector<ChuteRun> chute;
  // DE chutes started from another chute's state (--state-in, either engine):
  // the engine cross-check's runs, kept out of every other comparison (the
  // LAMMPS one measures the same flow as the chute it starts from).
  std::vector<ChuteRun> from_state;
  std::vector<ShearRun> shear;  // DE homogeneous shear (the ED shear runs are `ed`)
  std::vector<std::string> skipped;  // files that are not run results, with why
};

// True when the study holds a run of any kind (ED, chute, a chute from a
// state, DE shear): a folder of only an engine cross-check's pair is a study.
bool holds_runs(const Study& s);

// Reads every *.h5 in dir except summary.h5. A file that is not a bagnold
// result, or of another format version, is an error naming it (ResultFileError).
// With `with`: the result files of those folders too (a study run apart,
// e.g. the steady chutes beside their campaign), each named by its path
// relative to dir; one run in two folders is the same error as in one.
Study load_study(const std::string& dir, const std::vector<std::string>& with = {});

// The ED states every interpolation in ED uses: usable, sheared, N = 500
// (the study's size) where there is one, sorted by phi.
std::vector<const EdRun*> ed_curve(const Study& s);
// ED value of a per-run quantity at phi: linear in (phi, ln value) between the
// two bracketing usable ED runs (N = 500 where present); NaN outside them.
Estimate ed_at(const Study& s, double phi, Estimate (*get)(const EdRun&));
// ED at phi as ed_at, with the local slope d ln value / d phi of the segment
// it lies in (NaN, NaN and NaN outside the sweep).
struct EdInterpolated {
  Estimate value{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  double log_slope = std::numeric_limits<double>::quiet_NaN();
};
EdInterpolated ed_interpolated(const Study& s, double phi, const std::function<Estimate(const EdRun&)>& get);

}  // namespace bagnold::analysis
