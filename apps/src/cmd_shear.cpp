// bagnold shear: homogeneous simple shear at a fixed phi in a Lees-Edwards
// box, soft spheres (--engine lammps: inputs/lammps/shear.lmp through
// bagnold-lmp, measured by fix bagnold/shear) or hard spheres (--engine ed:
// `bagnold ed`, whose options it takes; main.cpp routes it there).
//
//   bagnold shear --engine lammps --phi 0.55 --kn 2e8 --format json --out run.h5
//
// Units m = d = gammadot = 1 (shared/SPEC.md "DE homogeneous shear"): k_n in
// m gammadot^2 / d, and the stiffness the flow feels is t_c gammadot.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "bagnold/analysis/result_file.hpp"
#include "bagnold/analysis/shear_ruler.hpp"
#include "bagnold/analysis/summary_file.hpp"
#include "bagnold/analysis/statistics.hpp"
#include "bagnold/theory/contact.hpp"
#include "campaign.hpp"
#include "cli_support.hpp"
#include "chute_deck.hpp"
#include "commands.hpp"
#include "de_launch.hpp"
#include "locations.hpp"
#include "process.hpp"
#include "summary_json.hpp"

namespace bagnold::apps {
namespace {

constexpr double kPi = 3.14159265358979323846;
// The bulk shear rate of the 24 deg narrow chute at k_n = 2e8 mg/d (fig2:
// 0.368 (g/d)^1/2): the chute whose t_c gammadot the default equivalence names.
constexpr double kChuteGammadot = 0.37;
// Stages A-C of the deck run at this stiffness (m gammadot^2/d) or at --kn if softer.
constexpr double kSoftKn = 2e4;
// The deck's start before the measurement, in strain: compression 4, soft shear 4, ramp 2.
constexpr double kStartStrain = 10.0;

struct ShearOptions {
  std::string engine = "lammps";
  double phi = 0.55;
  long n = 500;
  double kn = 2e5;
  double tc_gd = 0;  // > 0: the stiffness as t_c gammadot (instead of --kn)
  double en = 0.9, et = 0.9;
  double gammadot = 1.0;
  double chute_gammadot = kChuteGammadot;
  double dt_fraction = 20;
  double strain = 20, strain_equil = 5, block_strain = 0.5;
  long seed = 48271;
  int np = 1;
  std::string out, format = "table", lmp, plugin, deck, workdir;
  bool keep = false, kn_given = false, tc_given = false;
};

// The Silbert contact time of identical m = 1 spheres at k_n (any units: t_c in
// the unit of time k_n implies).
double contact_time(double kn, double en) { return theory::contact_duration(kn, theory::normal_damping(kn, en)); }

// k_n of a contact time, t_c ∝ k_n^-1/2 at fixed e_n.
double kn_of_contact_time(double tc, double en) {
  const double ref = 2e5, t_ref = contact_time(ref, en);
  return ref * (t_ref / tc) * (t_ref / tc);
}

double box_side(const ShearOptions& o) { return std::cbrt(static_cast<double>(o.n) * kPi / 6.0 / o.phi); }

struct ShearPlan {
  OutputFormat format = OutputFormat::table;
  double kn = 0, tc_gd = 0;  // the stiffness both ways
  std::string executable, deck;
};

ShearPlan plan_shear(const ShearOptions& o) {
  auto check = [](bool ok, const std::string& what) {
    if (!ok) throw UsageError(what);
  };
  ShearPlan plan;
  plan.format = parse_format("--format", o.format, {OutputFormat::table, OutputFormat::json});
  check(o.engine == "lammps", fmt::format("--engine {}: expected lammps or ed", o.engine));
  check(o.phi > 0 && o.phi < 0.64,
        fmt::format("--phi {}: expected 0 < phi < 0.64 (random close packing; DE flows to ~0.59)", o.phi));
  check(o.n >= 2 && o.n <= 10000000, fmt::format("--n {}: expected 2 <= N <= 1e7", o.n));
  check(box_side(o) >= 6.0,
        fmt::format("--n {}: the box side at phi = {} is {:.2f} d, expected >= 6 d (N >= {:.0f}; the Lees-Edwards "
                    "images of a sphere must not meet it)",
                    o.n, o.phi, box_side(o), std::ceil(216.0 * o.phi * 6.0 / kPi)));
  check(!(o.kn_given && o.tc_given), "--kn and --tc-gd both give the stiffness: give one");
  check(o.en > 0 && o.en <= 1, fmt::format("--en {}: expected 0 < e_n <= 1", o.en));
  check(o.et >= -1 && o.et <= 1, fmt::format("--et {}: expected -1 <= e_t <= 1 (-1: smooth)", o.et));
  if (o.tc_given) {
    check(o.tc_gd > 0 && o.tc_gd <= 0.1,
          fmt::format("--tc-gd {:g}: expected 0 < t_c gammadot <= 0.1 (stiffer is smaller)", o.tc_gd));
    plan.tc_gd = o.tc_gd;
    plan.kn = kn_of_contact_time(o.tc_gd, o.en);
  } else {
    check(o.kn > 0 && o.kn >= 1e3 && o.kn <= 1e13,
          fmt::format("--kn {:g}: expected 1e3 <= k_n <= 1e13 (m gammadot^2/d; > 0)", o.kn));
    plan.kn = o.kn;
    plan.tc_gd = contact_time(o.kn, o.en);
  }
  check(o.gammadot > 0 && o.gammadot <= 1e3, fmt::format("--gammadot {:g}: expected 0 < gammadot <= 1e3", o.gammadot));
  check(o.chute_gammadot > 0 && o.chute_gammadot <= 100,
        fmt::format("--chute-gammadot {:g}: expected 0 < gammadot <= 100 (g/d)^1/2", o.chute_gammadot));
  check(o.dt_fraction >= 5 && o.dt_fraction <= 1e4,
        fmt::format("--dt-fraction {:g}: expected 5 <= dt_fraction <= 1e4 (dt = t_c / dt_fraction)", o.dt_fraction));
  check(o.block_strain > 0 && o.block_strain <= 100,
        fmt::format("--block-strain {:g}: expected 0 < block <= 100", o.block_strain));
  check(o.strain >= 16 * o.block_strain && o.strain <= 1e5,
        fmt::format("--strain {:g}: expected {:g} <= strain <= 1e5 (at least 16 blocks of --block-strain {:g}: the "
                    "transient test keeps >= 8)",
                    o.strain, 16 * o.block_strain, o.block_strain));
  check(o.strain_equil >= 0 && o.strain_equil <= 1e5,
        fmt::format("--strain-equil {:g}: expected 0 <= strain <= 1e5", o.strain_equil));
  check(o.seed >= 1 && o.seed <= 2147483646, fmt::format("--seed {}: expected 1 <= seed <= 2147483646", o.seed));
  check(o.np >= 1 && o.np <= 4096, fmt::format("--np {}: expected 1 <= np <= 4096", o.np));
  if (o.np > 1) mpi_launcher(o.np);
  // Steps the run takes, so that a typo of --kn does not start a run of weeks.
  const double steps = (kStartStrain + o.strain_equil + o.strain) * o.dt_fraction / plan.tc_gd;
  check(steps * static_cast<double>(o.n) <= 1e13,
        fmt::format("--kn/--tc-gd, --strain and --n ask for {:.3g} particle-steps (t_c gammadot = {:.3g}): more than "
                    "1e13, months on one core",
                    steps * static_cast<double>(o.n), plan.tc_gd));
  plan.deck = o.deck.empty() ? inputs_dir() + "/lammps/shear.lmp" : o.deck;
  if (!fs::is_regular_file(plan.deck)) throw UsageError(fmt::format("--deck {}: no such file", plan.deck));
  if (!o.plugin.empty()) {
    if (o.lmp.empty())
      throw UsageError("--plugin needs --lmp: bagnold-lmp has the styles built in; --plugin loads them into another "
                       "LAMMPS (one built with the PLUGIN package, docs/styles/README.md)");
    if (!fs::is_regular_file(o.plugin)) throw UsageError(fmt::format("--plugin {}: no such file", o.plugin));
  }
  if (!o.out.empty()) check_writable_file("--out", o.out);
  if (!o.workdir.empty()) check_writable_dir("--workdir", o.workdir);
  plan.executable = o.lmp.empty() ? default_lmp() : o.lmp;
  check_executable(!o.lmp.empty()               ? "--lmp"
                   : std::getenv("BAGNOLD_LMP") ? "BAGNOLD_LMP ="
                                                : "the engine (not built? give --lmp)",
                   plan.executable);
  return plan;
}

std::vector<std::pair<std::string, std::string>> deck_variables(const ShearOptions& o, const ShearPlan& plan,
                                                                const std::string& dir) {
  // The deck runs in time units 1/gammadot_deck = 1 / --gammadot: its k_n is k_n gammadot^2.
  const double g2 = o.gammadot * o.gammadot;
  const double kn_deck = plan.kn * g2;
  std::vector<std::pair<std::string, std::string>> vars = {
      {"phi", fmt::format("{:.10g}", o.phi)},
      {"N", std::to_string(o.n)},
      {"kn", fmt::format("{:.10g}", kn_deck)},
      {"kn_soft", fmt::format("{:.10g}", std::min(kSoftKn, plan.kn) * g2)},
      {"en", fmt::format("{:.10g}", o.en)},
      {"et", fmt::format("{:.10g}", o.et)},
      {"gammadot", fmt::format("{:.10g}", o.gammadot)},
      {"dt_fraction", fmt::format("{:g}", o.dt_fraction)},
      {"strain_equil", fmt::format("{:g}", o.strain_equil)},
      {"strain_sample", fmt::format("{:g}", o.strain)},
      {"block_strain", fmt::format("{:g}", o.block_strain)},
      {"seed", std::to_string(o.seed)},
      {"out", dir + "/shear.json"}};
  if (!o.plugin.empty()) vars.emplace_back("plugin", fs::absolute(o.plugin).string());
  return vars;
}

// Steps and loop seconds of every `run` in the LAMMPS log ("Loop time of T on
// P procs for S steps with N atoms").
std::pair<double, double> loop_totals(const std::string& log) {
  std::ifstream in(log);
  double steps = 0, seconds = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("Loop time of ", 0) != 0) continue;
    std::istringstream w(line.substr(13));
    double t = 0, s = 0;
    std::string on, p, procs, for_;
    if (w >> t >> on >> p >> procs >> for_ >> s) {
      steps += s;
      seconds += t;
    }
  }
  return {steps, seconds};
}

// Block means of a series after the transient's blocks.
std::vector<double> kept_blocks(const nlohmann::json& doc, const char* key) {
  std::vector<double> v;
  if (!doc.contains("block_series") || !doc["block_series"].contains(key)) return v;
  const std::size_t first = doc["transient"].value("blocks", std::size_t{0});
  const auto& s = doc["block_series"][key];
  for (std::size_t i = first; i < s.size(); ++i) v.push_back(number(s[i]));
  return v;
}

// Contacts are binary when a contact lasts about t_c: the mean lifetime
// within 20 % of it and at most 5 % of contacts longer than 2 t_c.
bool binary_contacts(double mean_over_tc, double fraction_over_2tc) {
  return std::isfinite(mean_over_tc) && mean_over_tc <= 1.2 && fraction_over_2tc <= 0.05;
}

schema::ShearSummary shear_summary(const nlohmann::json& doc, const ShearOptions& o, const ShearPlan& plan) {
  schema::ShearSummary s;
  s.engine = "lammps";
  s.phi = o.phi;
  s.n = o.n;
  s.en = o.en;
  s.et = o.et;
  s.kn = plan.kn;
  s.tc_gd = plan.tc_gd;
  s.chute_gammadot = o.chute_gammadot;
  s.kn_chute = plan.kn * o.chute_gammadot * o.chute_gammadot;
  s.dt_fraction = o.dt_fraction;
  s.seed = o.seed;
  s.np = o.np;
  s.strain_equil = o.strain_equil;
  s.strain_sampled = number(doc.value("strain_sampled", nlohmann::json()));
  const auto& tr = doc["transient"];
  s.transient_strain = number(tr.value("strain", nlohmann::json()));
  s.blocks = doc.value("blocks_kept", 0);
  if (tr.value("steady", false)) {
    s.status = schema::Status::complete;
  } else {
    s.status = schema::Status::no_steady_state;
    s.reason = fmt::format("P_yy or P_xy still trends (beyond 3 standard errors) in the {} blocks of strain {:g} "
                           "kept after the transient's {}: run longer (--strain)",
                           s.blocks, number(doc.value("block_strain", nlohmann::json())),
                           doc["transient"].value("blocks", 0));
  }
  for (auto [key, member] : {std::pair{"T", &schema::ShearSummary::T}, std::pair{"Bxx", &schema::ShearSummary::Bxx},
                             std::pair{"Byy", &schema::ShearSummary::Byy}, std::pair{"Bzz", &schema::ShearSummary::Bzz},
                             std::pair{"Bxy", &schema::ShearSummary::Bxy}, std::pair{"mu", &schema::ShearSummary::mu},
                             std::pair{"gammadot_measured", &schema::ShearSummary::gammadot_measured},
                             std::pair{"drift", &schema::ShearSummary::drift}, std::pair{"Z", &schema::ShearSummary::Z},
                             std::pair{"birth_rate", &schema::ShearSummary::collision_rate}})
    s.*member = estimate_of(doc, key);
  // Errors that hold: the stress of 500 spheres stays correlated over more
  // than a 0.5-strain block (analysis::hold_error; the summary names what it raised).
  s.errors_raised = analysis::hold_shear_errors(s, [&](const std::string& key) { return kept_blocks(doc, key.c_str()); });
  // Per gammadot: the deck's time unit is 1 / --gammadot.
  s.gammadot_measured = {s.gammadot_measured.mean / o.gammadot, s.gammadot_measured.error / o.gammadot};
  s.collision_rate = {s.collision_rate.mean / o.gammadot, s.collision_rate.error / o.gammadot};
  s.drift = {s.drift.mean / o.gammadot, s.drift.error / o.gammadot};
  const double rho_p = 6.0 / kPi;  // m / (pi d^3 / 6)
  s.I = {std::sqrt(rho_p / s.Byy.mean), 0.5 * std::sqrt(rho_p / s.Byy.mean) * s.Byy.error / s.Byy.mean};
  const auto& lt = doc.contains("lifetimes") ? doc["lifetimes"] : nlohmann::json::object();
  s.lifetime_over_tc = number(lt.value("mean_over_tc", nlohmann::json()));
  s.lifetime_fraction_over_2tc = number(lt.value("fraction_over_2tc", nlohmann::json()));
  s.binary = binary_contacts(s.lifetime_over_tc, s.lifetime_fraction_over_2tc);
  // g_c from the collision rate block by block, as ED's: nu = 4 n d^2 g_c sqrt(pi T).
  s.gc_collision = {std::nan(""), std::nan("")};
  if (s.binary) {
    const auto nu = kept_blocks(doc, "birth_rate"), T = kept_blocks(doc, "T");
    const double n_density = 6.0 * o.phi / kPi;
    std::vector<double> gc;
    for (std::size_t i = 0; i < std::min(nu.size(), T.size()); ++i)
      gc.push_back(nu[i] / o.gammadot / (4.0 * n_density * std::sqrt(kPi * T[i])));
    s.gc_collision = schema::block_estimate(gc);
  }
  return s;
}

void write_result(const ShearOptions& o, const ShearPlan& plan, const schema::ShearSummary* s,
                  const nlohmann::json* doc, const std::string& failure) {
  analysis::ResultWriter w(o.out, "shear");
  w.parameter("engine", std::string("lammps"));
  for (const auto& [key, value] :
       {std::pair{"phi", o.phi}, std::pair{"en", o.en}, std::pair{"et", o.et}, std::pair{"kn", plan.kn},
        std::pair{"tc_gd", plan.tc_gd}, std::pair{"gammadot", o.gammadot}, std::pair{"dt_fraction", o.dt_fraction},
        std::pair{"strain", o.strain}, std::pair{"strain_equil", o.strain_equil},
        std::pair{"block_strain", o.block_strain}})
    w.parameter(key, value);
  w.parameter("n", static_cast<std::int64_t>(o.n));
  w.parameter("seed", static_cast<std::int64_t>(o.seed));
  w.parameter("np", static_cast<std::int64_t>(o.np));
  w.parameter("deck", fs::absolute(plan.deck).string());
  w.parameter("deck_fingerprint", deck_fingerprint(plan.deck));
  if (s == nullptr) {
    w.set_status(schema::Status::failed, failure);
    w.commit();
    return;
  }
  w.set_status(s->status, s->reason);
  analysis::write_summary(w, *s, schema::shear_fields());
  const auto& bs = (*doc)["block_series"];
  for (auto it = bs.begin(); it != bs.end(); ++it) {
    std::vector<double> v;
    for (const auto& x : it.value()) v.push_back(number(x));
    w.series("block_" + it.key(), v);
  }
  if (doc->contains("lifetimes") && (*doc)["lifetimes"].contains("histogram")) {
    std::vector<double> h;
    for (const auto& x : (*doc)["lifetimes"]["histogram"]) h.push_back(number(x));
    // Contacts per 0.1 t_c bin of lifetime, 0 to 5 t_c, the last bin the rest.
    w.series("lifetime_histogram", h, "contacts");
  }
  w.commit();
}

std::string pm(const schema::Estimate& e, int digits = 4) {
  if (!std::isfinite(e.mean)) return "null";
  return fmt::format("{:.{}g} +- {:.2g}", e.mean, digits, e.error);
}

void print_table(const schema::ShearSummary& s) {
  fmt::print("# bagnold shear --engine lammps: N = {}, phi = {}, e_n = {}, e_t = {}, seed = {}\n", s.n, s.phi, s.en,
             s.et, s.seed);
  fmt::print("# stiffness: k_n = {:.4g} m gammadot^2/d, t_c gammadot = {:.4g}; a chute at gammadot = {:g} (g/d)^1/2 "
             "has this t_c gammadot at k_n = {:.4g} mg/d\n",
             s.kn, s.tc_gd, s.chute_gammadot, s.kn_chute);
  fmt::print("status          {}{}\n", schema::to_string(s.status), s.reason.empty() ? "" : "  (" + s.reason + ")");
  fmt::print("strain          {:.4g} sampled, transient {:.4g} cut, {} blocks kept\n", s.strain_sampled,
             s.transient_strain, s.blocks);
  fmt::print("T/gd^2          {}\n", pm(s.T));
  for (const auto& [name, e] : {std::pair{"B_xx", s.Bxx}, std::pair{"B_yy", s.Byy}, std::pair{"B_zz", s.Bzz},
                                std::pair{"B_xy", s.Bxy}, std::pair{"mu", s.mu}, std::pair{"I", s.I}})
    fmt::print("{:<15} {}\n", name, pm(e));
  fmt::print("gammadot        {} measured (imposed 1), drift {}\n", pm(s.gammadot_measured), pm(s.drift, 3));
  fmt::print("Z               {}   collision rate {} per gammadot\n", pm(s.Z), pm(s.collision_rate));
  fmt::print("contacts        mean lifetime {:.3g} t_c, {:.3g} longer than 2 t_c ({})\n", s.lifetime_over_tc,
             s.lifetime_fraction_over_2tc, s.binary ? "binary" : "not binary: no g_c");
  fmt::print("g_c collisions  {}\n", pm(s.gc_collision));
  if (!s.errors_raised.empty())
    fmt::print("errors          raised to their blocking analysis: {} (blocks correlated)\n", s.errors_raised);
  fmt::print("speed           {:.3g} particle-steps/s, {:.0f} s\n", s.particle_steps_per_s, s.wall_seconds);
}

void run_shear(const ShearOptions& o) {
  const ShearPlan plan = plan_shear(o);
  const auto start = std::chrono::steady_clock::now();
  const RunDir dir(o.workdir, o.keep, "bagnold-shear");
  Launch launch;
  launch.cwd = dir.path();
  if (o.np > 1) launch.argv = mpi_launcher(o.np);
  launch.argv.insert(launch.argv.end(),
                     {plan.executable, "-in", fs::absolute(plan.deck).string(), "-log", "log.lammps", "-echo", "none"});
  for (const auto& [k, v] : deck_variables(o, plan, dir.path())) launch.argv.insert(launch.argv.end(), {"-var", k, v});
  launch.stdout_file = launch.stderr_file = dir.path() + "/screen.txt";
  launch.die_with_parent = true;
  Exit ended;
  {
    const double soft_tc = contact_time(std::min(kSoftKn, plan.kn), o.en);
    const double planned = (4000.0 * soft_tc / o.dt_fraction * o.gammadot + kStartStrain + o.strain_equil + o.strain);
    EngineProgress progress(dir.path() + "/log.lammps", planned / o.gammadot,
                            fmt::format("shear lammps phi={:g} t_c*gammadot={:.3g}", o.phi, plan.tc_gd),
                            o.gammadot == 1 ? "strain" : "time");
    ended = run(launch);
  }
  if (ended.stopped_by) {
    dir.remove_if_temporary();
    throw Interrupted(ended.stopped_by);
  }
  const std::string json_path = dir.path() + "/shear.json";
  if (!ended.ok() || !fs::exists(json_path)) {
    std::string tail;
    std::ifstream screen(dir.path() + "/screen.txt");
    for (std::string line; std::getline(screen, line);)
      if (line.find("ERROR") != std::string::npos) tail = line;
    const std::string how = ended.signal ? "was " + ended.describe() : fmt::format("exited with {}", ended.code);
    const std::string reason = fmt::format("{} {} ({}); see {}/screen.txt", fs::path(plan.executable).filename().string(),
                                           how, tail.empty() ? "no fix bagnold/shear summary" : tail, dir.path());
    if (!o.out.empty()) write_result(o, plan, nullptr, nullptr, reason);
    throw std::runtime_error(reason);
  }
  const nlohmann::json doc = nlohmann::json::parse(read_whole_file(json_path));
  schema::ShearSummary s = shear_summary(doc, o, plan);
  const auto [steps, loop_seconds] = loop_totals(dir.path() + "/log.lammps");
  s.particle_steps_per_s = loop_seconds > 0 ? steps * static_cast<double>(o.n) / loop_seconds : std::nan("");
  s.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!dir.temporary()) s.workdir = dir.path();
  s.out = o.out;
  if (!o.out.empty()) write_result(o, plan, &s, &doc, "");
  dir.remove_if_temporary();
  if (plan.format == OutputFormat::json)
    fmt::print("{}\n", summary_json(s, schema::shear_fields()).dump(2));
  else
    print_table(s);
}

}  // namespace

std::vector<std::string> shear_engine_ed_arguments(const std::vector<std::string>& args) {
  if (args.size() < 2 || args[1] != "shear") return args;
  std::vector<std::string> out = {args[0], "ed"};
  bool ed = false;
  for (std::size_t i = 2; i < args.size(); ++i) {
    if (args[i] == "--engine" && i + 1 < args.size()) {
      ed = args[i + 1] == "ed";
      ++i;
    } else if (args[i] == "--engine=ed") {
      ed = true;
    } else {
      out.push_back(args[i]);
    }
  }
  return ed ? out : args;
}

void register_shear(CLI::App& app, bool check_only) {
  auto o = std::make_shared<ShearOptions>();
  auto* cmd = app.add_subcommand(
      "shear", "Homogeneous simple shear at a fixed phi (Lees-Edwards): --engine lammps (soft spheres, "
               "inputs/lammps/shear.lmp) | ed (hard spheres: the options of `bagnold ed`)");
  cmd->add_option("--engine", o->engine, "lammps (soft spheres) | ed (event-driven hard spheres: see bagnold ed --help)")
      ->capture_default_str();
  cmd->add_option("--phi", o->phi, "volume fraction, 0 < phi < 0.64")->capture_default_str();
  cmd->add_option("--n", o->n, "number of spheres (box side >= 6 d)")->capture_default_str();
  cmd->add_option("--kn", o->kn, "normal stiffness in m gammadot^2/d, 1e3..1e13 (or give --tc-gd)")
      ->capture_default_str()
      ->each([o](const std::string&) { o->kn_given = true; });
  cmd->add_option("--tc-gd", o->tc_gd, "the stiffness as t_c gammadot, 0 < t_c gammadot <= 0.1 (instead of --kn)")
      ->each([o](const std::string&) { o->tc_given = true; });
  cmd->add_option("--en", o->en, "normal restitution, 0 < e_n <= 1")->capture_default_str();
  cmd->add_option("--et", o->et, "tangential restitution, -1 (smooth) <= e_t <= 1")->capture_default_str();
  cmd->add_option("--gammadot", o->gammadot, "shear rate, 0 < gammadot <= 1e3 (B and T are per gammadot^2)")
      ->capture_default_str();
  cmd->add_option("--chute-gammadot", o->chute_gammadot,
                  "the chute shear rate, (g/d)^1/2, at which the chute k_n (mg/d) of the same t_c gammadot is named "
                  "(default: the 24 deg narrow chute at 2e8)")
      ->capture_default_str();
  cmd->add_option("--dt-fraction", o->dt_fraction, "dt = t_c / this, 5..1e4")->capture_default_str();
  cmd->add_option("--strain", o->strain, "measurement, strain units (>= 16 blocks)")->capture_default_str();
  cmd->add_option("--strain-equil", o->strain_equil,
                  "at the final k_n before the measurement, strain units (a dilute flow heats over ~3/(nu (1-e_n^2)): "
                  "phi 0.2 needs ~20)")
      ->capture_default_str();
  cmd->add_option("--block-strain", o->block_strain, "block length for the errors and the transient test, strain")
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "random seed of the start")->capture_default_str();
  cmd->add_option("--np", o->np, "MPI ranks ($BAGNOLD_MPIRUN, as bagnold chute)")->capture_default_str();
  cmd->add_option("--out", o->out, "result file (HDF5, written atomically)");
  cmd->add_option("--format", o->format, "table|json")->capture_default_str();
  cmd->add_option("--lmp", o->lmp, "engine executable (default: $BAGNOLD_LMP, the build's bagnold-lmp, or PATH)");
  cmd->add_option("--plugin", o->plugin, "bagnold_plugin.so to load into --lmp (a LAMMPS with the PLUGIN package)");
  cmd->add_option("--deck", o->deck, "LAMMPS deck (default: inputs/lammps/shear.lmp)");
  cmd->add_option("--workdir", o->workdir, "run directory (kept; default: a temporary one, removed)");
  cmd->add_flag("--keep", o->keep, "keep the temporary run directory (log, shear.json)");
  refuse_empty_values(*cmd);
  cmd->callback([o, check_only] {
    if (check_only) {
      (void)plan_shear(*o);
      return;
    }
    run_shear(*o);
  });
}

}  // namespace bagnold::apps
