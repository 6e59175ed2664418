// bagnold ed: event-driven simulation of sheared rough inelastic hard spheres
// (shared/SPEC.md "ED model"; engine in eventdriven/, design in docs/ed.md).
// With --shear 0 the box is unsheared: elastic equilibrium (e_n = 1,
// e_t = +-1) or homogeneous cooling (every other rule), each with its own
// output (docs/ed.md "Unsheared box").
#include <fstream>
#include <unistd.h>

#include <algorithm>

#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "bagnold/analysis/result_file.hpp"
#include "bagnold/analysis/summary_file.hpp"
#include "bagnold/ed/cooling.hpp"
#include "bagnold/ed/error.hpp"
#include "bagnold/ed/run.hpp"
#include "bagnold/schema/format.hpp"
#include "bagnold/theory/pair_distribution.hpp"
#include "cli_support.hpp"
#include "bagnold/analysis/report.hpp"
#include "commands.hpp"
#include "ed_output.hpp"
#include "summary_json.hpp"

namespace bagnold::apps {
namespace {

// Typed as CLI11 reads them; counts (n, seed) as numbers checked to be
// integers in range here, so a fraction or a negative is named with its range.
struct EdOptions {
  double phi = 0.55, n = 500, en = 0.9, et = 0.9, shear = 1;
  double equilibrate = 2e4, average = 2e4, seed = 1, tc = 0;
  std::string blocks = "auto";  // auto or a count
  std::string out, checkpoint, resume, queue = "tree";
  double checkpoint_every = 0;
  std::vector<double> aspect{1, 1};
  std::string format = "table";
  bool no_rdf = false;
  // Which physics flags were given (they may not be combined with --resume).
  std::vector<std::string> given;
  // Which file flags were given (an empty value is refused, never a default).
  std::vector<std::string> files_given;
  bool checkpoint_every_given = false;
};

std::uint64_t count_of(const std::string& flag, double v, double lo, double hi) {
  if (!(v >= lo && v <= hi) || std::floor(v) != v)
    throw UsageError(fmt::format("{} = {} is outside the valid range: an integer {:.0f} <= {} <= {:.0f}", flag,
                                 schema::format_number(v), lo, flag, hi));
  return static_cast<std::uint64_t>(v);
}

std::uint64_t parse_count(const std::string& flag, const std::string& text, double lo, double hi) {
  return count_of(flag, parse_number(flag, text), lo, hi);
}

bool was_given(const EdOptions& o, const std::string& flag) {
  return std::find(o.given.begin(), o.given.end(), flag) != o.given.end();
}

// The three kinds of run: sheared (Bagnold coefficients), and in an
// unsheared box elastic equilibrium or homogeneous cooling.
enum class Mode { sheared, equilibrium, cooling };

constexpr double kMaxShear = 1e6;  // as ed::check_run_config

double shear_of(const EdOptions& o) {
  if (!(o.shear >= 0.0 && o.shear <= kMaxShear))
    throw UsageError(fmt::format("--shear = {} is outside 0 <= gammadot <= 1e6", schema::format_number(o.shear)));
  return o.shear;
}

Mode mode_of(double shear, double en, double et) {
  if (shear > 0.0) return Mode::sheared;
  return ed::conserves_energy(en, et) ? Mode::equilibrium : Mode::cooling;
}

// Unsheared runs need far less than the sheared defaults (2e4 + 2e4): the
// start-up transient of an elastic box is a few tens of collisions per
// particle, 5e3 of averaging gives g_c to ~0.1 %, and a cooling box must stop
// long before it clusters.
double length_default(Mode mode, bool averaging, double sheared) {
  switch (mode) {
    case Mode::sheared: return sheared;
    case Mode::equilibrium: return averaging ? 5000 : 200;
    case Mode::cooling: return averaging ? 10 : 100;
  }
  return sheared;
}

void refuse_tc_unsheared(const EdOptions& o) {
  if (o.tc != 0.0)
    throw UsageError(fmt::format("--tc = {}: the TC duration is in units of 1/gammadot, and --shear 0 has none "
                                 "(valid with --shear 0: --tc 0)",
                                 schema::format_number(o.tc)));
}

ed::Vec3 aspect_of(const EdOptions& o) {
  if (o.aspect.size() != 2) {
    std::string text;
    for (double r : o.aspect) text += (text.empty() ? "" : ",") + schema::format_number(r);
    throw UsageError(fmt::format("--aspect = '{}' must be two ratios L_y/L_x,L_z/L_x", text));
  }
  return {1.0, o.aspect[0], o.aspect[1]};
}

ed::RunConfig config_from(const EdOptions& o) {
  ed::RunConfig c;
  c.phi = o.phi;
  c.n = count_of("--n", o.n, 2, 2147483648.0);
  c.en = o.en;
  c.et = o.et;
  c.shear = shear_of(o);
  const Mode mode = mode_of(c.shear, c.en, c.et);
  if (mode != Mode::sheared) refuse_tc_unsheared(o);
  c.equilibrate = was_given(o, "--equilibrate") ? o.equilibrate : length_default(mode, false, o.equilibrate);
  c.average = was_given(o, "--average") ? o.average : length_default(mode, true, o.average);
  c.seed = count_of("--seed", o.seed, 0, 9007199254740992.0);
  c.tc = o.tc;
  if (o.blocks == "auto") {
    // 20 blocks, but none shorter than 250 collisions per particle (at least
    // 4): stress fluctuations stay correlated over ~100 collisions per
    // particle, and 20 blocks of 100 underestimated the seed-to-seed scatter
    // of B by 2.7x, blocks of >= 250 by 1.2-1.4x (docs/accuracy.md, "ED: run
    // lengths and error bars").
    c.blocks = static_cast<int>(std::clamp(std::floor(c.average / 250.0), 4.0, 20.0));
  } else {
    c.blocks = static_cast<int>(parse_count("--blocks", o.blocks, 2, 1000));
  }
  c.queue = ed::parse_queue_kind(o.queue);
  c.rdf = !o.no_rdf;
  c.aspect = aspect_of(o);
  ed::check_run_config(c);  // InvalidInput -> usage error
  return c;
}

ed::CoolingConfig cooling_config_from(const EdOptions& o) {
  ed::CoolingConfig c;
  c.phi = o.phi;
  c.n = count_of("--n", o.n, 2, 2147483648.0);
  c.en = o.en;
  c.et = o.et;
  refuse_tc_unsheared(o);
  c.equilibrate = was_given(o, "--equilibrate") ? o.equilibrate : length_default(Mode::cooling, false, 0);
  c.cool = was_given(o, "--average") ? o.average : length_default(Mode::cooling, true, 0);
  if (!(c.cool > 0.0 && c.cool <= ed::kMaxCoolingCollisions))
    throw UsageError(fmt::format("--average = {} is outside 0 < cooling <= {:g} collisions per particle (an unsheared "
                                 "box cooling longer clusters and its T underflows)",
                                 schema::format_number(c.cool), ed::kMaxCoolingCollisions));
  c.seed = count_of("--seed", o.seed, 0, 9007199254740992.0);
  c.segments = o.blocks == "auto" ? 10 : static_cast<int>(parse_count("--blocks", o.blocks, 4, 1000));
  c.queue = ed::parse_queue_kind(o.queue);
  c.aspect = aspect_of(o);
  ed::check_cooling_config(c);  // InvalidInput -> usage error
  return c;
}

// ----- sheared -----

// The sheared run's record (the engine's, in the form it is written) with
// the theory columns, which the engine leaves to its caller.
schema::EdSummary ed_summary(const ed::RunSummary& s, double gc_torquato) {
  schema::EdSummary e = s;
  e.gc_torquato = gc_torquato;
  e.gc_over_torquato = s.gc_collision.mean / gc_torquato;  // NaN without a block, as g_c
  return e;
}

void write_result(const std::string& path, const ed::RunSummary& s, const schema::EdSummary& summary) {
  write_run_file(path, "ed", s, true,
                 [&](analysis::ResultWriter& w) { analysis::write_summary(w, summary, schema::ed_fields()); });
}

void print_table(const ed::RunSummary& s, double gc_torquato) {
  const auto& c = s.config;
  fmt::print("# bagnold ed: N = {}, phi = {}, e_n = {}, e_t = {}, gammadot = {}, t_c = {}, seed = {}\n", c.n, c.phi,
             c.en, c.et, c.shear, c.tc, c.seed);
  fmt::print("status          {}{}\n", schema::to_string(s.status), s.reason.empty() ? "" : "  (" + s.reason + ")");
  fmt::print("collisions      {}  ({:.3g} per second, {:.3g} per CPU second)\n", s.collisions, s.collisions_per_s,
             s.cpu_collisions_per_s);
  // What the JSON has as null (no completed block, g(r) not sampled, not a
  // finite number) is printed as a dash, never as a number such as 0.000.
  // The summary is already in that form (Run::summary()): NaN where not measured.
  auto pm = [](const ed::Estimate& e, int digits) -> std::string {
    if (!std::isfinite(e.mean)) return "\u2014";
    if (!std::isfinite(e.error)) return fmt::format("{:.{}f}", e.mean, digits);
    return fmt::format("{:.{}f} +- {:.{}f}", e.mean, digits, e.error, digits);
  };
  auto value = [](double x) -> std::string { return std::isfinite(x) ? fmt::format("{:.4f}", x) : "\u2014"; };
  fmt::print("T/gd^2          {}   Trot/gd^2 {}\n", pm(s.T, 5), pm(s.Trot, 5));
  fmt::print("B_xx            {}\n", pm(s.Bxx, 4));
  fmt::print("B_yy            {}\n", pm(s.Byy, 4));
  fmt::print("B_zz            {}\n", pm(s.Bzz, 4));
  fmt::print("B_xy            {}\n", pm(s.Bxy, 4));
  fmt::print("g_c collisions  {}   Torquato {:.3f}\n", pm(s.gc_collision, 3), gc_torquato);
  if (c.rdf)
    fmt::print("g_c from g(r)   {} (60 bins, exponential)   {} (60 bins, quadratic)   {} (d/1000 bins)\n",
               pm(s.gc_rdf, 3), pm(s.gc_rdf_quadratic, 3), pm(s.gc_rdf_fine, 3));
  else
    fmt::print("g_c from g(r)   \u2014 (--no-rdf: g(r) not sampled)\n");
  if (c.rdf)
    fmt::print("contact speeds  {} of Maxwellian (gc_flux {}), {} approaching\n", pm(s.contact_speed_ratio, 4),
               pm(s.gc_flux, 3), pm(s.contact_approaching, 4));
  else
    fmt::print("contact speeds  \u2014 (--no-rdf: g(r) not sampled)\n");
  if (c.shear > 0)
    fmt::print("energy balance  dissipation {} vs B_xy {} (steady shear: equal); strain {:.4g}\n", value(s.dissipation),
               value(s.Bxy.mean), s.strain);
  fmt::print("order           Q6 = {:.4f}, q6 = {:.4f}{}\n", s.Q6, s.q6, s.ordered ? "  ORDERED: averages are not of a disordered state" : "");
  fmt::print("overlaps        {} (max {:.3g})\n", s.overlaps, s.max_overlap);
  if (c.tc > 0) fmt::print("TC elastic      {:.4f} of collisions\n", s.tc_fraction);
  std::string understated;
  for (const auto& [name, flag] : {std::pair{"B_xx", s.Bxx_err_understated}, std::pair{"B_yy", s.Byy_err_understated},
                                   std::pair{"B_zz", s.Bzz_err_understated}, std::pair{"B_xy", s.Bxy_err_understated},
                                   std::pair{"Z", s.Z_err_understated}})
    if (flag) understated += (understated.empty() ? "" : ", ") + std::string(name);
  if (!understated.empty())
    fmt::print("blocking        error understated: {} (a blocking level exceeds it by > 2 of its uncertainties)\n",
               understated);
}

std::string schedule_of(const std::string& checkpoint) { return checkpoint + ".json"; }

void record_checkpoint_every(const std::string& checkpoint, double every) {
  analysis::write_file_atomically(schedule_of(checkpoint),
                                  nlohmann::json{{"checkpoint_every", every}}.dump() + "\n");
}

// The schedule a checkpoint was written with; 0 (none) for a checkpoint
// without its sidecar (e.g. copied alone).
double recorded_checkpoint_every(const std::string& checkpoint) {
  std::ifstream in(schedule_of(checkpoint));
  if (!in) return 0.0;
  try {
    const auto doc = nlohmann::json::parse(in);
    const double v = doc.value("checkpoint_every", 0.0);
    return std::isfinite(v) && v > 0 ? v : 0.0;
  } catch (const nlohmann::json::exception&) {
    throw UsageError("--resume: its schedule file " + schedule_of(checkpoint) + " is not valid JSON");
  }
}

// A progress bar on a terminal, redrawn every 1/200 of the run.
class Progress {
 public:
  Progress() : on_(isatty(fileno(stderr)) != 0) {}
  bool on() const { return on_; }
  void show(double fraction, double collisions) const {
    if (!on_) return;
    const int width = 40;
    const int filled = static_cast<int>(fraction * width);
    fmt::print(stderr, "\r[{}{}] {:5.1f}%  {:.3g} collisions", std::string(filled, '#'),
               std::string(width - filled, ' '), 100 * fraction, collisions);
    std::fflush(stderr);
  }
  void clear() const {
    if (on_) fmt::print(stderr, "\r{}\r", std::string(70, ' '));
  }

 private:
  bool on_;
};

// A cooling run: short (tens of collisions per particle), so not checkpointed.
void run_cooling(const EdOptions& o, OutputFormat format) {
  for (const char* flag : {"--checkpoint", "--resume"})
    if (std::find(o.files_given.begin(), o.files_given.end(), flag) != o.files_given.end())
      throw UsageError(std::string(flag) +
                       ": a cooling run (--shear 0, not e_n = 1 with e_t = +-1) is short and is not checkpointed");
  if (o.checkpoint_every != 0.0)
    throw UsageError(fmt::format("--checkpoint-every = {}: a cooling run (--shear 0, not e_n = 1 with e_t = +-1) is "
                                 "short and is not checkpointed (valid: 0)",
                                 schema::format_number(o.checkpoint_every)));
  std::unique_ptr<ed::CoolingRun> run;
  try {
    run = std::make_unique<ed::CoolingRun>(cooling_config_from(o));
  } catch (const ed::InvalidInput& e) {
    throw UsageError(e.what());
  }
  if (!o.out.empty()) check_writable_file("--out", o.out);
  const Progress progress;
  const std::uint64_t chunk = progress.on() ? std::max<std::uint64_t>(1, run->total_collisions() / 200)
                                            : run->total_collisions();
  while (!run->advance(chunk)) progress.show(run->progress(), static_cast<double>(run->collisions()));
  progress.clear();
  const auto s = run->summary();
  if (!o.out.empty()) write_cooling(o.out, s);
  if (format == OutputFormat::json)
    fmt::print("{}\n", cooling_json(s).dump(2));
  else
    print_cooling(s);
}

// What a checkpoint costs against the run between two: a checkpoint of N =
// 256 or 2048 spheres (42 and 295 kB) takes 6-10 ms of wall time, mostly its
// fsync, whatever N (bagnold ed --n 256 --equilibrate 200 --average 200:
// 0.17 s without checkpoints, 3.8 s at K = 1, 33 s at 0.1, 418 s at 0.01; N
// = 2048: +0.6 s for 60 of them, +3.6 s for 600), while a collision takes
// ~1 us (102,400 at N = 256 in 0.10 s of CPU). Checkpoints every K
// collisions per particle thus cost about kCheckpointSeconds / (K N
// kCollisionSeconds) times the run: above kCheckpointRefuseFactor the run is
// refused, above 1 it is warned of.
constexpr double kCheckpointSeconds = 8e-3;
constexpr double kCollisionSeconds = 1e-6;
constexpr double kCheckpointRefuseFactor = 100.0;

double checkpoint_cost_factor(double every, double n) {
  // An interval below one collision is one collision (the run advances no less).
  return kCheckpointSeconds / (std::max(every * n, 1.0) * kCollisionSeconds);
}

// The smallest interval (collisions per particle) at which checkpoints cost
// `factor` times the run between them.
double checkpoint_every_at(double factor, double n) { return kCheckpointSeconds / (factor * n * kCollisionSeconds); }

void check_checkpoint_cost(double every, std::int64_t n) {
  if (!(every > 0)) return;
  const double nn = static_cast<double>(n), factor = checkpoint_cost_factor(every, nn);
  const double lowest = checkpoint_every_at(kCheckpointRefuseFactor, nn), cheap = checkpoint_every_at(1.0, nn);
  if (factor > kCheckpointRefuseFactor)
    throw UsageError(fmt::format(
        "--checkpoint-every = {} collisions per particle: at N = {} a checkpoint (~{:g} ms, mostly its fsync) every {} "
        "collision{} would cost ~{:.0f} times the run between them (~{:g} us a collision); valid: 0 (never) or K >= {} "
        "(checkpoints at most {:g} times the run; K >= {} keeps them below its cost)",
        schema::format_number(every), n, kCheckpointSeconds * 1e3, schema::format_number(every * nn),
        every * nn < 1.0 ? " (so every one)" : "s",
        factor, kCollisionSeconds * 1e6, schema::format_number(lowest), kCheckpointRefuseFactor,
        schema::format_number(cheap)));
  if (factor > 1.0)
    fmt::print(stderr,
               "warning: --checkpoint-every = {}: at N = {} checkpoints (~{:g} ms each) cost ~{:.2g} times the run "
               "between them; K >= {} collisions per particle keeps them below its cost\n",
               schema::format_number(every), n, kCheckpointSeconds * 1e3, factor, schema::format_number(cheap));
}

void run_ed(const EdOptions& o) {
  const auto format = parse_format("--format", o.format, {OutputFormat::table, OutputFormat::json});
  for (const auto& [flag, value] : {std::pair{"--out", &o.out}, std::pair{"--checkpoint", &o.checkpoint},
                                     std::pair{"--resume", &o.resume}})
    if (std::find(o.files_given.begin(), o.files_given.end(), flag) != o.files_given.end() && value->empty())
      throw UsageError(std::string(flag) + " is empty (expected a file path)");
  if (o.resume.empty() && mode_of(shear_of(o), o.en, o.et) == Mode::cooling) return run_cooling(o, format);
  double checkpoint_every = o.checkpoint_every;
  // As --equilibrate and --average: beyond 1e9 collisions per particle the
  // checkpoint interval in collisions overflows its integer.
  if (!(checkpoint_every >= 0.0 && checkpoint_every <= 1e9))
    throw UsageError(fmt::format("--checkpoint-every = {} is outside the valid range 0 <= K <= 1e9 collisions per particle",
                                 schema::format_number(o.checkpoint_every)));
  // A resumed run keeps the schedule it was started with (the checkpoint's
  // sidecar <checkpoint>.json) unless --checkpoint-every says otherwise.
  if (!o.resume.empty() && !o.checkpoint_every_given) checkpoint_every = recorded_checkpoint_every(o.resume);
  if (!o.checkpoint.empty() && !(checkpoint_every > 0))
    throw UsageError("--checkpoint " + o.checkpoint + " needs --checkpoint-every K > 0 (collisions per particle)");
  std::unique_ptr<ed::Run> run;
  try {
    if (!o.resume.empty()) {
      for (const auto& flag : o.given)
        throw UsageError(flag + " cannot be combined with --resume: the checkpoint fixes the run's parameters");
      run = ed::Run::resume(o.resume);
    } else {
      run = std::make_unique<ed::Run>(config_from(o));
    }
  } catch (const ed::InvalidInput& e) {
    throw UsageError(e.what());
  } catch (const ed::CheckpointError& e) {
    throw UsageError(e.what());
  }
  const auto& cfg = run->config();
  std::string checkpoint_path = o.checkpoint;
  if (checkpoint_path.empty()) checkpoint_path = !o.resume.empty() ? o.resume : (o.out.empty() ? "ed.ckpt" : o.out + ".ckpt");
  // Every output is checked before the run: a run must not be lost at its end.
  if (!o.out.empty()) check_writable_file("--out", o.out);
  if (checkpoint_every > 0) check_writable_file("--checkpoint", checkpoint_path);
  check_checkpoint_cost(checkpoint_every, static_cast<std::int64_t>(cfg.n));
  const auto n = static_cast<double>(cfg.n);
  const std::uint64_t ckpt_chunk = checkpoint_every > 0 ? std::max<std::uint64_t>(1, static_cast<std::uint64_t>(checkpoint_every * n)) : 0;
  const Progress progress;
  const std::uint64_t progress_chunk = std::max<std::uint64_t>(1, run->total_collisions() / 200);
  std::uint64_t chunk = progress.on() ? progress_chunk : run->total_collisions();
  if (ckpt_chunk) chunk = std::min(chunk, ckpt_chunk);
  std::uint64_t next_checkpoint = ckpt_chunk ? (run->engine().collisions() / ckpt_chunk + 1) * ckpt_chunk : 0;
  if (ckpt_chunk) record_checkpoint_every(checkpoint_path, checkpoint_every);
  while (!run->advance(chunk)) {
    if (ckpt_chunk && run->engine().collisions() >= next_checkpoint) {
      run->save_checkpoint(checkpoint_path);
      next_checkpoint += ckpt_chunk;
    }
    progress.show(run->progress(), static_cast<double>(run->engine().collisions()));
  }
  progress.clear();
  const auto s = run->summary();
  if (cfg.shear == 0.0) {  // elastic equilibrium (a cooling run is never checkpointed)
    if (!o.out.empty()) write_equilibrium(o.out, s);
    if (ckpt_chunk) run->save_checkpoint(checkpoint_path);
    if (format == OutputFormat::json)
      fmt::print("{}\n", equilibrium_json(s).dump(2));
    else
      print_equilibrium(s);
    return;
  }
  const double gc_t = theory::gc_torquato(cfg.phi);
  const auto summary = ed_summary(s, gc_t);
  if (!o.out.empty()) write_result(o.out, s, summary);
  if (ckpt_chunk) run->save_checkpoint(checkpoint_path);  // the finished state
  if (format == OutputFormat::json)
    fmt::print("{}\n", summary_json(summary, schema::ed_fields()).dump(2));
  else
    print_table(s, gc_t);
}

}  // namespace

void register_ed(CLI::App& app, bool check_only) {
  auto o = std::make_shared<EdOptions>();
  auto* cmd = app.add_subcommand("ed", "Event-driven simple shear of rough inelastic hard spheres (Lees-Edwards); "
                                       "--shear 0: unsheared equilibrium or homogeneous cooling");
  // A physics flag: recorded as given (refused beside --resume, and no mode default replaces it).
  // A number's text is checked before CLI11 converts it, so that a word is
  // named as such (its range is checked, and named, once converted).
  const CLI::Validator number(
      [](std::string& text) {
        std::size_t used = 0;
        try {
          (void)std::stod(text, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        return used == text.size() && !text.empty() ? std::string() : "'" + text + "' is not a number";
      },
      "NUMBER");
  auto physics = [&](const char* name, auto& value, const char* help) {
    const std::string flag = name;
    auto* opt = cmd->add_option(name, value, help)->capture_default_str()->each(
        [o, flag](const std::string&) { o->given.push_back(flag); });
    using T = std::decay_t<decltype(value)>;
    if constexpr (std::is_same_v<T, double> || std::is_same_v<T, std::vector<double>>) opt->check(number);
    return opt;
  };
  physics("--phi", o->phi, "volume fraction, 0 < phi <= 0.62");
  physics("--n", o->n, "number of spheres (box side >= 6 d)");
  physics("--en", o->en, "normal restitution, 0 < e_n <= 1");
  physics("--et", o->et, "tangential restitution, -1 (smooth) <= e_t <= 1 (rough)");
  physics("--shear", o->shear,
          "shear rate 0 <= gammadot <= 1e6 (B and T are reported per gammadot^2); 0 = unsheared box: elastic "
          "equilibrium for e_n = 1, e_t = +-1 (Z, g_c vs Carnahan-Starling), else homogeneous cooling (Haff rate vs "
          "Enskog)");
  physics("--equilibrate", o->equilibrate,
          "equilibration, collisions per particle (unsheared default: 200 in equilibrium, 100 elastic smooth before "
          "a cooling)");
  physics("--average", o->average,
          "averaging, collisions per particle (unsheared default: 5000 in equilibrium; cooling: its length, default "
          "10, at most 200)");
  physics("--seed", o->seed, "random seed of the initial packing and velocities");
  physics("--tc", o->tc,
          "TC model: collisions within t_c (units 1/gammadot) of a particle's previous one are elastic; 0 = off "
          "(sheared only)");
  physics("--blocks", o->blocks,
          "blocks for the error bars (auto: 20, fewer if a block would be shorter than 250 collisions per particle, "
          "at least 4; cooling: 10 segments, 4..1000)");
  physics("--queue", o->queue, "event queue: tree | linear (reference, slow)");
  physics("--aspect", o->aspect, "box side ratios L_y/L_x,L_z/L_x (each in (0.1, 10))")->delimiter(',');
  // An empty value of a number is refused, never read as 0 (the file flags below name their own).
  refuse_empty_values(*cmd);
  cmd->add_flag("--no-rdf", o->no_rdf, "skip g(r) sampling (the g(r)-based keys are null)");
  auto file_flag = [o](const char* name) { return [o, name](const std::string&) { o->files_given.push_back(name); }; };
  cmd->add_option("--out", o->out, "HDF5 result file (written atomically)")->each(file_flag("--out"));
  refuse_empty_value(cmd->add_option("--checkpoint-every", o->checkpoint_every,
                                     "write a checkpoint every K collisions per particle (0 = never; a resumed run "
                                     "keeps its schedule)"))
      ->capture_default_str()
      ->each([o](const std::string&) { o->checkpoint_every_given = true; });
  cmd->add_option("--checkpoint", o->checkpoint, "checkpoint path (default: the --resume file, else <out>.ckpt or ed.ckpt)")
      ->each(file_flag("--checkpoint"));
  cmd->add_option("--resume", o->resume, "continue from a checkpoint (its parameters and checkpoint schedule are used)")
      ->each(file_flag("--resume"));
  cmd->add_option("--format", o->format, "table|json")->capture_default_str();
  cmd->callback([o, check_only] {
    if (!check_only) return run_ed(*o);
    // A campaign's ED runs are sheared: its report compares Bagnold
    // coefficients, which an unsheared box does not have.
    if (shear_of(*o) == 0.0)
      throw UsageError(fmt::format("--shear = {} is outside 0 < gammadot <= 1e6 for a campaign run (an unsheared "
                                   "box, equilibrium or cooling, runs with `bagnold ed` alone)",
                                   o->shear));
    try {
      (void)config_from(*o);
    } catch (const ed::InvalidInput& e) {
      throw UsageError(e.what());
    }
  });
}

}  // namespace bagnold::apps
