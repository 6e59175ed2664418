#pragma once
// bagnold chute, the command's parts (one file a seam): the options and the
// plan every part reads (here), the DE deck and its launch (chute_de.cpp),
// state transfer between engines (chute_state.cpp), dumps (chute_dump.cpp,
// chute_dump.hpp), the event-driven run (chute_ed_run.cpp) and the command
// itself (cmd_chute.cpp: checks, plan, run, output).
#include <unistd.h>
#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <string_view>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>
#include <fmt/core.h>
#include <nlohmann/json.hpp>
#include "bagnold/analysis/report.hpp"
#include "bagnold/analysis/result_file.hpp"
#include "bagnold/analysis/summary_file.hpp"
#include "bagnold/schema/atomic_file.hpp"
#include "bagnold/theory/contact.hpp"
#include "chute_deck.hpp"
#include "chute_ed.hpp"
#include "chute_liggghts.hpp"
#include "cli_support.hpp"
#include "campaign.hpp"
#include "commands.hpp"
#include "de_launch.hpp"
#include "locations.hpp"
#include "process.hpp"
#include "summary_json.hpp"

namespace bagnold::apps::chute {

inline constexpr double kPi = 3.14159265358979323846;

// --engine ed with neither --kn nor --tc: the TC duration of this stiffness.
// The hard-sphere chute is TC-converged there: at 24 deg (narrow, from above)
// the TC of 2e10 and of 2e12 give the same flow within errors, and without TC
// it collapses (docs/accuracy.md, "ED chute: the reference").
inline constexpr double kEdReferenceKn = 2e12;
// --engine ed without --u-surface: a start from above, at this multiple of the
// deck's surface-velocity estimate. From the estimate itself (from below) the
// 24 deg narrow chute still speeds up after 200 tau; from twice it, it is
// steady by SPEC's test within its first window (docs/accuracy.md, "ED chute").
inline constexpr double kEdStartAbove = 2.0;
// --engine ed without --t-equil in a chute of the paper's depth (H = 40):
// the equilibration (tau). From above, 120 tau leave the 24 deg chute's
// gammadot rising by 5.7 +- 2.0 % over the next 60 tau; after 240 tau it is
// steady (docs/accuracy.md, "ED chute: the reference"). Hard spheres are
// cheap: ~0.2 s per tau of the narrow chute.
inline constexpr double kEdDeepEquilTau = 240.0;

struct ChuteOptions {
  double theta = 24.0;
  double kn = 2e5;
  double en = 0.9;
  double et = 0.9;
  int np = 1;
  std::string preset = "paper";
  std::string out;
  std::string format = "table";
  std::string engine = "lammps";  // lammps | liggghts | ed
  // --engine ed: the TC duration (tau; < 0: the DE contact time of --kn, 0:
  // none), checkpoints every this many tau of flow (0: never), and a resume.
  double tc = -1;
  double checkpoint_every = 0;
  std::string checkpoint, resume;
  std::string lmp;     // bagnold-lmp (or bagnold-liggghts) path
  std::string plugin;  // bagnold_plugin.so, for an --lmp with the PLUGIN package
  std::string deck;    // chute deck
  std::string workdir;
  // dt = t_c/50: docs/accuracy.md "DE: time step" (bulk values of a steady chute unchanged from t_c/10 to
  // t_c/100, binary e_n within 1e-4; t_c/10 launched a particle during start-up).
  double t_equil = -1, t_sample = -1, dt_fraction = 50, u_surface = -1;
  double kn_start = 0;  // > 0: build and equilibrate at kn_start, then ramp to kn
  // A stage of a stiffness ladder: continue the chute whose restart is
  // restart_in (at k_n = kn_from) instead of building one (chute_continue.lmp).
  std::string restart_in;
  double kn_from = 0;
  std::string restart_out;  // keep the final state here (for the next stage)
  // The engine cross-check: start from the spheres of this chute restart
  // (--restart-out of a run at the same chute), read as a data file without
  // contact history by either DE engine (inputs/<engine>/chute_from_state.*).
  std::string state_in;
  // A start from the other engine: the spheres of an ED chute's checkpoint
  // (hard spheres, no overlap, so the contacts start at zero) read as the
  // data file of the same decks; the run then is a chute of its own, not a
  // cross-check.
  std::string ed_state_in;
  bool calibrated = false;
  bool t_equil_given = false, t_sample_given = false;
  bool kn_given = false, u_surface_given = false, seed_given = false;  // the ED chute's defaults differ (apply_engine_defaults)
  // --dump: a LAMMPS text dump beside --out, a frame every dump_every tau of flow.
  double dump_every = 0;
  bool dump_given = false;
  long seed = 52391;
  bool keep = false;
  // --until-steady: the flow-time budget (tau) within which the run is
  // extended window by window until SPEC's steady test holds; 0: one run.
  double until_steady = 0;
  int steady_windows = 1;  // --steady-windows: this many steady windows in a row end the run
  // Set by the --until-steady loop for the run of one window (never by the
  // command line): which window it is, the flow before it, where an ED
  // window continues from and keeps its final state, and no printing.
  struct Window {
    int index = -1;  // < 0: not a window
    double budget = 0, flow_before = 0, flow_after = 0;
    std::string start;  // how window 0 started (from below or above: the report's two starts)
    std::string ed_continue, ed_final_checkpoint;
    bool quiet = false;
  } window;
};

// The base thickness of the DE decks (inputs/lammps/chute.lmp base_cut): the
// slabs and the bulk are measured from it, in the ED chute too.
inline constexpr double kDeckBaseCut = 2.0;

struct Preset {
  double Lx, Lz, H, exclude, t_equil, t_sample, block_tau;
  double t_stage_equil;  // re-equilibration of a ladder stage after its k_n ramp
};

// What a run needs once its options are checked: the geometry, the stage
// lengths and the engine.
struct ChutePlan {
  OutputFormat format = OutputFormat::table;
  Preset preset{};
  bool stage = false, liggghts = false;
  bool from_state = false;     // --state-in or --ed-state-in: the deck that reads a data file
  bool from_ed_state = false;  // --ed-state-in
  double t_equil = 0, t_sample = 0;
  ChuteEngine engine;
};

// ---- the DE deck and its launch (chute_de.cpp) ----
// 20 blocks per measurement: block means of a few tau are correlated by the
// flow's slow breathing, and the AR(1) correction of the error bars and of the
// steady-state trend test (diagnostics statistics, tests/diagnostics
// test_statistics.cpp) needs ~20 values to work (false "accelerating" 30 % ->
// 10 % at 20 blocks; only 15 % -> 11 % at 10).
// Lengths (docs/accuracy.md, "DE: run length"): the quick chutes need 53 tau
// (23 deg) and 31 tau (24 deg, still 2 % off B_xy/B_yy = tan theta at 40 tau)
// to reach steady state from the deck's start, hence 80 tau; 5 % on B_xy
// needs 45-60 tau of measurement, hence 60 tau.
// A ladder stage re-equilibrates 20 tau after its ramp (docs/accuracy.md,
// "DE: stiffness ladder").
Preset preset_named(const std::string& name);

std::string default_deck(bool stage);

// The fix's status; "too-short" is how bagnold-lmp builds before the one
// status schema spelled no-steady-state.
schema::Status fix_status_of(const nlohmann::json& doc, std::string& reason);

// The deck's -var values (inputs/README.md lists them).
DeckVars deck_variables(const ChuteOptions& o, const ChutePlan& plan, const std::string& dir);

// Runs the engine in dir with a progress line on a terminal; a stop by a
// signal is passed on as Interrupted (no result: a re-run redoes it).
Exit run_engine(const ChuteOptions& o, const ChutePlan& plan, const RunDir& dir);

// The stiffness the state was equilibrated at before it reached kn: a
// stage's is its restart's (the study's continued/direct comparison).
double kn_start_of(const ChuteOptions& o);

// The parameters every chute's result file records: the chute, its
// geometry and lengths, the stiffness it stands for and the one it started
// from, and the state a stage continues.
void write_chute_parameters(analysis::ResultWriter& w, const ChuteOptions& o, const ChutePlan& plan, double kn,
                            double kn_start, std::int64_t np);

void write_parameters(analysis::ResultWriter& w, const ChuteOptions& o, const ChutePlan& plan);

// A run that failed or wrote no summary: its result file says so (status
// failed, with the engine's last ERROR line), and the command fails.
[[noreturn]] void fail_run(const ChuteOptions& o, const ChutePlan& plan, const RunDir& dir, const Exit& ended);

// The blocking check of the bulk errors (schema::check_error of each
// block_series), recorded beside the reported errors.
void check_block_errors(const nlohmann::json& doc, schema::ChuteSummary& c);
// The run's summary from the fix's JSON: B only where the layer flows,
// (B_xy/B_yy)/tan(theta), and the steady-state test's inputs (the trend of
// the block-mean bulk u_x per block and the change it fits over the run,
// diagnostics slab.hpp StatusCriteria).
schema::ChuteSummary chute_summary(const nlohmann::json& doc, const ChuteOptions& o, const ChutePlan& plan);

// The profile, the bulk block series and P(Z) beside the summary.
void write_series(analysis::ResultWriter& w, const nlohmann::json& doc);

// ---- state transfer between engines (chute_state.cpp) ----
// A restart kept by --restart-out has a sidecar <restart>.json naming the
// chute it holds; a stage must continue it with the same geometry, angle and
// k_n (the deck takes the box from the restart but the bulk from the preset).
std::string sidecar_of(const std::string& restart);

void check_restart_matches(const ChuteOptions& o);

// --u-surface and --seed build a packing; a run that continues one (named by
// `start`, the option that gives it) refuses them rather than ignore them.
void refuse_packing_flags(const ChuteOptions& o, const std::string& start);

// The bagnold-lmp that reads a DE restart: --lmp unless that is another engine's.
std::string state_reader(const ChuteOptions& o);

// --state-in must hold this very chute (geometry, angle, stiffness,
// restitution): the cross-check compares two engines from one state, so a
// restart without the sidecar that names its chute is refused, not vouched for.
void check_state_matches(const ChuteOptions& o);
// --ed-state-in must hold this chute: an ED chute checkpoint at the same
// angle, e_n, e_t and geometry (L_x, L_z, H, base) as --theta, --en, --et and
// --preset; a mismatch or a file that is not one is refused, naming the values.
void check_ed_state_matches(const ChuteOptions& o, const ChutePlan& plan);

// Copies from to to through the checked atomic writer, so `to` is either
// absent, the old file or the whole new one, never a part on a full disk.
void copy_atomically(const std::string& from, const std::string& to);

// --restart-out: the final state and its sidecar naming the chute it holds.
void keep_restart(const ChuteOptions& o, const RunDir& dir);

// The spheres of a DE chute restart (its base frozen), overlaps removed.
std::vector<ed::ChuteSphere> de_state(const ChuteOptions& o, const ChutePlan& plan, ed::OverlapRemoval& removed);

// --state-in as the data file both DE engines read (dir/state.data): the
// base spheres type 2, frozen by the decks, the flowing spheres type 1 with
// their velocities and spins; d = 1, m = 1. No contact history: a data file
// has none, so both engines start their shear springs at zero.
void write_state_data(const ChuteOptions& o, const ChutePlan& plan, const RunDir& dir);

// ---- dumps (chute_dump.cpp) ----
// --dump: <out>.dump, beside the result file (its extension replaced).
std::string dump_path(const ChuteOptions& o);

// --dump needs --out (the dump goes beside it) and a run whose frames are
// evenly spaced in tau: a --kn-start ramp changes dt after the interval is
// counted in steps.
void check_dump(const ChuteOptions& o);

// The dump beside the result (by name: the folder may move) and its interval.
void write_dump_parameters(analysis::ResultWriter& w, const ChuteOptions& o);

// ---- the event-driven chute (chute_ed_run.cpp) ----
// The TC duration of an ED chute: --tc, else the DE contact time of --kn
// (shared/SPEC.md, "Binary-collision crossover").
double ed_tc(const ChuteOptions& o);

// The stiffness an ED chute stands for: the k_n whose DE contact time is its
// TC duration (t_c ∝ k_n^-1/2 at fixed e_n), 0 for hard spheres without TC.
double ed_kn(const ChuteOptions& o);

EdChuteConfig ed_chute_config(const ChuteOptions& o, const ChutePlan& plan);

// --engine ed: the event-driven chute, run in this process.
ChutePlan plan_ed_chute(const ChuteOptions& o, ChutePlan plan);

void write_ed_parameters(analysis::ResultWriter& w, const ChuteOptions& o, const ChutePlan& plan);

// Runs, writes --out and prints (unless a quiet window); returns the summary.
// A failed run throws after its result file is written.
schema::ChuteSummary run_ed_chute(const ChuteOptions& o, const ChutePlan& plan);

// ---- --until-steady (chute_until_steady.cpp) ----
// The options --until-steady allows, checked with the rest before anything runs.
void check_until_steady(const ChuteOptions& o, const ChutePlan& plan);

// The run extended window by window (each the preset's or --t-sample's
// measurement, continued from the last one's state) until SPEC's steady
// test holds or the next window would pass the budget. Every window lands
// in <out>.windows/ (w<k>.h5 and its state); a re-run skips landed windows.
// --out is the deciding window's result file, with the window it is.
void run_until_steady(const ChuteOptions& o, const ChutePlan& plan);

// The drift of the bulk u_x across the last windows: a weighted line through
// their means against the window index, its slope times the windows,
// relative to their mean; beyond when more than 2 % and 2 of its errors (SPEC's
// trend test on window means: each window can pass its own 2 % while the
// flow drifts 2 % a window). Not known below 3 windows.
struct WindowDrift {
  bool known = false, beyond = false;
  schema::Estimate change;  // relative change of u_x across the windows
};
WindowDrift window_drift(const std::vector<schema::ChuteSummary>& last);

// The flow time (tau) one run of this plan covers: set-up or ramp, equilibration, measurement.
double planned_flow_tau(const ChuteOptions& o, const ChutePlan& plan);

// ---- the command (cmd_chute.cpp) ----
// The defaults that depend on the engine: an ED chute given neither --kn
// nor --tc runs at the TC of kEdReferenceKn, without --u-surface starts
// from above (kEdStartAbove times the deck's estimate), and at H = 40
// without --t-equil equilibrates kEdDeepEquilTau.
void apply_engine_defaults(ChuteOptions& o);

// Every number of the command line against its range, before anything runs
// (the same ranges as the presets' [chute] tables where both have the key).
void validate_numbers(const ChuteOptions& o, const Preset& p);

// The options a stiffness continuation or a ladder stage needs, checked
// before any run directory exists.
void check_continuation(const ChuteOptions& o, const ChutePlan& plan);

// Every input checked, in the order a user fixes them: numbers, engine and
// deck, continuation, outputs, and last the engine executable itself.
ChutePlan plan_chute(const ChuteOptions& o);

void print_chute(const schema::ChuteSummary& c, const ChuteOptions& o);

// One run as planned (or, with --until-steady, the windows); returns the summary it printed.
schema::ChuteSummary run_chute(const ChuteOptions& o);

// One run of a checked plan: --out written, printed unless a quiet window.
schema::ChuteSummary run_chute_once(const ChuteOptions& o, const ChutePlan& plan);

}  // namespace bagnold::apps::chute
