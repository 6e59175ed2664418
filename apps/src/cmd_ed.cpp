// bagnold ed: event-driven simulation of sheared rough inelastic hard spheres
// (shared/SPEC.md "ED model"; engine in eventdriven/, design in docs/ed.md).
#include <fstream>
#include <unistd.h>

#include <algorithm>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "bagnold/analysis/result_file.hpp"
#include "bagnold/ed/error.hpp"
#include "bagnold/ed/run.hpp"
#include "bagnold/theory/pair_distribution.hpp"
#include "cli_support.hpp"
#include "bagnold/analysis/report.hpp"
#include "commands.hpp"

namespace bagnold::apps {
namespace {

struct EdOptions {
  std::string phi = "0.55", n = "500", en = "0.9", et = "0.9", shear = "1";
  std::string equilibrate = "2e4", average = "2e4", seed = "1", tc = "0", blocks = "auto";
  std::string out, checkpoint, resume, queue = "tree";
  std::string checkpoint_every = "0";
  std::string aspect = "1,1";
  std::string format = "table";
  bool no_rdf = false;
  // Which physics flags were given (they may not be combined with --resume).
  std::vector<std::string> given;
  // Which file flags were given (an empty value is refused, never a default).
  std::vector<std::string> files_given;
  bool checkpoint_every_given = false;
};

std::uint64_t parse_count(const std::string& flag, const std::string& text, double lo, double hi) {
  const double v = parse_number(flag, text);
  if (!(v >= lo && v <= hi) || std::floor(v) != v)
    throw UsageError(fmt::format("{} = {} is outside the valid range: an integer {} <= {} <= {:g}", flag, text, lo,
                                 flag, hi));
  return static_cast<std::uint64_t>(v);
}

ed::RunConfig config_from(const EdOptions& o) {
  ed::RunConfig c;
  c.phi = parse_number("--phi", o.phi);
  c.n = parse_count("--n", o.n, 2, 2147483648.0);
  c.en = parse_number("--en", o.en);
  c.et = parse_number("--et", o.et);
  c.shear = parse_number("--shear", o.shear);
  if (!(c.shear > 0.0))
    throw UsageError(fmt::format("--shear = {} is outside the valid range gammadot > 0", o.shear));
  c.equilibrate = parse_number("--equilibrate", o.equilibrate);
  c.average = parse_number("--average", o.average);
  c.seed = parse_count("--seed", o.seed, 0, 9007199254740992.0);
  c.tc = parse_number("--tc", o.tc);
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
  const auto ratios = parse_number_list("--aspect", o.aspect);
  if (ratios.size() != 2)
    throw UsageError(fmt::format("--aspect = '{}' must be two ratios L_y/L_x,L_z/L_x", o.aspect));
  c.aspect = {1.0, ratios[0], ratios[1]};
  ed::check_run_config(c);  // InvalidInput -> usage error
  return c;
}

nlohmann::json to_json(const ed::RunSummary& s, double gc_torquato) {
  const auto& c = s.config;
  nlohmann::json j = {{"status", s.status},
                      {"phi", c.phi},
                      {"n", c.n},
                      {"en", c.en},
                      {"et", c.et},
                      {"shear", c.shear},
                      {"tc", c.tc},
                      {"seed", c.seed},
                      {"equilibrate", c.equilibrate},
                      {"average", c.average},
                      {"collisions", s.collisions},
                      {"collisions_per_s", s.collisions_per_s},
                      {"cpu_collisions_per_s", s.cpu_collisions_per_s},
                      {"time", s.time}};
  if (!s.reason.empty()) j["reason"] = s.reason;
  // No completed block (a run that collapsed early): no estimate, null.
  auto est = [&](const std::string& name, const ed::Estimate& e) {
    j[name] = s.blocks_done > 0 ? nlohmann::json(e.value) : nlohmann::json(nullptr);
    j[name + "_err"] = s.blocks_done > 1 ? nlohmann::json(e.error) : nlohmann::json(nullptr);
  };
  est("T", s.T);
  est("Trot", s.Trot);
  est("Bxx", s.Bxx);
  est("Byy", s.Byy);
  est("Bzz", s.Bzz);
  est("Bxy", s.Bxy);
  est("Bxx_over_Byy", s.Bxx_over_Byy);
  est("Z", s.Z);
  est("collision_rate", s.collision_rate);
  est("gc_collision", s.gc_collision);
  // g(r)-based estimates: null when g(r) was not sampled (--no-rdf).
  for (const auto& [name, e] : {std::pair{"gc_rdf", &s.gc_rdf}, std::pair{"gc_rdf_fine", &s.gc_rdf_fine},
                                std::pair{"gc_rdf_quadratic", &s.gc_rdf_quadratic}, std::pair{"gc_flux", &s.gc_flux},
                                std::pair{"contact_speed_ratio", &s.contact_speed_ratio},
                                std::pair{"contact_approaching", &s.contact_approaching}}) {
    est(name, *e);
    if (!c.rdf) j[name] = j[std::string(name) + "_err"] = nullptr;
  }
  j["gc_torquato"] = gc_torquato;
  j["blocks"] = s.blocks_done;
  j["gc_over_torquato"] = s.blocks_done ? nlohmann::json(s.gc_collision.value / gc_torquato) : nlohmann::json(nullptr);
  j["gc_agreement"] = s.blocks_done && c.rdf ? nlohmann::json(s.gc_rdf.value / s.gc_collision.value - 1.0)
                                             : nlohmann::json(nullptr);
  j["Q6"] = s.Q6;
  j["q6"] = s.q6;
  j["ordered"] = s.ordered;
  j["overlaps"] = s.overlaps;
  j["max_overlap"] = s.max_overlap;
  j["tc_fraction"] = s.tc_fraction;
  // Energy balance of steady shear (dissipation = B_xy) and the jamming diagnostic.
  j["dissipation"] = s.blocks_done ? nlohmann::json(s.dissipation) : nlohmann::json(nullptr);
  j["strain"] = s.strain;
  j["collisions_per_strain"] = s.collisions_per_strain;
  return j;
}

void write_result(const std::string& path, const ed::RunSummary& s, double gc_torquato) {
  analysis::ResultWriter w(path, "ed");
  w.set_status(s.status == "complete"          ? analysis::status::complete
               : s.status == "no-steady-state" ? analysis::status::no_steady_state
                                               : analysis::status::collapsed,
               s.reason);
  const auto& c = s.config;
  w.parameter("phi", c.phi);
  w.parameter("n", static_cast<std::int64_t>(c.n));
  w.parameter("en", c.en);
  w.parameter("et", c.et);
  w.parameter("shear", c.shear);
  w.parameter("tc", c.tc);
  w.parameter("seed", static_cast<std::int64_t>(c.seed));
  w.parameter("equilibrate", c.equilibrate);
  w.parameter("average", c.average);
  w.parameter("blocks", static_cast<std::int64_t>(c.blocks));
  w.parameter("box_x", s.box.x);
  w.parameter("box_y", s.box.y);
  w.parameter("box_z", s.box.z);
  // The summary is the JSON summary, key for key (result_file.hpp), so the
  // two can never disagree; null estimates (no completed block) are left out.
  const nlohmann::json summary = to_json(s, gc_torquato);
  for (const auto& [key, value] : summary.items()) {
    if (key == "status" || key == "reason" || value.is_null()) continue;
    if (value.is_boolean()) w.summary(key, static_cast<std::int64_t>(value.get<bool>()));
    else if (value.is_number_integer()) w.summary(key, value.get<std::int64_t>());
    else if (value.is_number()) w.summary(key, value.get<double>());
    else if (value.is_string()) w.summary(key, value.get<std::string>());
  }
  w.matrix("time_series", s.series.size() / 4, 4, s.series, "time,collisions_per_particle,T,Trot");
  std::vector<double> rdf;
  for (std::size_t k = 0; k < s.rdf_r.size(); ++k) rdf.insert(rdf.end(), {s.rdf_r[k], s.rdf_g[k]});
  w.matrix("rdf", s.rdf_r.size(), 2, rdf, "r,g");
  std::vector<double> fine;
  for (std::size_t k = 0; k < s.rdf_fine_r.size(); ++k)
    fine.insert(fine.end(), {s.rdf_fine_r[k], s.rdf_fine_g[k], s.rdf_fine_approaching[k], s.rdf_fine_approach_speed[k]});
  w.matrix("rdf_contact", s.rdf_fine_r.size(), 4, fine, "r,g,approaching_fraction,approach_speed");
  w.commit();
}

void print_table(const ed::RunSummary& s, double gc_torquato) {
  const auto& c = s.config;
  fmt::print("# bagnold ed: N = {}, phi = {}, e_n = {}, e_t = {}, gammadot = {}, t_c = {}, seed = {}\n", c.n, c.phi,
             c.en, c.et, c.shear, c.tc, c.seed);
  fmt::print("status          {}{}\n", s.status, s.reason.empty() ? "" : "  (" + s.reason + ")");
  fmt::print("collisions      {}  ({:.3g} per second, {:.3g} per CPU second)\n", s.collisions, s.collisions_per_s,
             s.cpu_collisions_per_s);
  fmt::print("T/gd^2          {:.5f} +- {:.5f}   Trot/gd^2 {:.5f} +- {:.5f}\n", s.T.value, s.T.error, s.Trot.value,
             s.Trot.error);
  fmt::print("B_xx            {:.4f} +- {:.4f}\n", s.Bxx.value, s.Bxx.error);
  fmt::print("B_yy            {:.4f} +- {:.4f}\n", s.Byy.value, s.Byy.error);
  fmt::print("B_zz            {:.4f} +- {:.4f}\n", s.Bzz.value, s.Bzz.error);
  fmt::print("B_xy            {:.4f} +- {:.4f}\n", s.Bxy.value, s.Bxy.error);
  fmt::print("g_c collisions  {:.3f} +- {:.3f}   Torquato {:.3f}\n", s.gc_collision.value, s.gc_collision.error,
             gc_torquato);
  fmt::print("g_c from g(r)   {:.3f} +- {:.3f} (60 bins, exponential)   {:.3f} +- {:.3f} (60 bins, quadratic)   "
             "{:.3f} +- {:.3f} (d/1000 bins)\n",
             s.gc_rdf.value, s.gc_rdf.error, s.gc_rdf_quadratic.value, s.gc_rdf_quadratic.error, s.gc_rdf_fine.value,
             s.gc_rdf_fine.error);
  fmt::print("contact speeds  {:.4f} +- {:.4f} of Maxwellian (gc_flux {:.3f} +- {:.3f}), {:.4f} approaching\n",
             s.contact_speed_ratio.value, s.contact_speed_ratio.error, s.gc_flux.value, s.gc_flux.error,
             s.contact_approaching.value);
  if (c.shear > 0)
    fmt::print("energy balance  dissipation {:.4f} vs B_xy {:.4f} (steady shear: equal); strain {:.4g}\n", s.dissipation,
               s.Bxy.value, s.strain);
  fmt::print("order           Q6 = {:.4f}, q6 = {:.4f}{}\n", s.Q6, s.q6, s.ordered ? "  ORDERED: averages are not of a disordered state" : "");
  fmt::print("overlaps        {} (max {:.3g})\n", s.overlaps, s.max_overlap);
  if (c.tc > 0) fmt::print("TC elastic      {:.4f} of collisions\n", s.tc_fraction);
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

void run_ed(const EdOptions& o) {
  const auto format = parse_format("--format", o.format, {OutputFormat::table, OutputFormat::json});
  for (const auto& [flag, value] : {std::pair{"--out", &o.out}, std::pair{"--checkpoint", &o.checkpoint},
                                     std::pair{"--resume", &o.resume}})
    if (std::find(o.files_given.begin(), o.files_given.end(), flag) != o.files_given.end() && value->empty())
      throw UsageError(std::string(flag) + " is empty (expected a file path)");
  double checkpoint_every = parse_number("--checkpoint-every", o.checkpoint_every);
  if (!(checkpoint_every >= 0.0))
    throw UsageError(fmt::format("--checkpoint-every = {} is outside the valid range >= 0 collisions per particle",
                                 o.checkpoint_every));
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
  const auto n = static_cast<double>(cfg.n);
  const std::uint64_t ckpt_chunk = checkpoint_every > 0 ? std::max<std::uint64_t>(1, static_cast<std::uint64_t>(checkpoint_every * n)) : 0;
  const bool progress = isatty(fileno(stderr)) != 0;
  const std::uint64_t progress_chunk = std::max<std::uint64_t>(1, run->total_collisions() / 200);
  std::uint64_t chunk = progress ? progress_chunk : run->total_collisions();
  if (ckpt_chunk) chunk = std::min(chunk, ckpt_chunk);
  std::uint64_t next_checkpoint = ckpt_chunk ? (run->engine().collisions() / ckpt_chunk + 1) * ckpt_chunk : 0;
  if (ckpt_chunk) record_checkpoint_every(checkpoint_path, checkpoint_every);
  while (!run->advance(chunk)) {
    if (ckpt_chunk && run->engine().collisions() >= next_checkpoint) {
      run->save_checkpoint(checkpoint_path);
      next_checkpoint += ckpt_chunk;
    }
    if (progress) {
      const int width = 40;
      const double f = run->progress();
      const int filled = static_cast<int>(f * width);
      fmt::print(stderr, "\r[{}{}] {:5.1f}%  {:.3g} collisions", std::string(filled, '#'),
                 std::string(width - filled, ' '), 100 * f, static_cast<double>(run->engine().collisions()));
      std::fflush(stderr);
    }
  }
  if (progress) fmt::print(stderr, "\r{}\r", std::string(70, ' '));
  const auto s = run->summary();
  const double gc_t = theory::gc_torquato(cfg.phi);
  if (!o.out.empty()) write_result(o.out, s, gc_t);
  if (ckpt_chunk) run->save_checkpoint(checkpoint_path);  // the finished state
  if (format == OutputFormat::json)
    fmt::print("{}\n", to_json(s, gc_t).dump(2));
  else
    print_table(s, gc_t);
}

}  // namespace

void register_ed(CLI::App& app, bool check_only) {
  auto o = std::make_shared<EdOptions>();
  auto* cmd = app.add_subcommand("ed", "Event-driven simple shear of rough inelastic hard spheres (Lees-Edwards)");
  struct Flag {
    const char* name;
    std::string* value;
    const char* help;
  };
  const Flag physics[] = {
      {"--phi", &o->phi, "volume fraction, 0 < phi <= 0.62"},
      {"--n", &o->n, "number of spheres (box side >= 6 d)"},
      {"--en", &o->en, "normal restitution, 0 < e_n <= 1"},
      {"--et", &o->et, "tangential restitution, -1 (smooth) <= e_t <= 1 (rough)"},
      {"--shear", &o->shear, "shear rate gammadot > 0 (B and T are reported per gammadot^2)"},
      {"--equilibrate", &o->equilibrate, "equilibration, collisions per particle"},
      {"--average", &o->average, "averaging, collisions per particle"},
      {"--seed", &o->seed, "random seed of the initial packing and velocities"},
      {"--tc", &o->tc, "TC model: collisions within t_c (units 1/gammadot) of a particle's previous one are elastic; 0 = off"},
      {"--blocks", &o->blocks, "blocks for the error bars (auto: 20, fewer if a block would be shorter than 250 collisions per particle, at least 4)"},
      {"--queue", &o->queue, "event queue: tree | linear (reference, slow)"},
      {"--aspect", &o->aspect, "box side ratios L_y/L_x,L_z/L_x (each in (0.1, 10))"},
  };
  for (const auto& f : physics) {
    auto* opt = cmd->add_option(f.name, *f.value, f.help)->capture_default_str();
    const std::string name = f.name;
    opt->each([o, name](const std::string&) { o->given.push_back(name); });
  }
  cmd->add_flag("--no-rdf", o->no_rdf, "skip g(r) sampling (the g(r)-based keys are null)");
  auto file_flag = [o](const char* name) { return [o, name](const std::string&) { o->files_given.push_back(name); }; };
  cmd->add_option("--out", o->out, "HDF5 result file (written atomically)")->each(file_flag("--out"));
  cmd->add_option("--checkpoint-every", o->checkpoint_every,
                  "write a checkpoint every K collisions per particle (0 = never; a resumed run keeps its schedule)")
      ->capture_default_str()
      ->each([o](const std::string&) { o->checkpoint_every_given = true; });
  cmd->add_option("--checkpoint", o->checkpoint, "checkpoint path (default: the --resume file, else <out>.ckpt or ed.ckpt)")
      ->each(file_flag("--checkpoint"));
  cmd->add_option("--resume", o->resume, "continue from a checkpoint (its parameters and checkpoint schedule are used)")
      ->each(file_flag("--resume"));
  cmd->add_option("--format", o->format, "table|json")->capture_default_str();
  cmd->callback([o, check_only] {
    if (!check_only) return run_ed(*o);
    try {
      (void)config_from(*o);
    } catch (const ed::InvalidInput& e) {
      throw UsageError(e.what());
    }
  });
}

}  // namespace bagnold::apps
