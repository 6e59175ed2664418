// bagnold chute --engine ed: the event-driven chute, planned, run in this
// process, checkpointed and summarised (chute_run.hpp).
#include "chute_run.hpp"
#include "chute_dump.hpp"

namespace bagnold::apps::chute {

namespace {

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

}  // namespace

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
  if (plan.from_ed_state)
    throw UsageError("--ed-state-in starts a DE chute; an ED chute continues its own checkpoint with --resume");
  if (plan.from_state) throw UsageError("--state-in: an ED chute starts from a DE state with --restart-in and --kn-from");
  if (!o.deck.empty()) throw UsageError("--deck: an ED chute runs no deck");
  if (o.np != 1) throw UsageError(fmt::format("--np {}: the ED chute is serial (valid: 1)", o.np));
  if (plan.stage) {
    // A DE state as the start: bagnold-lmp reads the restart (chute_state.lmp).
    if (!fs::is_regular_file(o.restart_in))
      throw UsageError(fmt::format("--restart-in {}: no such restart file", o.restart_in));
    if (!(o.kn_from > 0))
      throw UsageError("--restart-in needs --kn-from: the k_n of the DE state it holds");
    refuse_packing_flags(o, "--restart-in");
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

void write_ed_parameters(analysis::ResultWriter& w, const ChuteOptions& o, const ChutePlan& plan) {
  const EdChuteConfig c = ed_chute_config(o, plan);
  write_chute_parameters(w, o, plan, ed_kn(o), plan.stage ? o.kn_from : ed_kn(o), 1);
  for (const auto& [key, value] : {std::pair{"tc", c.tc}, std::pair{"sample_every", c.sample_every},
                                   std::pair{"max_collision_rate", c.max_collision_rate},
                                   std::pair{"u_surface", c.u_surface}})
    w.parameter(key, value);
  write_dump_parameters(w, o);
}

schema::ChuteSummary run_ed_chute(const ChuteOptions& o, const ChutePlan& plan) {
  const EdChuteConfig config = ed_chute_config(o, plan);
  const auto start = std::chrono::steady_clock::now();
  std::unique_ptr<EdChute> chute;
  try {
    if (!o.window.ed_continue.empty()) {
      chute = EdChute::continue_from(o.window.ed_continue, config);
    } else if (!o.resume.empty()) {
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
  // A window's state for the next one, kept before its result lands (a landed window has its state).
  if (!o.window.ed_final_checkpoint.empty() && chute->failure() == schema::Status::running)
    chute->save_checkpoint(o.window.ed_final_checkpoint);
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
  if (!o.window.quiet && plan.format == OutputFormat::json) {
    fmt::print("{}\n", summary_json(summary, schema::chute_fields()).dump(2));
  } else if (!o.window.quiet) {
    print_chute(summary, o);
    fmt::print("ed               {} collisions ({} with the base, {} elastic by TC), {} events, t_c = {:g} tau, "
               "max overlap {:.3g}\n",
               engine.collisions(), engine.base_collisions(), engine.tc_collisions(), engine.events(), config.tc,
               engine.max_overlap_at_contact());
  }
  if (chute->failure() != schema::Status::running)
    throw std::runtime_error(fmt::format("ED chute {}: {}", schema::to_string(summary.status), summary.reason));
  return summary;
}

}  // namespace bagnold::apps::chute
