// bagnold chute --until-steady TAU: a chute run extended window by window
// until SPEC's steady test (analysis/steady.hpp) holds. Chute flows relax
// over hundreds of tau at H = 40 (shared/SPEC.md, "Steady chutes"), longer
// than a planned run can guess, so the run measures, judges and continues:
// window 0 is the run as the options plan it; window k > 0 continues window
// k - 1's final state with no equilibration and measures the same length
// again (DE: a stage of inputs/lammps/chute_continue.lmp at the same k_n;
// ED: the engine's checkpoint, measured afresh). It stops at the first
// steady window, at a window that cannot flow on (failed, no flow,
// collapsed), or before a window that would pass the budget: then the run is
// transient and --out says so.
//
// Every window lands in <out>.windows/ as w<k>.h5 beside its state (DE
// w<k>.restart with its sidecar, ED w<k>.ckpt), the state first: a re-run
// with the same options skips the landed windows and starts after the last
// one, so a killed run loses at most the window it was in.
#include "chute_deck.hpp"
#include "chute_run.hpp"
#include "bagnold/analysis/statistics.hpp"
#include "bagnold/analysis/steady.hpp"

namespace bagnold::apps::chute {

namespace {

fs::path windows_dir(const ChuteOptions& o) { return fs::path(o.out).replace_extension(".windows"); }

fs::path window_file(const fs::path& dir, int k, const char* ext) { return dir / fmt::format("w{}{}", k, ext); }

bool is_ed(const ChutePlan& plan) { return plan.engine.name == "ed"; }

fs::path continue_deck_beside(const std::string& deck) {
  return fs::path(deck).parent_path() / fs::path(default_continue_deck()).filename();
}

// What defines the flow a folder of windows holds: a re-run with other
// values must not continue it. The deck is named by its path and by its
// physics fingerprint (deck_physics_fingerprint): identity_differences judges
// the deck by the fingerprint.
nlohmann::json run_identity(const ChuteOptions& o) {
  return {{"engine", o.engine},     {"theta", o.theta},         {"kn", o.kn},
          {"en", o.en},             {"et", o.et},               {"preset", o.preset},
          {"seed", o.seed},         {"tc", o.tc},               {"dt_fraction", o.dt_fraction},
          {"calibrated", o.calibrated}, {"u_surface", o.u_surface}, {"kn_start", o.kn_start},
          {"restart_in", o.restart_in.empty() ? "" : fs::absolute(o.restart_in).string()},
          {"kn_from", o.kn_from},   {"state_in", o.state_in.empty() ? "" : fs::absolute(o.state_in).string()},
          {"ed_state_in", o.ed_state_in.empty() ? "" : fs::absolute(o.ed_state_in).string()},
          {"t_equil", o.t_equil_given ? o.t_equil : -1.0}, {"t_sample", o.t_sample_given ? o.t_sample : -1.0},
          {"deck", o.deck.empty() ? "" : fs::absolute(o.deck).string()},
          {"deck_physics", o.deck.empty() ? "" : deck_physics_fingerprint(o.deck)}};
}

// A recorded string value; an absent key is an unused one ("").
std::string recorded_string(const nlohmann::json& have, const std::string& key, const fs::path& record) {
  if (!have.contains(key)) return std::string();
  if (!have[key].is_string())
    throw UsageError(fmt::format("--until-steady: {} records {} as {}, not a string; remove {} to start afresh",
                                 record.string(), key, have[key].dump(), record.parent_path().string()));
  return have[key].get<std::string>();
}

// The keys in which a record `have` differs from `want`, as "key value (was
// value)". An absent key matches where this run leaves it unused (""). A
// deck is the same deck when its physics is: a deck edited in place that
// changes the physics is another run, and a study whose engine and decks
// were copied to another folder continues.
std::string identity_differences(const nlohmann::json& have, const nlohmann::json& want, const fs::path& record) {
  std::string differ;
  const auto add = [&](const std::string& key, const nlohmann::json& value) {
    differ += fmt::format("{}{} {} (was {})", differ.empty() ? "" : ", ", key, value.dump(),
                          have.contains(key) ? have[key].dump() : "absent");
  };
  for (auto it = want.begin(); it != want.end(); ++it) {
    const std::string& key = it.key();
    if (key == "deck_physics") continue;  // judged with "deck"
    if (key == "deck") {
      const std::string was = recorded_string(have, "deck", record);
      const std::string now = it.value().get<std::string>();
      if (was.empty() || now.empty()) {
        if (was != now) add(key, it.value());
        continue;
      }
      const std::string physics = want["deck_physics"].get<std::string>();
      std::string was_physics = recorded_string(have, "deck_physics", record);
      if (was_physics.empty() && was == now) was_physics = physics;  // a record without the key: the path decides
      if (was_physics.empty() && fs::is_regular_file(was)) was_physics = deck_physics_fingerprint(was);
      if (was_physics != physics)
        differ += fmt::format("{}deck {} of physics {} (was {} of physics {})", differ.empty() ? "" : ", ", now,
                              physics, was, was_physics.empty() ? "unknown" : was_physics);
      continue;
    }
    if (!have.contains(key)) {
      if (it.value().is_string() && it.value().get<std::string>().empty()) continue;
      add(key, it.value());
    } else if (have[key] != it.value()) {
      add(key, it.value());
    }
  }
  return differ;
}

void claim_folder(const ChuteOptions& o, const fs::path& dir) {
  const fs::path id = dir / "run.json";
  const nlohmann::json want = run_identity(o);
  if (fs::exists(id)) {
    nlohmann::json have;
    try {
      std::ifstream in(id);
      have = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception&) {
      throw UsageError(fmt::format("--until-steady: {} is not a windows record (not JSON); remove {} to start afresh",
                                   id.string(), dir.string()));
    }
    if (have != want) {
      if (!have.is_object())
        throw UsageError(fmt::format("--until-steady: {} is not a windows record (not a JSON object); remove {} to "
                                     "start afresh",
                                     id.string(), dir.string()));
      const std::string differ = identity_differences(have, want, id);
      if (differ.empty()) {
        // The same run under other names (keys it leaves unused, its deck in another folder): record today's.
        analysis::write_file_atomically(id.string(), want.dump(1) + "\n");
        return;
      }
      throw UsageError(fmt::format("--until-steady: {} holds the windows of another run ({}); give another --out or "
                                   "remove the folder",
                                   dir.string(), differ));
    }
    return;
  }
  fs::create_directories(dir);
  analysis::write_file_atomically(id.string(), want.dump(1) + "\n");
}

// How the run's window 0 starts, in words a report can group by: a state
// (a restart or --state-in by file name, an ED state by its folder and file
// name) or a built chute's surface velocity.
std::string start_of(const ChuteOptions& o) {
  if (!o.restart_in.empty())
    return fmt::format("restart {} (k_n {:g})", fs::path(o.restart_in).filename().string(), o.kn_from);
  if (!o.state_in.empty()) return "state " + fs::path(o.state_in).filename().string();
  if (!o.ed_state_in.empty()) {
    // A window's checkpoint is named w<k>.ckpt in every chain: its folder names the chain.
    const fs::path p = fs::absolute(o.ed_state_in).lexically_normal();
    return "ED state " + (p.parent_path().filename() / p.filename()).string();
  }
  std::string s = o.u_surface < 0 ? std::string("u_surface: the deck's estimate") : fmt::format("u_surface {:g}", o.u_surface);
  if (o.kn_start > 0) s += fmt::format(", built at k_n {:g}", o.kn_start);
  return s;
}

// The options of window k: window 0 the run as given, later ones the
// previous window's state continued without equilibration.
ChuteOptions window_options(const ChuteOptions& o, const ChutePlan& plan, const fs::path& dir, int k,
                            double flow_before) {
  ChuteOptions w = o;
  w.until_steady = 0;
  w.steady_windows = 1;
  w.out = window_file(dir, k, ".h5").string();
  w.restart_out.clear();
  w.window.index = k;
  w.window.budget = o.until_steady;
  w.window.flow_before = flow_before;
  w.window.start = start_of(o);
  w.window.quiet = true;
  if (is_ed(plan)) {
    w.window.ed_final_checkpoint = window_file(dir, k, ".ckpt").string();
    if (k > 0) w.window.ed_continue = window_file(dir, k - 1, ".ckpt").string();
  } else {
    w.restart_out = window_file(dir, k, ".restart").string();
    if (k > 0) {
      w.restart_in = window_file(dir, k - 1, ".restart").string();
      w.kn_from = o.kn;
      w.kn_start = 0;
      w.state_in.clear();
      w.ed_state_in.clear();
      // A stage's own deck continues; a built chute continues with chute_continue.lmp beside its deck.
      if (o.restart_in.empty()) w.deck = o.deck.empty() ? std::string() : continue_deck_beside(o.deck).string();
    }
  }
  if (k > 0) {
    // The packing was built (or read) by the first window; later ones continue it.
    w.u_surface_given = w.seed_given = false;
    w.t_equil = 0;
    w.t_equil_given = true;
    w.t_sample = plan.t_sample;
    w.t_sample_given = true;
  }
  return w;
}

// Landed: its result and its state, or its result and a later window's
// result (its state was continued; a study may prune states but the last).
// The flow window k covers, without the checks of a plan (a landed window's
// predecessor may have no state left): window 0 is the run as planned, a
// later one continues a state (DE: a stage at the same k_n) without
// equilibration and measures as long.
double window_span(const ChuteOptions& w, const ChutePlan& plan, int k) {
  if (k == 0) return planned_flow_tau(w, plan);
  ChutePlan later = plan;
  later.stage = !is_ed(plan);
  later.from_state = later.from_ed_state = false;
  later.t_equil = 0;
  return planned_flow_tau(w, later);
}

bool landed(const ChutePlan& plan, const fs::path& dir, int k) {
  return fs::exists(window_file(dir, k, ".h5")) &&
         (fs::exists(window_file(dir, k, is_ed(plan) ? ".ckpt" : ".restart")) ||
          fs::exists(window_file(dir, k + 1, ".h5")));
}

// A window whose flow cannot go on to a steady state.
bool ends_the_run(schema::Status s) {
  return s == schema::Status::steady || s == schema::Status::failed || s == schema::Status::no_flow ||
         s == schema::Status::collapsed;
}

std::string verdict_line(const schema::ChuteSummary& s) {
  std::string line = schema::to_string(s.status);
  if (!s.reason.empty()) line += ": " + s.reason;
  return line;
}

}  // namespace

WindowDrift window_drift(const std::vector<schema::ChuteSummary>& last) {
  WindowDrift d;
  std::vector<std::pair<double, schema::Estimate>> pts;
  double mean = 0;
  for (std::size_t i = 0; i < last.size(); ++i) {
    pts.push_back({static_cast<double>(i), last[i].ux});
    mean += last[i].ux.mean / static_cast<double>(last.size());
  }
  const analysis::LinearFit f = analysis::fit_line(pts, INFINITY);
  if (!f.ok || !(std::fabs(mean) > 0)) return d;
  const double n = static_cast<double>(last.size());
  d.known = true;
  d.change = {f.slope.mean * n / mean, f.slope.error * n / std::fabs(mean)};
  d.beyond = std::fabs(d.change.mean) > analysis::kTrendLimit && std::fabs(d.change.mean) > 2 * d.change.error;
  return d;
}

void check_until_steady(const ChuteOptions& o, const ChutePlan& plan) {
  if (o.out.empty())
    throw UsageError("--until-steady needs --out: its windows land beside it in <out>.windows/, and a re-run resumes "
                     "from them");
  if (plan.liggghts)
    throw UsageError("--until-steady: a LIGGGHTS chute cannot continue a restart here (valid engines: lammps, ed)");
  if (o.dump_given) throw UsageError("--until-steady and --dump: a windowed run writes no dump (dump one window's "
                                     "state with a run from its restart)");
  if (is_ed(plan) && (!o.resume.empty() || !o.checkpoint.empty() || o.checkpoint_every != 0))
    throw UsageError("--until-steady keeps an ED chute's state at the end of every window (<out>.windows/w<k>.ckpt): "
                     "give no --checkpoint, --checkpoint-every or --resume");
  if (!is_ed(plan) && !o.deck.empty() && o.restart_in.empty() && !fs::is_regular_file(continue_deck_beside(o.deck)))
    throw UsageError(fmt::format("--until-steady with --deck {}: the windows after the first continue its restart "
                                 "with {} beside it, which does not exist (copy inputs/lammps/chute_continue.lmp "
                                 "there)",
                                 o.deck, continue_deck_beside(o.deck).string()));
  const double first = planned_flow_tau(o, plan);
  if (o.until_steady < first)
    throw UsageError(fmt::format("--until-steady {:g}: expected a budget of at least the first window's flow, "
                                 "{:g} tau (set-up, --t-equil and --t-sample)",
                                 o.until_steady, first));
}

void run_until_steady(const ChuteOptions& o, const ChutePlan& plan) {
  const fs::path dir = windows_dir(o);
  claim_folder(o, dir);
  const auto start = std::chrono::steady_clock::now();
  double flow = 0;
  int k = 0, in_a_row = 0;
  schema::ChuteSummary s;
  std::vector<schema::ChuteSummary> run_of_steady;  // the steady windows in a row, for their drift
  WindowDrift drift;
  for (;; ++k) {
    ChuteOptions w = window_options(o, plan, dir, k, flow);
    const double span = window_span(w, plan, k);
    w.window.flow_after = flow + span;
    const std::string h5 = w.out;
    if (landed(plan, dir, k)) {
      // Judged as the report judges it: a window written before SPEC's steady test is judged by it now.
      s = analysis::chute_run_of(analysis::ResultFile::read(h5), h5);
      fmt::print(stderr, "chute: window {} (flow {:.0f}-{:.0f} of {:g} tau) landed before: {}\n", k, flow, flow + span,
                 o.until_steady, verdict_line(s));
    } else {
      fmt::print(stderr, "chute: window {} (flow {:.0f}-{:.0f} of {:g} tau) ...\n", k, flow, flow + span,
                 o.until_steady);
      try {
        s = run_chute_once(w, plan_chute(w));
      } catch (const std::runtime_error&) {
        // A failed window's result file says why; --out is that file.
        if (fs::exists(h5)) copy_atomically(h5, o.out);
        throw;
      }
      fmt::print(stderr, "chute: window {}: {}\n", k, verdict_line(s));
    }
    flow += span;
    in_a_row = s.status == schema::Status::steady ? in_a_row + 1 : 0;
    if (in_a_row == 0) run_of_steady.clear();
    else run_of_steady.push_back(s);
    if (static_cast<int>(run_of_steady.size()) > o.steady_windows) run_of_steady.erase(run_of_steady.begin());
    // N >= 3 steady windows must also not drift together (two windows make no line).
    drift = in_a_row >= o.steady_windows && o.steady_windows >= 3 ? window_drift(run_of_steady) : WindowDrift{};
    if (drift.beyond)
      fmt::print(stderr, "chute: windows {}-{} are steady one by one but u_x drifts {:+.2f} +- {:.2f} % across them\n",
                 k - o.steady_windows + 1, k, 100 * drift.change.mean, 100 * drift.change.error);
    if (s.status == schema::Status::steady ? in_a_row >= o.steady_windows && !drift.beyond : ends_the_run(s.status))
      break;
    if (flow + window_span(window_options(o, plan, dir, k + 1, flow), plan, k + 1) > o.until_steady + 1e-9) break;
  }
  const bool steady = s.status == schema::Status::steady && in_a_row >= o.steady_windows && !drift.beyond;
  const std::string deciding = window_file(dir, k, ".h5").string();
  copy_atomically(deciding, o.out);
  if (!o.restart_out.empty() && !is_ed(plan)) {
    copy_atomically(window_file(dir, k, ".restart").string(), o.restart_out);
    copy_atomically(sidecar_of(window_file(dir, k, ".restart").string()), sidecar_of(o.restart_out));
  }
  s.out = o.out;
  s.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string how =
      steady ? fmt::format("steady in window {} of {}{}, after {:.0f} tau of flow (budget {:g})", k, k + 1,
                           o.steady_windows > 1 ? fmt::format(" ({} in a row)", o.steady_windows) : std::string(),
                           flow, o.until_steady)
      : s.status == schema::Status::steady && drift.beyond
          ? fmt::format("not steady within the budget: the last {} windows pass one by one, but u_x drifts {:+.2f} "
                        "+- {:.2f} % across them ({} windows, {:.0f} of {:g} tau of flow)",
                        o.steady_windows, 100 * drift.change.mean, 100 * drift.change.error, k + 1, flow,
                        o.until_steady)
      : s.status == schema::Status::steady
          ? fmt::format("steady in the last {} of {} windows, not the {} in a row asked for, within the budget ({:.0f} "
                        "of {:g} tau of flow)",
                        in_a_row, k + 1, o.steady_windows, flow, o.until_steady)
      : ends_the_run(s.status)
          ? fmt::format("{} in window {}, after {:.0f} tau of flow", schema::to_string(s.status), k, flow)
          : fmt::format("not steady within the budget: {} windows, {:.0f} of {:g} tau of flow; the last one {}", k + 1,
                        flow, o.until_steady, verdict_line(s));
  if (plan.format == OutputFormat::json) {
    nlohmann::json doc = summary_json(s, schema::chute_fields());
    doc["until_steady"] = {{"budget_tau", o.until_steady}, {"window", k},        {"windows", k + 1},
                           {"steady_in_a_row", in_a_row},
                           {"drift", drift.known ? nlohmann::json{{"ux_change", drift.change.mean},
                                                                  {"ux_change_err", drift.change.error},
                                                                  {"beyond", drift.beyond}}
                                                 : nlohmann::json()},
                           {"flow_tau", flow},             {"steady", steady},   {"windows_dir", dir.string()},
                           {"verdict", how}};
    fmt::print("{}\n", doc.dump(2));
  } else {
    print_chute(s, o);
    fmt::print("until-steady     {}; windows in {}\n", how, dir.string());
  }
}

}  // namespace bagnold::apps::chute
