// bagnold chute: one DE chute run through bagnold-lmp (inputs/lammps/chute.lmp),
// summarised from the JSON that fix bagnold/slab writes at the end of the run.
//
//   bagnold chute --theta 24 --kn 2e5 --preset quick --np 2 --format json --out run.h5
//
// Presets (inputs/README.md): quick = 10 x 5 d, H = 20 d, bulk excludes 5 d,
// 80 tau equilibration + 60 tau sampling; paper = 20 x 10 d, H = 40 d, bulk
// excludes 10 d, 120 + 60 tau (shared/SPEC.md chute geometry).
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
#include "bagnold/schema/blocking.hpp"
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

namespace bagnold::apps {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = 3.14159265358979323846;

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
  bool calibrated = false;
  bool t_equil_given = false, t_sample_given = false;
  // --dump: a LAMMPS text dump beside --out, a frame every dump_every tau of flow.
  double dump_every = 0;
  bool dump_given = false;
  long seed = 52391;
  bool keep = false;
};

struct Preset {
  double Lx, Lz, H, exclude, t_equil, t_sample, block_tau;
  double t_stage_equil;  // re-equilibration of a ladder stage after its k_n ramp
};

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
Preset preset_named(const std::string& name) {
  if (name == "quick") return {10, 5, 20, 5, 80, 60, 3, 20};
  // paper: at 24 deg still 0.9 % off tan theta after 80 tau (docs/accuracy.md, "DE: geometry"): 120 tau.
  if (name == "paper") return {20, 10, 40, 10, 120, 60, 3, 20};
  // narrow: the paper's depth (so its pressure, Z and force ratio) in a quarter of its width
  // (docs/accuracy.md, "DE: geometry, narrow vs paper").
  if (name == "narrow") return {10, 5, 40, 10, 120, 60, 3, 20};
  throw UsageError(fmt::format("--preset {}: expected quick, narrow or paper", name));
}


std::string default_deck(bool stage) { return stage ? default_continue_deck() : default_chute_deck("lammps"); }

// A restart kept by --restart-out has a sidecar <restart>.json naming the
// chute it holds; a stage must continue it with the same geometry, angle and
// k_n (the deck takes the box from the restart but the bulk from the preset).
std::string sidecar_of(const std::string& restart) { return restart + ".json"; }

void check_restart_matches(const ChuteOptions& o) {
  std::ifstream in(sidecar_of(o.restart_in));
  if (!in) return;  // a restart from elsewhere: the user vouches for it
  nlohmann::json side;
  try {
    side = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    throw UsageError(fmt::format("--restart-in {}: its sidecar {} is not valid JSON", o.restart_in,
                                 sidecar_of(o.restart_in)));
  }
  const std::string preset = side.value("preset", std::string());
  const double theta = side.value("theta", std::nan("")), kn = side.value("kn", std::nan(""));
  if (preset != o.preset)
    throw UsageError(fmt::format("--restart-in {} holds a chute of geometry '{}', not --preset {}", o.restart_in,
                                 preset, o.preset));
  if (!(std::fabs(theta - o.theta) < 1e-9))
    throw UsageError(fmt::format("--restart-in {} holds a chute at theta = {:g} deg, not --theta {:g}", o.restart_in,
                                 theta, o.theta));
  if (!(std::fabs(kn / o.kn_from - 1) < 1e-9))
    throw UsageError(fmt::format("--restart-in {} holds a chute at k_n = {:g}, not --kn-from {:g}", o.restart_in, kn,
                                 o.kn_from));
}

// The bagnold-lmp that reads a DE restart: --lmp unless that is another engine's.
std::string state_reader(const ChuteOptions& o) {
  return o.lmp.empty() || o.engine == "liggghts" ? default_lmp() : o.lmp;
}

// --state-in must hold this very chute (geometry, angle, stiffness,
// restitution): the cross-check compares two engines from one state, so a
// restart without the sidecar that names its chute is refused, not vouched for.
void check_state_matches(const ChuteOptions& o) {
  if (!fs::is_regular_file(o.state_in))
    throw UsageError(fmt::format("--state-in {}: no such restart file", o.state_in));
  std::ifstream in(sidecar_of(o.state_in));
  if (!in)
    throw UsageError(fmt::format("--state-in {}: no sidecar {} naming the chute it holds (expected a restart kept by "
                                 "bagnold chute --restart-out, e.g. a campaign's work/<id>.restart)",
                                 o.state_in, sidecar_of(o.state_in)));
  nlohmann::json side;
  try {
    side = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    throw UsageError(fmt::format("--state-in {}: its sidecar {} is not valid JSON", o.state_in, sidecar_of(o.state_in)));
  }
  const std::string preset = side.value("preset", std::string());
  if (preset != o.preset)
    throw UsageError(fmt::format("--state-in {} holds a chute of geometry '{}', not --preset {}", o.state_in, preset,
                                 o.preset));
  for (const auto& [key, flag, want] : {std::tuple{"theta", "--theta", o.theta}, std::tuple{"kn", "--kn", o.kn},
                                        std::tuple{"en", "--en", o.en}, std::tuple{"et", "--et", o.et}}) {
    const double have = side.value(key, std::nan(""));
    if (!(std::fabs(have - want) <= 1e-9 * std::fabs(want)))
      throw UsageError(fmt::format("--state-in {} holds a chute at {} = {:g}, not {} {:g}", o.state_in, key, have, flag,
                                   want));
  }
}

// Copies from to to through the checked atomic writer, so `to` is either
// absent, the old file or the whole new one, never a part on a full disk.
void copy_atomically(const std::string& from, const std::string& to) {
  schema::write_file_atomically(to, read_whole_file(from));
}



// The fix's status; "too-short" is how bagnold-lmp builds before the one
// status schema spelled no-steady-state.
schema::Status fix_status_of(const nlohmann::json& doc, std::string& reason) {
  const std::string text = doc.value("status", "unknown");
  reason = doc.value("status_reason", "");
  if (text == "too-short") {
    reason = "fewer than 4 blocks sampled";
    return schema::Status::no_steady_state;
  }
  const auto status = schema::parse_status(text);
  if (!status) throw std::runtime_error("fix bagnold/slab wrote an unknown status '" + text + "'");
  return *status;
}


// Every number of the command line against its range, before anything runs
// (the same ranges as the presets' [chute] tables where both have the key).
void validate_numbers(const ChuteOptions& o, const Preset& p) {
  auto check = [](bool ok, const std::string& what) {
    if (!ok) throw UsageError(what);
  };
  check(o.theta > 0 && o.theta < 90, fmt::format("--theta {}: expected 0 < theta < 90 (degrees)", o.theta));
  // An ED chute's --kn only sets its TC duration: stiffer than any DE run may go.
  const bool ed = o.engine == "ed";
  check(o.kn >= 1e2 && o.kn <= (ed ? 1e14 : 1e10),
        fmt::format("--kn {:g}: expected 1e2 <= k_n <= {} (mg/d)", o.kn, ed ? "1e14" : "1e10"));
  check(o.en > 0 && o.en <= 1, fmt::format("--en {}: expected 0 < e_n <= 1", o.en));
  check(o.et >= -1 && o.et <= 1, fmt::format("--et {}: expected -1 <= e_t <= 1", o.et));
  check(o.np >= 1 && o.np <= 4096, fmt::format("--np {}: expected 1 <= np <= 4096", o.np));
  if (o.np > 1) mpi_launcher(o.np);  // a bad BAGNOLD_MPIRUN is refused before anything runs
  check(o.dt_fraction >= 1 && o.dt_fraction <= 1e4,
        fmt::format("--dt-fraction {:g}: expected 1 <= dt_fraction <= 1e4 (dt = t_c / dt_fraction)", o.dt_fraction));
  if (o.t_equil_given)
    check(o.t_equil >= 0 && o.t_equil <= 1e5, fmt::format("--t-equil {:g}: expected 0 <= t_equil <= 1e5 tau", o.t_equil));
  // fix bagnold/slab needs 4 blocks for a status and error bars.
  const double t_min = 4 * p.block_tau;
  if (o.t_sample_given)
    check(o.t_sample >= t_min && o.t_sample <= 1e5,
          fmt::format("--t-sample {:g}: expected {:g} <= t_sample <= 1e5 tau (at least 4 blocks of {:g} tau)", o.t_sample,
                      t_min, p.block_tau));
  check(o.u_surface == -1 || (o.u_surface >= 0 && o.u_surface <= 100),
        fmt::format("--u-surface {:g}: expected -1 (the deck's estimate) or 0 <= u_surface <= 100 (g d)^1/2", o.u_surface));
  // The decks seed three generators with seed, seed + 1 and seed + 2 (LAMMPS: positive ints).
  check(o.seed >= 1 && o.seed <= 2147483644, fmt::format("--seed {}: expected 1 <= seed <= 2147483644", o.seed));
  if (!o.lmp.empty()) check_executable("--lmp", o.lmp);
  // 0 is "not given" for both; anything else is a stiffness in the range of --kn.
  check(o.kn_start == 0 || (o.kn_start >= 1e2 && o.kn_start <= 1e10),
        fmt::format("--kn-start {:g}: expected 1e2 <= k_n <= 1e10 (mg/d), softer than --kn", o.kn_start));
  check(o.kn_from == 0 || (o.kn_from >= 1e2 && o.kn_from <= 1e10),
        fmt::format("--kn-from {:g}: expected 1e2 <= k_n <= 1e10 (mg/d), the k_n of --restart-in", o.kn_from));
  if (o.dump_given)
    check(std::isfinite(o.dump_every) && o.dump_every > 0 && o.dump_every <= 1e5,
          fmt::format("--dump {:g}: expected 0 < EVERY <= 1e5 (tau of flow between frames)", o.dump_every));
}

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

// What a run needs once its options are checked: the geometry, the stage
// lengths and the engine.
struct ChutePlan {
  OutputFormat format = OutputFormat::table;
  Preset preset{};
  bool stage = false, liggghts = false;
  bool from_state = false;  // --state-in
  double t_equil = 0, t_sample = 0;
  ChuteEngine engine;
};

// The options a stiffness continuation or a ladder stage needs, checked
// before any run directory exists.
void check_continuation(const ChuteOptions& o, const ChutePlan& plan) {
  if (o.kn_start > 0) {
    if (plan.liggghts) throw UsageError("--kn-start: stiffness continuation exists only in the LAMMPS deck");
    if (!(o.kn_start < o.kn))
      throw UsageError(fmt::format("--kn-start = {:g} must be softer than --kn = {:g} (continuation goes stiffer)",
                                   o.kn_start, o.kn));
  }
  if (plan.stage) {
    if (plan.liggghts) throw UsageError("--restart-in: ladder stages exist only for the LAMMPS decks");
    if (o.kn_start > 0) throw UsageError("--restart-in and --kn-start: a stage continues a restart, it builds nothing");
    if (!fs::is_regular_file(o.restart_in))
      throw UsageError(fmt::format("--restart-in {}: no such restart file", o.restart_in));
    if (!(o.kn_from > 0 && o.kn_from <= o.kn))
      throw UsageError(fmt::format("--kn-from = {:g}: expected the restart's k_n, 0 < kn_from <= --kn = {:g}",
                                   o.kn_from, o.kn));
    check_restart_matches(o);
  } else if (o.kn_from > 0) {
    throw UsageError("--kn-from is the k_n of --restart-in: give both or neither");
  }
  if (plan.from_state) {
    if (plan.stage || o.kn_start > 0)
      throw UsageError("--state-in starts from a state at --kn, not with --restart-in or --kn-start");
    check_state_matches(o);
    // The restart is read by bagnold-lmp whichever engine then runs.
    check_executable("the LAMMPS engine that reads --state-in (not built? set BAGNOLD_LMP)", state_reader(o));
  }
}

// The TC duration of an ED chute: --tc, else the DE contact time of --kn
// (shared/SPEC.md, "Binary-collision crossover").
double ed_tc(const ChuteOptions& o) {
  return o.tc >= 0 ? o.tc : theory::contact_duration(o.kn, theory::normal_damping(o.kn, o.en));
}

// The stiffness an ED chute stands for: the k_n whose DE contact time is its
// TC duration (t_c ∝ k_n^-1/2 at fixed e_n), 0 for hard spheres without TC.
double ed_kn(const ChuteOptions& o) {
  if (o.tc < 0) return o.kn;
  if (o.tc == 0) return 0.0;
  const double ref = 2e5;
  const double t_ref = theory::contact_duration(ref, theory::normal_damping(ref, o.en));
  return ref * (t_ref / o.tc) * (t_ref / o.tc);
}

EdChuteConfig ed_chute_config(const ChuteOptions& o, const ChutePlan& plan) {
  EdChuteConfig c;
  c.geometry.Lx = plan.preset.Lx;
  c.geometry.Lz = plan.preset.Lz;
  c.geometry.H = plan.preset.H;
  c.exclude = plan.preset.exclude;
  c.block_tau = plan.preset.block_tau;
  c.theta = o.theta;
  c.restitution = {o.en, o.et};
  c.tc = ed_tc(o);
  c.t_equil = plan.t_equil;
  c.t_sample = plan.t_sample;
  c.u_surface = o.u_surface;
  c.seed = static_cast<std::uint64_t>(o.seed);
  return c;
}

// --engine ed: the event-driven chute, run in this process.
ChutePlan plan_ed_chute(const ChuteOptions& o, ChutePlan plan) {
  plan.engine = ChuteEngine{"ed", "", "", ""};
  if (o.kn_start > 0) throw UsageError("--kn-start: an ED chute has no stiffness to ramp (--kn sets its TC duration)");
  if (plan.from_state) throw UsageError("--state-in: an ED chute starts from a DE state with --restart-in and --kn-from");
  if (!o.deck.empty()) throw UsageError("--deck: an ED chute runs no deck");
  if (o.np != 1) throw UsageError(fmt::format("--np {}: the ED chute is serial (valid: 1)", o.np));
  if (plan.stage) {
    // A DE state as the start: bagnold-lmp reads the restart (chute_state.lmp).
    if (!fs::is_regular_file(o.restart_in))
      throw UsageError(fmt::format("--restart-in {}: no such restart file", o.restart_in));
    if (!(o.kn_from > 0))
      throw UsageError("--restart-in needs --kn-from: the k_n of the DE state it holds");
    check_restart_matches(o);
    check_executable(o.lmp.empty() ? "the engine that reads --restart-in (not built? give --lmp)" : "--lmp",
                     o.lmp.empty() ? default_lmp() : o.lmp);
  } else if (o.kn_from > 0) {
    throw UsageError("--kn-from is the k_n of --restart-in: give both or neither");
  } else if (!o.lmp.empty()) {
    throw UsageError("--lmp: an ED chute runs bagnold-lmp only to read a DE --restart-in");
  }
  if (!(o.tc == -1 || (o.tc >= 0 && o.tc <= 1)))
    throw UsageError(fmt::format("--tc {:g}: expected 0 <= t_c <= 1 tau (0: no TC model; not given: t_c of --kn)", o.tc));
  if (!(o.checkpoint_every >= 0 && o.checkpoint_every <= 1e5))
    throw UsageError(fmt::format("--checkpoint-every {:g}: expected 0 (never) <= tau <= 1e5", o.checkpoint_every));
  if (o.checkpoint_every > 0 && o.checkpoint.empty() && o.resume.empty())
    throw UsageError("--checkpoint-every: give the file with --checkpoint (or --resume)");
  if (!o.resume.empty() && !fs::is_regular_file(o.resume))
    throw UsageError(fmt::format("--resume {}: no such checkpoint file", o.resume));
  check_ed_chute(ed_chute_config(o, plan));
  if (!o.out.empty()) check_writable_file("--out", o.out);
  check_dump(o);
  if (!o.checkpoint.empty()) check_writable_file("--checkpoint", o.checkpoint);
  if (!o.restart_out.empty()) throw UsageError("--restart-out: an ED chute keeps its state with --checkpoint");
  return plan;
}

// Every input checked, in the order a user fixes them: numbers, engine and
// deck, continuation, outputs, and last the engine executable itself.
ChutePlan plan_chute(const ChuteOptions& o) {
  ChutePlan plan;
  plan.format = parse_format("--format", o.format, {OutputFormat::table, OutputFormat::json});
  plan.preset = preset_named(o.preset);
  validate_numbers(o, plan.preset);
  plan.stage = !o.restart_in.empty();
  plan.from_state = !o.state_in.empty();
  // A run from a state measures at once unless told otherwise: the state is the source run's steady end.
  plan.t_equil = o.t_equil_given   ? o.t_equil
                 : plan.stage      ? plan.preset.t_stage_equil
                 : plan.from_state ? 0.0
                                   : plan.preset.t_equil;
  plan.t_sample = o.t_sample_given ? o.t_sample : plan.preset.t_sample;
  if (o.engine != "lammps" && o.engine != "liggghts" && o.engine != "ed")
    throw UsageError(fmt::format("--engine {}: expected lammps, liggghts or ed", o.engine));
  if (o.engine == "ed" && !o.plugin.empty())
    throw UsageError("--plugin is an option of --engine lammps (an ED chute runs in this process)");
  if (o.engine == "ed") return plan_ed_chute(o, plan);
  if (o.tc != -1 || o.checkpoint_every != 0 || !o.checkpoint.empty() || !o.resume.empty())
    throw UsageError(fmt::format("--tc, --checkpoint, --checkpoint-every and --resume are options of --engine ed, "
                                 "not of --engine {} (a DE chute keeps its state with --restart-out)",
                                 o.engine));
  plan.liggghts = o.engine == "liggghts";
  plan.engine = plan.liggghts ? liggghts_engine(o.lmp, o.deck)
                              : ChuteEngine{"lammps", o.lmp.empty() ? default_lmp() : o.lmp,
                                            o.deck.empty() ? default_deck(plan.stage) : o.deck, "log.lammps"};
  if (plan.from_state && o.deck.empty()) plan.engine.deck = default_from_state_deck(plan.engine.name);
  if (!fs::exists(plan.engine.deck)) throw UsageError(fmt::format("--deck {}: no such file", plan.engine.deck));
  if (!o.plugin.empty()) {
    if (plan.liggghts)
      throw UsageError("--plugin: LIGGGHTS has no plugin loader (bagnold-liggghts has the styles built in)");
    if (o.lmp.empty())
      throw UsageError("--plugin needs --lmp: bagnold-lmp has the styles built in; --plugin loads them into another "
                       "LAMMPS (one built with the PLUGIN package, docs/styles/README.md)");
    if (!fs::is_regular_file(o.plugin))
      throw UsageError(fmt::format("--plugin {}: no such file (bagnold_plugin.so of this build)", o.plugin));
  }
  if (o.dump_given && !o.state_in.empty())
    throw UsageError("--dump and --state-in: the decks that start from a state write no dump (the source run's dump shows "
                     "the same spheres)");
  check_continuation(o, plan);
  // Outputs are checked before LAMMPS starts: a run must not be lost at its end.
  if (!o.out.empty()) check_writable_file("--out", o.out);
  if (!o.restart_out.empty()) check_writable_file("--restart-out", o.restart_out);
  check_dump(o);
  if (!o.workdir.empty()) check_writable_dir("--workdir", o.workdir);
  // Last, after the user's own input: the engine must exist before a run folder is made.
  if (o.lmp.empty())
    check_executable(std::getenv(plan.liggghts ? "BAGNOLD_LIGGGHTS" : "BAGNOLD_LMP")
                         ? std::string(plan.liggghts ? "BAGNOLD_LIGGGHTS =" : "BAGNOLD_LMP =")
                         : std::string("the engine (not built? give --lmp)"),
                     plan.engine.executable);
  return plan;
}


// The deck's -var values (inputs/README.md lists them).
DeckVars deck_variables(const ChuteOptions& o, const ChutePlan& plan, const std::string& dir) {
  const Preset& p = plan.preset;
  DeckVars vars = {{"theta", fmt::format("{:.10g}", o.theta)}, {"kn", fmt::format("{:.10g}", o.kn)},
                   {"en", fmt::format("{:.10g}", o.en)},       {"et", fmt::format("{:.10g}", o.et)},
                   {"Lx", fmt::format("{:g}", p.Lx)},          {"Lz", fmt::format("{:g}", p.Lz)},
                   {"H", fmt::format("{:g}", p.H)},            {"exclude", fmt::format("{:g}", p.exclude)},
                   {"t_equil", fmt::format("{:g}", plan.t_equil)},
                   {"t_sample", fmt::format("{:g}", plan.t_sample)},
                   {"block_tau", fmt::format("{:g}", p.block_tau)},
                   {"dt_fraction", fmt::format("{:g}", o.dt_fraction)},
                   {"calibrated", o.calibrated ? "yes" : "no"},
                   {"u_surface", fmt::format("{:g}", o.u_surface)},
                   {"seed", std::to_string(o.seed)},
                   {"out", dir + "/chute.json"},
                   {"restart_out", dir + "/chute.restart"}};
  if (o.kn_start > 0) vars.emplace_back("kn_start", fmt::format("{:.10g}", o.kn_start));
  if (o.dump_given) {
    vars.emplace_back("dump_every", fmt::format("{:.10g}", o.dump_every));
    vars.emplace_back("dump_file", dir + "/chute.dump");
  }
  if (plan.stage || plan.from_state) {
    // chute_continue.lmp reads the geometry from the restart; these are all it takes.
    vars.erase(std::remove_if(vars.begin(), vars.end(),
                              [](const auto& kv) {
                                return kv.first == "Lx" || kv.first == "Lz" || kv.first == "u_surface" ||
                                       kv.first == "seed";
                              }),
               vars.end());
    if (plan.from_state) {
      vars.emplace_back("state_in", dir + "/state.data");
    } else {
      vars.emplace_back("restart_in", fs::absolute(o.restart_in).string());
      vars.emplace_back("kn_from", fmt::format("{:.10g}", o.kn_from));
    }
  }
  if (!o.plugin.empty()) vars.emplace_back("plugin", fs::absolute(o.plugin).string());
  if (plan.liggghts) vars = liggghts_chute_vars(vars);  // same names; seed -> the deck's prime seeds
  return vars;
}

// Runs the engine in dir with a progress line on a terminal; a stop by a
// signal is passed on as Interrupted (no result: a re-run redoes it).
Exit run_engine(const ChuteOptions& o, const ChutePlan& plan, const RunDir& dir) {
  Launch launch;
  launch.cwd = dir.path();
  if (o.np > 1) launch.argv = mpi_launcher(o.np);
  launch.argv.insert(launch.argv.end(), {plan.engine.executable, "-in", fs::absolute(plan.engine.deck).string(),
                                         "-log", plan.engine.log_file, "-echo", "none"});
  for (const auto& [k, v] : deck_variables(o, plan, dir.path())) launch.argv.insert(launch.argv.end(), {"-var", k, v});
  launch.stdout_file = launch.stderr_file = dir.path() + "/screen.txt";
  launch.die_with_parent = true;  // in bagnold's process group: a signal to the group reaches both
  Exit ended;
  {
    // Set-up ~5 tau (inputs/README.md); continuation adds ramp_tau 4 + t_after_ramp 10 (deck defaults).
    const double planned = plan.from_state ? plan.t_equil + plan.t_sample
                           : plan.stage    ? 2.0 + plan.t_equil + plan.t_sample
                                      : 5.2 + plan.t_equil + plan.t_sample + (o.kn_start > 0 ? 14.0 : 0.0);
    EngineProgress progress(dir.path() + "/" + plan.engine.log_file, planned,
                            fmt::format("chute {} theta={:g} kn={:g}", plan.engine.name, o.theta, o.kn), "tau");
    ended = run(launch);
  }
  if (ended.stopped_by) {
    dir.remove_if_temporary();
    throw Interrupted(ended.stopped_by);
  }
  return ended;
}

// The stiffness the state was equilibrated at before it reached kn: a
// stage's is its restart's (the study's continued/direct comparison).
double kn_start_of(const ChuteOptions& o) {
  return !o.restart_in.empty() ? o.kn_from : o.kn_start > 0 ? o.kn_start : o.kn;
}

// The parameters every chute's result file records: the chute, its
// geometry and lengths, the stiffness it stands for and the one it started
// from, and the state a stage continues.
void write_chute_parameters(analysis::ResultWriter& w, const ChuteOptions& o, const ChutePlan& plan, double kn,
                            double kn_start, std::int64_t np) {
  const Preset& p = plan.preset;
  for (const auto& [key, value] : {std::pair{"theta", o.theta}, std::pair{"kn", kn}, std::pair{"en", o.en},
                                   std::pair{"et", o.et}})
    w.parameter(key, value);
  w.parameter("preset", o.preset);
  w.parameter("np", np);
  for (const auto& [key, value] : {std::pair{"Lx", p.Lx}, std::pair{"Lz", p.Lz}, std::pair{"H", p.H},
                                   std::pair{"exclude", p.exclude}, std::pair{"t_equil", plan.t_equil},
                                   std::pair{"t_sample", plan.t_sample}, std::pair{"kn_start", kn_start}})
    w.parameter(key, value);
  if (plan.stage) {
    w.parameter("kn_from", o.kn_from);
    w.parameter("restart_in", fs::absolute(o.restart_in).string());
    w.parameter("restart_in_fingerprint", deck_fingerprint(o.restart_in));
  }
  if (plan.from_state) {
    w.parameter("state_in", fs::absolute(o.state_in).string());
    w.parameter("state_in_fingerprint", deck_fingerprint(o.state_in));
  }
  w.parameter("seed", static_cast<std::int64_t>(o.seed));
  w.parameter("engine", plan.engine.name);
}

// The dump beside the result (by name: the folder may move) and its interval.
void write_dump_parameters(analysis::ResultWriter& w, const ChuteOptions& o) {
  if (!o.dump_given) return;
  w.parameter("dump", fs::path(dump_path(o)).filename().string());
  w.parameter("dump_every", o.dump_every);
}

void write_parameters(analysis::ResultWriter& w, const ChuteOptions& o, const ChutePlan& plan) {
  write_chute_parameters(w, o, plan, o.kn, kn_start_of(o), o.np);
  w.parameter("dt_fraction", o.dt_fraction);
  w.parameter("calibrated", std::string(o.calibrated ? "yes" : "no"));
  w.parameter("deck", fs::absolute(plan.engine.deck).string());
  w.parameter("deck_fingerprint", deck_fingerprint(plan.engine.deck));
  w.parameter("deck_physics_fingerprint", deck_physics_fingerprint(plan.engine.deck));
  write_dump_parameters(w, o);
}

// A run that failed or wrote no summary: its result file says so (status
// failed, with the engine's last ERROR line), and the command fails.
[[noreturn]] void fail_run(const ChuteOptions& o, const ChutePlan& plan, const RunDir& dir, const Exit& ended) {
  std::string tail;
  std::ifstream screen(dir.path() + "/screen.txt");
  for (std::string line; std::getline(screen, line);)
    if (line.find("ERROR") != std::string::npos) tail = line;
  const std::string how = ended.signal ? "was " + ended.describe() : fmt::format("exited with {}", ended.code);
  const std::string reason =
      fmt::format("{} {} ({}); see {}/screen.txt", fs::path(plan.engine.executable).filename().string(), how,
                  tail.empty() ? "no fix bagnold/slab summary" : tail, dir.path());
  if (!o.out.empty()) {
    analysis::ResultWriter w(o.out, "chute");
    write_parameters(w, o, plan);
    w.set_status(schema::Status::failed, reason);
    w.commit();
  }
  // An older run's dump beside this failed result would pass for this run's.
  if (o.dump_given) fs::remove(dump_path(o));
  throw std::runtime_error(reason);
}

// The blocking check of the bulk errors from the block means the fix wrote
// (block_series): the reported errors are left as they are, the check is
// recorded beside them. A quantity without its series or estimate is not
// judged (NaN plateau, not understated).
void check_block_errors(const nlohmann::json& doc, schema::ChuteSummary& c) {
  using S = schema::ChuteSummary;
  const bool any = doc.contains("block_series") && doc["block_series"].is_object();
  const nlohmann::json series = any ? doc["block_series"] : nlohmann::json::object();
  for (const auto& [key, estimate, plateau, understated] :
       {std::tuple{"phi", &S::phi, &S::phi_err_plateau, &S::phi_err_understated},
        std::tuple{"Bxx", &S::Bxx, &S::Bxx_err_plateau, &S::Bxx_err_understated},
        std::tuple{"Byy", &S::Byy, &S::Byy_err_plateau, &S::Byy_err_understated},
        std::tuple{"Bzz", &S::Bzz, &S::Bzz_err_plateau, &S::Bzz_err_understated},
        std::tuple{"Bxy", &S::Bxy, &S::Bxy_err_plateau, &S::Bxy_err_understated},
        std::tuple{"Z", &S::Z, &S::Z_err_plateau, &S::Z_err_understated},
        std::tuple{"stress_ratio", &S::stress_ratio, &S::stress_ratio_err_plateau, &S::stress_ratio_err_understated}}) {
    c.*plateau = {std::nan(""), std::nan("")};
    if (!series.contains(key) || !std::isfinite((c.*estimate).mean)) continue;
    std::vector<double> v;
    for (const auto& x : series[key]) v.push_back(number(x));
    const schema::ErrorCheck check = schema::check_error(v, (c.*estimate).error);
    c.*plateau = check.plateau;
    c.*understated = check.understated;
  }
}

// The run's summary from the fix's JSON: B only where the layer flows,
// (B_xy/B_yy)/tan(theta), and the steady-state test's inputs (the trend of
// the block-mean bulk u_x per block and the change it fits over the run,
// diagnostics slab.hpp StatusCriteria).
schema::ChuteSummary chute_summary(const nlohmann::json& doc, const ChuteOptions& o, const ChutePlan& plan) {
  schema::ChuteSummary c;
  c.status = fix_status_of(doc, c.reason);
  c.theta = o.theta;
  c.kn = o.kn;
  c.kn_start = kn_start_of(o);
  c.en = o.en;
  c.et = o.et;
  c.preset = o.preset;
  c.np = o.np;
  c.engine = plan.engine.name;
  for (auto [key, member] : {std::pair{"phi", &schema::ChuteSummary::phi}, std::pair{"ux", &schema::ChuteSummary::ux},
                             std::pair{"gammadot", &schema::ChuteSummary::gammadot},
                             std::pair{"Bxx", &schema::ChuteSummary::Bxx}, std::pair{"Byy", &schema::ChuteSummary::Byy},
                             std::pair{"Bzz", &schema::ChuteSummary::Bzz}, std::pair{"Bxy", &schema::ChuteSummary::Bxy},
                             std::pair{"Z", &schema::ChuteSummary::Z},
                             std::pair{"force_ratio", &schema::ChuteSummary::force_ratio},
                             std::pair{"force_ratio_multi", &schema::ChuteSummary::force_ratio_multi},
                             // new contacts per particle per tau (docs/styles/compute_bagnold_coord.md)
                             std::pair{"collision_rate", &schema::ChuteSummary::collision_rate},
                             std::pair{"stress_ratio", &schema::ChuteSummary::stress_ratio}})
    c.*member = estimate_of(doc, key);
  if (c.status == schema::Status::no_flow)  // gammadot -> 0: no B
    for (auto* b : {&c.Bxx, &c.Byy, &c.Bzz, &c.Bxy}) *b = {std::nan(""), std::nan("")};
  check_block_errors(doc, c);
  const double tan_theta = std::tan(o.theta * kPi / 180.0);
  c.tan_theta_check = {c.stress_ratio.mean / tan_theta, c.stress_ratio.error / tan_theta};
  c.ux_trend = {std::nan(""), std::nan("")};
  c.ux_change = std::nan("");
  if (doc.contains("ux_trend_per_block") && doc["ux_trend_per_block"].is_object()) {
    const auto& t = doc["ux_trend_per_block"];
    c.ux_trend = {number(t.value("slope", nlohmann::json())), number(t.value("err", nlohmann::json()))};
    c.ux_change = std::fabs(c.ux_trend.mean) * number(doc.value("blocks", nlohmann::json())) / std::fabs(c.ux.mean);
  }
  c.surface = number(doc.value("surface", nlohmann::json()));
  c.bulk_lo = number(doc["bulk"][0]);
  c.bulk_hi = number(doc["bulk"][1]);
  c.samples = doc.value("samples", 0);
  c.time_sampled = number(doc.value("time_sampled", nlohmann::json()));
  return c;
}

// The profile, the bulk block series and P(Z) beside the summary.
void write_series(analysis::ResultWriter& w, const nlohmann::json& doc) {
  const auto& prof = doc["profile"];
  std::vector<std::string> cols;
  for (auto it = prof.begin(); it != prof.end(); ++it) cols.push_back(it.key());
  const std::size_t rows = prof["y"].size();
  std::vector<double> data;
  for (std::size_t r = 0; r < rows; ++r)
    for (const auto& c : cols) data.push_back(number(prof[c][r]));
  std::string names;
  for (std::size_t c = 0; c < cols.size(); ++c) names += (c ? "," : "") + cols[c];
  w.matrix("profile", rows, cols.size(), data, names);
  auto numbers = [](const nlohmann::json& list) {
    std::vector<double> v;
    for (const auto& x : list) v.push_back(number(x));
    return v;
  };
  // One series per bulk quantity, block by block (block_tau apart), named block_<key>.
  if (doc.contains("block_series") && doc["block_series"].is_object())
    for (auto it = doc["block_series"].begin(); it != doc["block_series"].end(); ++it)
      w.series("block_" + it.key(), numbers(it.value()));
  if (doc.contains("P_Z")) w.series("P_Z", numbers(doc["P_Z"]));
}

// --restart-out: the final state and its sidecar naming the chute it holds.
void keep_restart(const ChuteOptions& o, const RunDir& dir) {
  const std::string restart = dir.path() + "/chute.restart";
  if (!fs::exists(restart)) throw std::runtime_error(fmt::format("the run wrote no restart ({})", restart));
  copy_atomically(restart, o.restart_out);
  const nlohmann::json side = {{"preset", o.preset}, {"theta", o.theta}, {"kn", o.kn}, {"en", o.en}, {"et", o.et}};
  analysis::write_file_atomically(sidecar_of(o.restart_out), side.dump(1) + "\n");
}

void print_chute(const schema::ChuteSummary& c, const ChuteOptions& o) {
  auto pm = [](const schema::Estimate& e) {
    if (!std::isfinite(e.mean)) return std::string("n/a");
    return !std::isfinite(e.error) ? fmt::format("{:.5g}", e.mean) : fmt::format("{:.5g} +- {:.2g}", e.mean, e.error);
  };
  fmt::print("# bagnold chute: theta = {} deg, k_n = {:g} mg/d, e_n = {}, e_t = {}, preset {}, {} rank(s)\n", o.theta,
             o.kn, o.en, o.et, o.preset, o.np);
  fmt::print("status           {}\n", schema::to_string(c.status));
  for (const auto& [label, e] : {std::pair{"phi", c.phi}, std::pair{"gammadot", c.gammadot}, std::pair{"Bxx", c.Bxx},
                                 std::pair{"Byy", c.Byy}, std::pair{"Bzz", c.Bzz}, std::pair{"Bxy", c.Bxy},
                                 std::pair{"Z", c.Z}, std::pair{"force_ratio", c.force_ratio},
                                 std::pair{"tan_theta_check", c.tan_theta_check}})
    fmt::print("{:<16} {}\n", label, pm(e));
  fmt::print("bulk             {:g} < y < {:g}; {} samples over {:.4g} tau; {:.1f} s wall\n", c.bulk_lo, c.bulk_hi,
             c.samples, std::isfinite(c.time_sampled) ? c.time_sampled : 0.0, c.wall_seconds);
  std::string understated;
  for (const auto& [name, flag] :
       {std::pair{"phi", c.phi_err_understated}, std::pair{"Bxx", c.Bxx_err_understated},
        std::pair{"Byy", c.Byy_err_understated}, std::pair{"Bzz", c.Bzz_err_understated},
        std::pair{"Bxy", c.Bxy_err_understated}, std::pair{"Z", c.Z_err_understated},
        std::pair{"stress_ratio", c.stress_ratio_err_understated}})
    if (flag) understated += (understated.empty() ? "" : ", ") + std::string(name);
  if (!understated.empty())
    fmt::print("blocking         error understated: {} (a blocking level exceeds it by > 2 of its uncertainties)\n",
               understated);
}

void run_ed_chute(const ChuteOptions& o, const ChutePlan& plan);
void write_state_data(const ChuteOptions& o, const ChutePlan& plan, const RunDir& dir);

void run_chute(const ChuteOptions& o) {
  const ChutePlan plan = plan_chute(o);
  if (plan.engine.name == "ed") return run_ed_chute(o, plan);
  const RunDir dir(o.workdir, o.keep, "bagnold-chute");
  const std::string json_path = dir.path() + "/chute.json";
  fs::remove(json_path);
  const auto start = std::chrono::steady_clock::now();
  if (plan.from_state) write_state_data(o, plan, dir);
  const Exit ended = run_engine(o, plan, dir);
  if (!ended.ok() || !fs::exists(json_path)) fail_run(o, plan, dir, ended);

  std::ifstream in(json_path);
  const nlohmann::json doc = nlohmann::json::parse(in);
  schema::ChuteSummary summary = chute_summary(doc, o, plan);
  summary.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!dir.temporary()) summary.workdir = dir.path();
  if (!o.restart_out.empty()) keep_restart(o, dir);
  if (o.dump_given) {
    const std::string dump = dir.path() + "/chute.dump";
    if (!fs::exists(dump)) throw std::runtime_error(fmt::format("the run wrote no dump ({})", dump));
    copy_atomically(dump, dump_path(o));
  }
  if (!o.out.empty()) {
    analysis::ResultWriter w(o.out, "chute");
    write_parameters(w, o, plan);
    analysis::write_summary(w, summary, schema::chute_fields());
    write_series(w, doc);
    w.commit();
    summary.out = o.out;
  }
  dir.remove_if_temporary();
  if (plan.format == OutputFormat::json)
    fmt::print("{}\n", summary_json(summary, schema::chute_fields()).dump(2));
  else
    print_chute(summary, o);
}

// One text dump of chute_state.lmp: the box along x and z, and one sphere a row.
struct DumpSpheres {
  double Lx = 0, Lz = 0, ylo = 0, yhi = 0;
  std::vector<ed::ChuteSphere> spheres;
};

DumpSpheres read_dump(const std::string& path, bool frozen) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("the DE state dump {} was not written", path));
  DumpSpheres d;
  std::string line;
  std::vector<std::string> cols;
  double bounds[3][2] = {};
  while (std::getline(in, line)) {
    if (line.rfind("ITEM: BOX BOUNDS", 0) == 0) {
      for (auto& b : bounds) {
        std::getline(in, line);
        std::istringstream(line) >> b[0] >> b[1];
      }
    } else if (line.rfind("ITEM: ATOMS", 0) == 0) {
      std::istringstream words(line.substr(11));
      for (std::string w; words >> w;) cols.push_back(w);
      break;
    }
  }
  auto col = [&](const char* name) {
    const auto it = std::find(cols.begin(), cols.end(), name);
    return it == cols.end() ? -1 : static_cast<int>(it - cols.begin());
  };
  const int x = col("x"), vx = col("vx"), wx = col("omegax"), rad = col("radius");
  if (x < 0 || rad < 0 || (!frozen && (vx < 0 || wx < 0)))
    throw std::runtime_error(fmt::format("{}: not a dump of chute_state.lmp (columns '{}')", path, line));
  d.Lx = bounds[0][1] - bounds[0][0];
  d.Lz = bounds[2][1] - bounds[2][0];
  d.ylo = bounds[1][0];
  d.yhi = bounds[1][1];
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::vector<double> v;
    for (double value; words >> value;) v.push_back(value);
    if (v.empty()) continue;
    if (v.size() != cols.size()) throw std::runtime_error(fmt::format("{}: a row of {} values, not {}", path, v.size(), cols.size()));
    if (std::fabs(v[static_cast<std::size_t>(rad)] - 0.5) > 1e-12)
      throw std::runtime_error(fmt::format("{}: a sphere of diameter {:g}: the ED chute has d = 1 only", path,
                                           2 * v[static_cast<std::size_t>(rad)]));
    ed::ChuteSphere s;
    const auto at = [&](int c, int k) { return v[static_cast<std::size_t>(c + k)]; };
    s.r = {at(x, 0) - bounds[0][0], at(x, 1), at(x, 2) - bounds[2][0]};
    if (!frozen) {
      s.v = {at(vx, 0), at(vx, 1), at(vx, 2)};
      s.w = {at(wx, 0), at(wx, 1), at(wx, 2)};
    }
    s.frozen = frozen;
    d.spheres.push_back(s);
  }
  return d;
}

// The base and the flowing spheres of the DE chute restart `restart`, read
// by bagnold-lmp (chute_state.lmp) in dir, checked against the preset's box.
std::pair<DumpSpheres, DumpSpheres> read_de_state(const ChuteOptions& o, const ChutePlan& plan, const RunDir& dir,
                                                  const std::string& restart, const char* flag) {
  Launch launch;
  launch.cwd = dir.path();
  launch.argv = {state_reader(o), "-in", fs::absolute(default_state_deck()).string(), "-log",
                 "log.lammps", "-echo", "none", "-var", "restart_in", fs::absolute(restart).string(),
                 "-var", "base", dir.path() + "/base.dump", "-var", "flow", dir.path() + "/flow.dump"};
  launch.stdout_file = launch.stderr_file = dir.path() + "/screen.txt";
  launch.die_with_parent = true;
  const Exit ended = run(launch);
  if (ended.stopped_by) {
    dir.remove_if_temporary();
    throw Interrupted(ended.stopped_by);
  }
  if (!ended.ok())
    throw std::runtime_error(fmt::format("reading {} {} with {} failed ({}); see {}/screen.txt", flag, restart,
                                         launch.argv[0], ended.describe(), dir.path()));
  DumpSpheres base = read_dump(dir.path() + "/base.dump", true);
  DumpSpheres flow = read_dump(dir.path() + "/flow.dump", false);
  if (std::fabs(flow.Lx - plan.preset.Lx) > 1e-9 || std::fabs(flow.Lz - plan.preset.Lz) > 1e-9)
    throw UsageError(fmt::format("{} {}: a box of {:g} x {:g} d, not --preset {}'s {:g} x {:g} d", flag, restart,
                                 flow.Lx, flow.Lz, o.preset, plan.preset.Lx, plan.preset.Lz));
  return {std::move(base), std::move(flow)};
}

// The spheres of a DE chute restart (its base frozen), overlaps removed.
std::vector<ed::ChuteSphere> de_state(const ChuteOptions& o, const ChutePlan& plan, ed::OverlapRemoval& removed) {
  const RunDir dir(o.workdir, o.keep, "bagnold-chute");
  auto [base, flow] = read_de_state(o, plan, dir, o.restart_in, "--restart-in");
  dir.remove_if_temporary();
  std::vector<ed::ChuteSphere> spheres = base.spheres;
  spheres.insert(spheres.end(), flow.spheres.begin(), flow.spheres.end());
  removed = ed::remove_overlaps(spheres, plan.preset.Lx, plan.preset.Lz);
  return spheres;
}

// --state-in as the data file both DE engines read (dir/state.data): the
// base spheres type 2, frozen by the decks, the flowing spheres type 1 with
// their velocities and spins; d = 1, m = 1. No contact history: a data file
// has none, so both engines start their shear springs at zero.
void write_state_data(const ChuteOptions& o, const ChutePlan& plan, const RunDir& dir) {
  const auto [base, flow] = read_de_state(o, plan, dir, o.state_in, "--state-in");
  constexpr double kDensity = 6.0 / kPi;  // m = 1 for d = 1
  const std::size_t n = base.spheres.size() + flow.spheres.size();
  std::string text = fmt::format("bagnold chute --state-in {} (base type 2, flow type 1)\n\n{} atoms\n2 atom types\n\n"
                                 "0 {:.17g} xlo xhi\n{:.17g} {:.17g} ylo yhi\n0 {:.17g} zlo zhi\n\nAtoms\n\n",
                                 fs::absolute(o.state_in).string(), n, flow.Lx, flow.ylo, flow.yhi, flow.Lz);
  std::size_t id = 0;
  for (const auto* d : {&base, &flow})
    for (const auto& s : d->spheres)
      text += fmt::format("{} {} 1 {:.17g} {:.17g} {:.17g} {:.17g}\n", ++id, d == &base ? 2 : 1, kDensity, s.r[0],
                          s.r[1], s.r[2]);
  text += "\nVelocities\n\n";
  id = 0;
  for (const auto* d : {&base, &flow})
    for (const auto& s : d->spheres)
      text += fmt::format("{} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", ++id, s.v[0], s.v[1], s.v[2], s.w[0],
                          s.w[1], s.w[2]);
  analysis::write_file_atomically(dir.path() + "/state.data", text);
}

void write_ed_parameters(analysis::ResultWriter& w, const ChuteOptions& o, const ChutePlan& plan) {
  const EdChuteConfig c = ed_chute_config(o, plan);
  write_chute_parameters(w, o, plan, ed_kn(o), plan.stage ? o.kn_from : ed_kn(o), 1);
  for (const auto& [key, value] : {std::pair{"tc", c.tc}, std::pair{"sample_every", c.sample_every},
                                   std::pair{"max_collision_rate", c.max_collision_rate}})
    w.parameter(key, value);
  write_dump_parameters(w, o);
}

// A progress line on a terminal, at most once a second.
class EdProgress {
 public:
  explicit EdProgress(std::string label) : label_(std::move(label)), tty_(isatty(STDERR_FILENO) != 0) {}
  ~EdProgress() {
    if (tty_ && shown_) fmt::print(stderr, "\r\033[K");
  }
  void show(const EdChute& run) {
    if (!tty_) return;
    const auto now = std::chrono::steady_clock::now();
    if (shown_ && now - last_ < std::chrono::seconds(1)) return;
    last_ = now;
    shown_ = true;
    fmt::print(stderr, "\r\033[K{}: t = {:.1f} of {:.0f} tau ({:.0f}%), {:.3g} collisions", label_, run.time(),
               run.planned_time(), std::min(100.0, 100.0 * run.time() / run.planned_time()),
               static_cast<double>(run.engine().collisions()));
  }

 private:
  std::string label_;
  bool tty_, shown_ = false;
  std::chrono::steady_clock::time_point last_{};
};

// --dump of an ED chute: frames at t = k EVERY (TIMESTEP k) appended to
// <dump>.part, the final state (TIMESTEP one more than the last k) when it
// is not one of them, and the file renamed to <dump> at the end of the run,
// so a killed run leaves only the .part and a previous <dump> stays whole.
// A resumed run starts the .part afresh at its checkpoint's time. Frames are
// streamed (a long run's dump need not fit in memory), each one flushed and
// checked, so a full disk stops the run at the frame that did not fit.
class EdDump {
 public:
  EdDump(const ChuteOptions& o, double t) : every_(o.dump_every) {
    if (!o.dump_given) return;
    path_ = dump_path(o);
    part_ = path_ + ".part";
    file_ = std::fopen(part_.c_str(), "w");
    if (file_ == nullptr) fail("cannot create its temporary " + part_, errno);
    k_ = static_cast<long long>(std::ceil(t / every_ - 1e-9));
  }
  ~EdDump() {
    if (file_ != nullptr) std::fclose(file_);
  }
  EdDump(const EdDump&) = delete;
  EdDump& operator=(const EdDump&) = delete;
  double next() const { return file_ != nullptr ? static_cast<double>(k_) * every_ : ed::kNever; }
  void frame_if_due(const EdChute& chute) {
    if (file_ == nullptr || chute.time() < next() - 1e-9) return;
    write(chute, k_++);
  }
  void finish(const EdChute& chute) {
    if (file_ == nullptr) return;
    frame_if_due(chute);
    if (chute.time() > last_ + 1e-9) write(chute, k_);
    if (::fsync(::fileno(file_)) != 0) fail("cannot flush to disk", errno);
    std::FILE* f = std::exchange(file_, nullptr);
    if (std::fclose(f) != 0) fail("cannot close", errno);
    if (::rename(part_.c_str(), path_.c_str()) != 0) fail("cannot rename " + part_ + " onto it", errno);
  }

 private:
  void write(const EdChute& chute, long long step) {
    errno = 0;
    if (!write_dump_frame(file_, chute.engine(), chute.time(), step) || std::fflush(file_) != 0)
      fail(fmt::format("cannot write the frame at t = {:g} tau", chute.time()), errno != 0 ? errno : EIO);
    last_ = chute.time();
  }
  // The run stops here: a dump with a frame missing is no dump.
  [[noreturn]] void fail(const std::string& what, int err) {
    if (file_ != nullptr) std::fclose(std::exchange(file_, nullptr));
    const bool had_part = !part_.empty() && ::unlink(part_.c_str()) == 0;
    throw schema::WriteError(fmt::format("--dump {}: {}: {} ({} unchanged{})", path_, what, std::strerror(err), path_,
                                         had_part ? ", its temporary removed" : ""));
  }
  double every_;
  std::string path_, part_;
  std::FILE* file_ = nullptr;
  long long k_ = 0;
  double last_ = -1;
};

void run_ed_chute(const ChuteOptions& o, const ChutePlan& plan) {
  const EdChuteConfig config = ed_chute_config(o, plan);
  const auto start = std::chrono::steady_clock::now();
  std::unique_ptr<EdChute> chute;
  try {
    if (!o.resume.empty()) {
      chute = EdChute::resume(o.resume, config);
    } else if (plan.stage) {
      ed::OverlapRemoval removed;
      const auto spheres = de_state(o, plan, removed);
      if (plan.format != OutputFormat::json)
        fmt::print(stderr, "chute ed: {} spheres from {} ({} overlapping pairs removed, the largest {:.3g} d)\n",
                   spheres.size(), o.restart_in, removed.overlapping, removed.max_overlap);
      chute = std::make_unique<EdChute>(config, spheres);
    } else {
      chute = std::make_unique<EdChute>(config);
    }
  } catch (const ed::InvalidInput& e) {
    throw UsageError(e.what());
  } catch (const ed::CheckpointError& e) {
    throw UsageError(e.what());
  }
  const std::string checkpoint = !o.checkpoint.empty() ? o.checkpoint : o.resume;
  EdDump dump(o, chute->time());
  {
    EdProgress progress(fmt::format("chute ed theta={:g} t_c={:g}", o.theta, config.tc));
    double next_checkpoint = o.checkpoint_every > 0
                                 ? (std::floor(chute->time() / o.checkpoint_every) + 1) * o.checkpoint_every
                                 : ed::kNever;
    dump.frame_if_due(*chute);
    while (chute->advance(
        std::min({1.0, std::max(1e-9, next_checkpoint - chute->time()), std::max(1e-9, dump.next() - chute->time())}))) {
      progress.show(*chute);
      dump.frame_if_due(*chute);
      if (chute->time() >= next_checkpoint - 1e-12) {
        chute->save_checkpoint(checkpoint);
        next_checkpoint += o.checkpoint_every;
      }
    }
  }
  dump.finish(*chute);
  const ed::ChuteEngine& engine = chute->engine();
  const std::string text = chute->json();
  schema::ChuteSummary summary;
  nlohmann::json doc;
  if (!text.empty()) doc = nlohmann::json::parse(text);
  if (chute->failure() == schema::Status::running) {
    summary = chute_summary(doc, o, plan);
  } else {
    summary.status = chute->failure();
    summary.reason = chute->reason();
    summary.engine = "ed";
    summary.theta = o.theta;
    summary.en = o.en;
    summary.et = o.et;
    summary.preset = o.preset;
  }
  summary.kn = ed_kn(o);
  summary.kn_start = plan.stage ? o.kn_from : ed_kn(o);
  summary.np = 1;
  summary.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!o.out.empty()) {
    analysis::ResultWriter w(o.out, "chute");
    write_ed_parameters(w, o, plan);
    w.parameter("collisions", static_cast<std::int64_t>(engine.collisions()));
    w.parameter("base_collisions", static_cast<std::int64_t>(engine.base_collisions()));
    w.parameter("tc_collisions", static_cast<std::int64_t>(engine.tc_collisions()));
    w.parameter("events", static_cast<std::int64_t>(engine.events()));
    w.parameter("overlaps", static_cast<std::int64_t>(engine.overlaps_at_contact()));
    w.parameter("max_overlap", engine.max_overlap_at_contact());
    if (chute->failure() == schema::Status::running) {
      analysis::write_summary(w, summary, schema::chute_fields());
      write_series(w, doc);
    } else {
      w.set_status(summary.status, summary.reason);
    }
    w.commit();
    summary.out = o.out;
  }
  if (plan.format == OutputFormat::json) {
    fmt::print("{}\n", summary_json(summary, schema::chute_fields()).dump(2));
  } else {
    print_chute(summary, o);
    fmt::print("ed               {} collisions ({} with the base, {} elastic by TC), {} events, t_c = {:g} tau, "
               "max overlap {:.3g}\n",
               engine.collisions(), engine.base_collisions(), engine.tc_collisions(), engine.events(), config.tc,
               engine.max_overlap_at_contact());
  }
  if (chute->failure() != schema::Status::running)
    throw std::runtime_error(fmt::format("ED chute {}: {}", schema::to_string(summary.status), summary.reason));
}

}  // namespace

void register_chute(CLI::App& app, bool check_only) {
  auto o = std::make_shared<ChuteOptions>();
  auto* cmd = app.add_subcommand("chute", "Run a DE chute flow in bagnold-lmp and summarise its bulk (B_ij, Z, force ratio)");
  cmd->add_option("--theta", o->theta, "incline angle in degrees (steady flow for ~21-25)")->capture_default_str();
  cmd->add_option("--kn", o->kn, "normal stiffness k_n in mg/d (> 0)")->capture_default_str();
  cmd->add_option("--en", o->en, "normal restitution, 0 < e_n <= 1")->capture_default_str();
  cmd->add_option("--et", o->et, "tangential restitution, -1 <= e_t <= 1")->capture_default_str();
  cmd->add_option("--np", o->np, "MPI ranks, launched by $BAGNOLD_MPIRUN ({np} -> N; default: mpirun -np N --oversubscribe); 1 runs without a launcher")->capture_default_str();
  cmd->add_option("--preset", o->preset, "quick (10 x 5 x 20 d, ~2 min on 2 cores) | narrow (10 x 5 x 40 d) | paper (20 x 10 x 40 d)")
      ->capture_default_str();
  cmd->add_option("--out", o->out, "result file (HDF5, written atomically)");
  cmd->add_option("--format", o->format, "table|json")->capture_default_str();
  cmd->add_option("--t-equil", o->t_equil, "equilibration in tau, 0..1e5 (default: the preset's; a stage's: 20)")
      ->each([o](const std::string&) { o->t_equil_given = true; });
  cmd->add_option("--t-sample", o->t_sample, "measurement in tau, >= 4 blocks (12 tau) (default: the preset's)")
      ->each([o](const std::string&) { o->t_sample_given = true; });
  cmd->add_option("--dt-fraction", o->dt_fraction, "dt = t_c / this")->capture_default_str();
  cmd->add_flag("--calibrated", o->calibrated, "damping calibrated for the velocity-Verlet dt (bagnold/silbert)");
  cmd->add_option("--u-surface", o->u_surface, "initial Bagnold-profile surface velocity (-1: deck's estimate)")
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "random seed of the packing")->capture_default_str();
  cmd->add_option("--kn-start", o->kn_start,
                  "stiffness continuation inside the run: equilibrate at this k_n, then ramp to --kn "
                  "(experimental: measured to dilate the flow, see inputs/README.md)");
  cmd->add_option("--restart-in", o->restart_in,
                  "ladder stage: continue this restart (of chute.lmp or an earlier stage) at --kn instead of "
                  "building a chute (inputs/lammps/chute_continue.lmp)");
  cmd->add_option("--kn-from", o->kn_from, "k_n of --restart-in (the stage ramps from it to --kn)");
  cmd->add_option("--state-in", o->state_in,
                  "start from the spheres of this restart of the same chute (--restart-out), without contact history, "
                  "in either DE engine: the engine cross-check (inputs/<engine>/chute_from_state.*; --t-equil 0 "
                  "by default)");
  cmd->add_option("--restart-out", o->restart_out, "keep the final state as this restart file (written atomically)");
  cmd->add_option("--dump", o->dump_every,
                  "EVERY: write a LAMMPS text dump (id type x y z vx vy vz radius; base spheres type 2) beside --out "
                  "as <out>.dump: a frame at the start of the flow, every EVERY tau of flow, and the final state "
                  "(0 < EVERY <= 1e5 tau; LAMMPS counts it in steps of its dt; --engine lammps and ed)")
      ->each([o](const std::string&) { o->dump_given = true; });
  cmd->add_option("--tc", o->tc, "--engine ed: TC duration in tau (0: none; default: the DE contact time of --kn)");
  cmd->add_option("--checkpoint-every", o->checkpoint_every, "--engine ed: write --checkpoint every this many tau (0: never)")
      ->capture_default_str();
  cmd->add_option("--checkpoint", o->checkpoint, "--engine ed: checkpoint file (written atomically)");
  cmd->add_option("--resume", o->resume, "--engine ed: continue from this checkpoint (bitwise the uninterrupted run)");
  cmd->add_option("--engine", o->engine, "lammps (bagnold-lmp, inputs/lammps/chute.lmp) | liggghts (bagnold-liggghts, inputs/liggghts/chute.liggghts) | ed (event-driven hard spheres, in this process)")
      ->capture_default_str();
  cmd->add_option("--lmp", o->lmp, "engine executable (default: $BAGNOLD_LMP / $BAGNOLD_LIGGGHTS, the build's, or PATH)");
  cmd->add_option("--plugin", o->plugin,
                  "bagnold_plugin.so to load into --lmp, a LAMMPS built with the PLUGIN package (docs/styles/README.md)");
  cmd->add_option("--deck", o->deck, "LAMMPS deck (default: inputs/lammps/chute.lmp)");
  cmd->add_option("--workdir", o->workdir, "run directory (kept; default: a temporary one, removed)");
  cmd->add_flag("--keep", o->keep, "keep the temporary run directory (log, restart, chute.json)");
  refuse_empty_values(*cmd);
  cmd->callback([o, check_only] {
    if (!check_only) return run_chute(*o);
    validate_numbers(*o, preset_named(o->preset));
  });
}

}  // namespace bagnold::apps
