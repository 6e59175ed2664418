// bagnold chute: one DE chute run through bagnold-lmp (inputs/lammps/chute.lmp),
// summarised from the JSON that fix bagnold/slab writes at the end of the run.
//
//   bagnold chute --theta 24 --kn 2e5 --preset quick --np 2 --format json --out run.h5
//
// Presets (inputs/README.md): quick = 10 x 5 d, H = 20 d, bulk excludes 5 d,
// 80 tau equilibration + 60 tau sampling; paper = 20 x 10 d, H = 40 d, bulk
// excludes 10 d, 120 + 60 tau (shared/SPEC.md chute geometry).
#include "chute_run.hpp"

namespace bagnold::apps::chute {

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
  check(o.steady_windows >= 1 && o.steady_windows <= 1000,
        fmt::format("--steady-windows {}: expected 1 <= N <= 1000 (steady windows in a row)", o.steady_windows));
  check(o.steady_windows == 1 || o.until_steady > 0, "--steady-windows is an option of --until-steady");
  check(o.until_steady == 0 || (std::isfinite(o.until_steady) && o.until_steady > 0 && o.until_steady <= 1e6),
        fmt::format("--until-steady {:g}: expected 0 (one run) or a flow-time budget 0 < tau <= 1e6", o.until_steady));
}

// The options a stiffness continuation or a ladder stage needs, checked
// before any run directory exists.
void check_continuation(const ChuteOptions& o, const ChutePlan& plan) {
  if (o.kn_start > 0) {
    if (plan.liggghts) throw UsageError("--kn-start: stiffness continuation exists only in the LAMMPS deck");
    if (!(o.kn_start < o.kn))
      throw UsageError(fmt::format("--kn-start = {:g} must be softer than --kn = {:g} (continuation goes stiffer)",
                                   o.kn_start, o.kn));
  }
  if (plan.stage || plan.from_state)
    refuse_packing_flags(o, plan.stage ? "--restart-in" : plan.from_ed_state ? "--ed-state-in" : "--state-in");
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
  if (plan.from_ed_state) {
    if (!o.state_in.empty())
      throw UsageError("--ed-state-in and --state-in: a chute starts from one state");
    if (plan.stage || o.kn_start > 0)
      throw UsageError("--ed-state-in starts from a state at --kn, not with --restart-in or --kn-start");
    check_ed_state_matches(o, plan);
  } else if (plan.from_state) {
    if (plan.stage || o.kn_start > 0)
      throw UsageError("--state-in starts from a state at --kn, not with --restart-in or --kn-start");
    check_state_matches(o);
    // The restart is read by bagnold-lmp whichever engine then runs.
    check_executable("the LAMMPS engine that reads --state-in (not built? set BAGNOLD_LMP)", state_reader(o));
  }
}

// Every input checked, in the order a user fixes them: numbers, engine and
// deck, continuation, outputs, and last the engine executable itself.
ChutePlan plan_chute(const ChuteOptions& o) {
  ChutePlan plan;
  plan.format = parse_format("--format", o.format, {OutputFormat::table, OutputFormat::json});
  plan.preset = preset_named(o.preset);
  validate_numbers(o, plan.preset);
  plan.stage = !o.restart_in.empty();
  plan.from_ed_state = !o.ed_state_in.empty();
  plan.from_state = !o.state_in.empty() || plan.from_ed_state;
  // A run from a state of the same engine measures at once unless told otherwise: the state is the source
  // run's steady end. A state of the other engine is not this one's steady end (soft spheres at 2e5 pack
  // ~0.01 denser than hard ones): it equilibrates as a built chute does.
  plan.t_equil = o.t_equil_given      ? o.t_equil
                 : plan.stage         ? plan.preset.t_stage_equil
                 : plan.from_ed_state ? plan.preset.t_equil
                 : plan.from_state    ? 0.0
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
  if (o.dump_given && plan.from_state)
    throw UsageError(fmt::format("--dump and {}: the decks that start from a state write no dump (the source run's dump "
                                 "shows the same spheres)",
                                 plan.from_ed_state ? "--ed-state-in" : "--state-in"));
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

void apply_engine_defaults(ChuteOptions& o) {
  if (o.engine != "ed") return;
  if (!o.kn_given && o.tc == -1) o.kn = kEdReferenceKn;
  if (!o.restart_in.empty()) return;  // a DE state: no start of its own
  const Preset p = preset_named(o.preset);
  if (!o.u_surface_given) o.u_surface = kEdStartAbove * ed::bagnold_surface_velocity(o.theta, p.H);
  if (!o.t_equil_given && p.H >= 40) {
    o.t_equil = kEdDeepEquilTau;
    o.t_equil_given = true;
  }
}

schema::ChuteSummary run_chute(const ChuteOptions& o) {
  const ChutePlan plan = plan_chute(o);
  if (o.until_steady > 0) {
    check_until_steady(o, plan);
    run_until_steady(o, plan);
    return {};
  }
  return run_chute_once(o, plan);
}

schema::ChuteSummary run_chute_once(const ChuteOptions& o, const ChutePlan& plan) {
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
  if (o.window.quiet) return summary;
  if (plan.format == OutputFormat::json)
    fmt::print("{}\n", summary_json(summary, schema::chute_fields()).dump(2));
  else
    print_chute(summary, o);
  return summary;
}

}  // namespace bagnold::apps::chute

namespace bagnold::apps {


void register_chute(CLI::App& app, bool check_only) {
  using namespace chute;
  auto o = std::make_shared<ChuteOptions>();
  auto* cmd = app.add_subcommand("chute", "Run a DE chute flow in bagnold-lmp and summarise its bulk (B_ij, Z, force ratio)");
  cmd->add_option("--theta", o->theta, "incline angle in degrees (steady flow for ~21-25)")->capture_default_str();
  cmd->add_option("--kn", o->kn, "normal stiffness k_n in mg/d (> 0; --engine ed: the TC duration is its contact time, "
                                 "default 2e12, where the hard-sphere chute is TC-converged)")
      ->capture_default_str()
      ->each([o](const std::string&) { o->kn_given = true; });
  cmd->add_option("--en", o->en, "normal restitution, 0 < e_n <= 1")->capture_default_str();
  cmd->add_option("--et", o->et, "tangential restitution, -1 <= e_t <= 1")->capture_default_str();
  cmd->add_option("--np", o->np, "MPI ranks, launched by $BAGNOLD_MPIRUN ({np} -> N; default: mpirun -np N --oversubscribe); 1 runs without a launcher")->capture_default_str();
  cmd->add_option("--preset", o->preset, "quick (10 x 5 x 20 d, ~2 min on 2 cores) | narrow (10 x 5 x 40 d) | paper (20 x 10 x 40 d)")
      ->capture_default_str();
  cmd->add_option("--out", o->out, "result file (HDF5, written atomically)");
  cmd->add_option("--format", o->format, "table|json")->capture_default_str();
  cmd->add_option("--t-equil", o->t_equil,
                  "equilibration in tau, 0..1e5 (default: the preset's; a stage's: 20; an ED chute's at H = 40: 240)")
      ->each([o](const std::string&) { o->t_equil_given = true; });
  cmd->add_option("--t-sample", o->t_sample, "measurement in tau, >= 4 blocks (12 tau) (default: the preset's)")
      ->each([o](const std::string&) { o->t_sample_given = true; });
  cmd->add_option("--dt-fraction", o->dt_fraction, "dt = t_c / this")->capture_default_str();
  cmd->add_flag("--calibrated", o->calibrated, "damping calibrated for the velocity-Verlet dt (bagnold/silbert)");
  cmd->add_option("--u-surface", o->u_surface,
                  "initial Bagnold-profile surface velocity (-1: the deck's estimate 0.035 * 1.6^(theta - 24) H^1.5; "
                  "--engine ed's default: twice it, a start from above)")
      ->capture_default_str()
      ->each([o](const std::string&) { o->u_surface_given = true; });
  cmd->add_option("--seed", o->seed, "random seed of the packing")
      ->capture_default_str()
      ->each([o](const std::string&) { o->seed_given = true; });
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
  cmd->add_option("--ed-state-in", o->ed_state_in,
                  "start a DE chute from the spheres of this ED chute checkpoint (--checkpoint, or a window's "
                  "w<k>.ckpt of --until-steady) of the same angle, restitution and geometry: hard spheres touch "
                  "without overlap, so the contacts start at zero (the other engine's state as a start; "
                  "inputs/<engine>/chute_from_state.*; the preset's --t-equil by default)");
  cmd->add_option("--restart-out", o->restart_out, "keep the final state as this restart file (written atomically)");
  cmd->add_option("--dump", o->dump_every,
                  "EVERY: write a LAMMPS text dump (id type x y z vx vy vz radius; base spheres type 2) beside --out "
                  "as <out>.dump: a frame at the start of the flow, every EVERY tau of flow, and the final state "
                  "(0 < EVERY <= 1e5 tau; LAMMPS counts it in steps of its dt; --engine lammps and ed)")
      ->each([o](const std::string&) { o->dump_given = true; });
  cmd->add_option("--until-steady", o->until_steady,
                  "TAU: extend the run window by window (each --t-sample long, continued from the last window's "
                  "state) until it is steady by SPEC's test, within TAU of flow in all; the windows land in "
                  "<out>.windows/ and a re-run resumes after the last landed one (needs --out; 0: one run)")
      ->capture_default_str();
  cmd->add_option("--steady-windows", o->steady_windows,
                  "N: with --until-steady, end the run after N steady windows in a row, 1..1000, whose bulk u_x "
                  "does not drift across them beyond 2 % (N >= 3: a line through the window means; each window can "
                  "pass its own 2 % while the flow drifts 2 % a window)")
      ->capture_default_str();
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
    apply_engine_defaults(*o);
    if (!check_only) {
      run_chute(*o);
      return;
    }
    validate_numbers(*o, preset_named(o->preset));
  });
}

}  // namespace bagnold::apps
