// bagnold chute: the DE deck, its variables and launch, and the summary and
// result file of a DE run (chute_run.hpp).
#include "chute_run.hpp"

#include "bagnold/analysis/steady.hpp"
#include "bagnold/schema/blocking.hpp"

namespace bagnold::apps::chute {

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
double planned_flow_tau(const ChuteOptions& o, const ChutePlan& plan) {
  if (plan.engine.name == "ed") return plan.t_equil + plan.t_sample;
  // Set-up ~5 tau (inputs/README.md); continuation adds ramp_tau 4 + t_after_ramp 10, a stage its
  // ramp_tau 2 (deck defaults).
  return plan.from_state ? plan.t_equil + plan.t_sample
         : plan.stage    ? 2.0 + plan.t_equil + plan.t_sample
                         : 5.2 + plan.t_equil + plan.t_sample + (o.kn_start > 0 ? 14.0 : 0.0);
}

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
    EngineProgress progress(dir.path() + "/" + plan.engine.log_file, planned_flow_tau(o, plan),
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
  if (plan.from_ed_state) {
    // Not state_in_fingerprint: that names the engine cross-check's pairs, and this run is a chute of its own.
    w.parameter("ed_state_in", fs::absolute(o.ed_state_in).string());
    w.parameter("ed_state_in_fingerprint", deck_fingerprint(o.ed_state_in));
  } else if (plan.from_state) {
    w.parameter("state_in", fs::absolute(o.state_in).string());
    w.parameter("state_in_fingerprint", deck_fingerprint(o.state_in));
  }
  w.parameter("seed", static_cast<std::int64_t>(o.seed));
  w.parameter("engine", plan.engine.name);
  if (o.window.index >= 0) {
    // A window of --until-steady: which one, and the flow (tau) before it within the budget.
    w.parameter("until_steady_tau", o.window.budget);
    w.parameter("window", static_cast<std::int64_t>(o.window.index));
    w.parameter("flow_before_tau", o.window.flow_before);
    w.parameter("flow_after_tau", o.window.flow_after);
    w.parameter("until_steady_start", o.window.start);
  }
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
  // SPEC's steady test over the fix's own: a flow the fix calls steady whose
  // force balance or trends miss is transient, with what misses as its reason.
  analysis::SteadyInput in{c.tan_theta_check, c.ux, c.ux_trend, number(doc.value("blocks", nlohmann::json())), {}};
  if (doc.contains("block_series") && doc["block_series"].contains("gammadot"))
    for (const auto& g : doc["block_series"]["gammadot"]) in.gammadot_blocks.push_back(number(g));
  analysis::judge_steady(c, in);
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

}  // namespace bagnold::apps::chute
