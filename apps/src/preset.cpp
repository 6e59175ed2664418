// Presets: a TOML file (inputs/presets/<name>.toml or a user's copy) read
// into the campaign's run list, every value checked with the file, the key
// and the valid range named.
#include "preset.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <set>
#include <sstream>

#include <fmt/core.h>
#include <toml++/toml.h>

#include "bagnold/schema/format.hpp"
#include "cli_support.hpp"
#include "commands.hpp"
#include "locations.hpp"

namespace bagnold::apps {

namespace fs = std::filesystem;

namespace {

// ---- preset parsing ------------------------------------------------------

class PresetReader {
 public:
  explicit PresetReader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw UsageError(path_ + ": " + key + " " + what);
  }

  // A number or an array of numbers, each checked against [lo, hi].
  std::vector<double> numbers(const toml::table& t, const std::string& section, const char* key,
                              double lo, double hi, const char* range, bool required = true,
                              std::vector<double> fallback = {}) const {
    const std::string name = section + "." + key;
    const toml::node* node = t.get(key);
    if (!node) {
      if (required)
        fail(name, std::string("is missing (expected a number or a list of numbers") +
                       (std::string(range) == "a number" ? "" : std::string(", ") + range) + ")");
      return fallback;
    }
    std::vector<double> out;
    auto take = [&](const toml::node& n, const std::string& label) {
      const auto v = n.value<double>();
      if (!v) fail(label, std::string("is not a number (") + range + ")");
      if (!std::isfinite(*v)) fail(label, "= " + fmt::format("{}", *v) + " is not a finite number");
      if (!(*v >= lo && *v <= hi)) fail(label, "= " + fmt::format("{}", *v) + " is outside " + range);
      out.push_back(*v);
    };
    if (const auto* arr = node->as_array()) {
      if (arr->empty()) fail(name, "is an empty list");
      for (std::size_t i = 0; i < arr->size(); ++i) take(*arr->get(i), name + "[" + std::to_string(i) + "]");
    } else {
      take(*node, name);
    }
    return out;
  }

  double number(const toml::table& t, const std::string& section, const char* key, double lo, double hi,
                const char* range, std::optional<double> fallback = std::nullopt) const {
    auto v = numbers(t, section, key, lo, hi, range, !fallback.has_value(),
                     fallback ? std::vector<double>{*fallback} : std::vector<double>{});
    if (v.size() != 1) fail(section + "." + key, "must be a single number, not a list");
    return v[0];
  }

  std::string word(const toml::table& t, const std::string& section, const char* key,
                   const std::set<std::string>& allowed, const std::string& fallback) const {
    const toml::node* node = t.get(key);
    if (!node) return fallback;
    const auto v = node->value<std::string>();
    std::string valid;
    for (const auto& a : allowed) valid += (valid.empty() ? "" : "|") + a;
    if (!v || !allowed.count(*v))
      fail(section + "." + key, "must be one of " + valid);
    return *v;
  }

  void only_keys(const toml::table& t, const std::string& section, const std::set<std::string>& keys) const {
    for (const auto& [k, v] : t) {
      (void)v;
      if (!keys.count(std::string(k.str()))) {
        std::string valid;
        for (const auto& a : keys) valid += (valid.empty() ? "" : ", ") + a;
        fail((section.empty() ? "" : section + ".") + std::string(k.str()), "is not a known key (valid: " + valid + ")");
      }
    }
  }

 private:
  std::string path_;
};

// Enough digits that a value reaches the command unchanged (a seed of 2^32 - 1 too).
// Numbers in a preset are type-checked here; their ranges are checked by the
// command that reads them (check_run_arguments), so both accept the same values.
constexpr double kAny = std::numeric_limits<double>::infinity();

std::string g(double v) { return schema::format_number(v, 15); }

std::string kn_tag(double kn) {
  // Only a stiffness > 0 has a decade; any other value is refused by the
  // chute's own check (check_run_arguments) under an id that shows it.
  if (!(kn > 0 && std::isfinite(kn))) return fmt::format("{:g}", kn);
  const int e = static_cast<int>(std::floor(std::log10(kn) + 1e-9));
  const double m = kn / std::pow(10.0, e);
  return fmt::format("{:g}e{}", std::round(m * 1000) / 1000, e);
}

// The value of flag in a run's arguments ("" when absent).
std::string arg_of(const std::vector<std::string>& args, const std::string& flag) {
  for (std::size_t i = 0; i + 1 < args.size(); ++i)
    if (args[i] == flag) return args[i + 1];
  return "";
}

std::string chute_id(const std::string& engine, double theta, double kn) {
  return fmt::format("chute_{}_theta{:g}_kn{}", engine, theta, kn_tag(kn));
}

// [[chute.ladder]]: per angle, one chain of stages climbing the k_n list,
// each continued from the one below (bagnold chute --restart-in). The first
// rung is an ordinary chute run (shared with the grid when the grid has it);
// t_equil and t_sample set the later stages, t_equil_first and
// t_sample_first the first.
void add_ladders(const PresetReader& r, const toml::table& chute, int np, std::vector<RunSpec>& runs) {
  const toml::node* node = chute.get("ladder");
  if (!node) return;
  const auto* arr = node->as_array();
  if (!arr) r.fail("chute.ladder", "must be an array of tables [[chute.ladder]]");
  const std::string geometry = r.word(chute, "chute", "geometry", {"quick", "narrow", "paper"}, "quick");
  const double en = r.number(chute, "chute", "en", -kAny, kAny, "a number", 0.9);
  const double et = r.number(chute, "chute", "et", -kAny, kAny, "a number", 0.9);
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const std::string sec = "chute.ladder[" + std::to_string(i) + "]";
    const auto* c = arr->get(i)->as_table();
    if (!c) r.fail(sec, "must be a table");
    r.only_keys(*c, sec, {"theta", "kn", "dt_fraction", "t_equil_first", "t_sample_first", "t_equil", "t_sample"});
    const auto thetas = r.numbers(*c, sec, "theta", -kAny, kAny, "a number");
    const auto kns = r.numbers(*c, sec, "kn", -kAny, kAny, "a number");
    if (kns.size() < 2) r.fail(sec + ".kn", "needs at least two stiffnesses (the first is built, the rest continued)");
    for (std::size_t k = 1; k < kns.size(); ++k)
      if (!(kns[k] > kns[k - 1])) r.fail(sec + ".kn[" + std::to_string(k) + "]", "must be stiffer than the one before (a ladder climbs)");
    auto dts = r.numbers(*c, sec, "dt_fraction", -kAny, kAny, "a number", false, {50});
    if (dts.size() == 1) dts.assign(kns.size(), dts[0]);
    if (dts.size() != kns.size())
      r.fail(sec + ".dt_fraction", fmt::format("has {} values for {} stiffnesses (give one, or one per stiffness)", dts.size(), kns.size()));
    const auto t_equil = r.numbers(*c, sec, "t_equil", -kAny, kAny, "a number", false);
    const auto t_first = r.numbers(*c, sec, "t_equil_first", -kAny, kAny, "a number", false);
    const auto t_sample = r.numbers(*c, sec, "t_sample", -kAny, kAny, "a number", false);
    const auto t_sample_first = r.numbers(*c, sec, "t_sample_first", -kAny, kAny, "a number", false);
    if (t_equil.size() > 1 || t_sample.size() > 1 || t_first.size() > 1 || t_sample_first.size() > 1)
      r.fail(sec, "t_equil_first, t_sample_first, t_equil and t_sample are single numbers");
    for (double theta : thetas) {
      std::string below;
      for (std::size_t k = 0; k < kns.size(); ++k) {
        RunSpec s;
        s.kind = "chute";
        s.ranks = np;
        s.id = chute_id("lammps", theta, kns[k]) + (k ? "_from" + kn_tag(kns[k - 1]) : "");
        s.args = {"chute", "--theta", g(theta), "--kn", g(kns[k]), "--en", g(en), "--et", g(et), "--preset", geometry,
                  "--np", std::to_string(np)};
        if (dts[k] != 50) s.args.insert(s.args.end(), {"--dt-fraction", g(dts[k])});
        if (k) {
          s.after = below;
          s.args.insert(s.args.end(), {"--kn-from", g(kns[k - 1])});
          if (!t_equil.empty()) s.args.insert(s.args.end(), {"--t-equil", g(t_equil[0])});
          if (!t_sample.empty()) s.args.insert(s.args.end(), {"--t-sample", g(t_sample[0])});
        } else {
          // The first stage is an ordinary run of its geometry unless told otherwise.
          if (!t_first.empty()) s.args.insert(s.args.end(), {"--t-equil", g(t_first[0])});
          if (!t_sample_first.empty()) s.args.insert(s.args.end(), {"--t-sample", g(t_sample_first[0])});
        }
        below = s.id;
        const auto same = std::find_if(runs.begin(), runs.end(), [&](const RunSpec& o) { return o.id == s.id; });
        if (same == runs.end()) {
          runs.push_back(std::move(s));
        } else if (same->args != s.args || same->after != s.after) {
          r.fail(sec, "stage '" + s.id + "' is also a run of another table with other settings");
        }
      }
    }
  }
}

// The file a preset name stands for; a missing one is refused with the presets there are.
std::string preset_path(const std::string& name_or_path) {
  std::string path = name_or_path;
  if (name_or_path.find('/') == std::string::npos && name_or_path.find(".toml") == std::string::npos)
    path = presets_dir() + "/" + name_or_path + ".toml";
  if (fs::exists(path)) return path;
  std::string known;
  if (fs::is_directory(presets_dir()))
    for (const auto& e : fs::directory_iterator(presets_dir()))
      if (e.path().extension() == ".toml") known += (known.empty() ? "" : ", ") + e.path().stem().string();
  throw UsageError("--preset = '" + name_or_path + "': no such preset or file (presets: " + known + ")");
}

toml::table parse_toml(const std::string& path) {
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    std::ostringstream s;
    s << path << ":" << e.source().begin.line << ":" << e.source().begin.column << ": " << e.description();
    throw UsageError(s.str());
  }
}

// The top level: its keys, their types, and the preset's name and description.
Preset preset_header(const PresetReader& r, const toml::table& root, const std::string& path) {
  r.only_keys(root, "", {"name", "description", "ed", "chute", "liggghts", "edchute", "shear"});
  for (const char* key : {"name", "description"})
    if (root.get(key) && !root.get(key)->is_string()) r.fail(key, "must be a string, in quotes");
  if (root.get("edchute") && !root.get("edchute")->is_table() && !root.get("edchute")->is_array())
    r.fail("edchute", "must be a table [edchute] or an array of tables [[edchute]]");
  for (const char* key : {"ed", "chute", "liggghts", "shear"})
    if (root.get(key) && !root.get(key)->is_table())
      r.fail(key, std::string("must be a table ([") + key + "] and its keys below it)");
  Preset p;
  p.path = fs::absolute(path).string();
  p.name = root["name"].value_or(fs::path(path).stem().string());
  p.description = root["description"].value_or(std::string());
  for (char c : p.name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_'))
      r.fail("name", "= '" + p.name + "' may hold only letters, digits, '-' and '_'");
  return p;
}

// [ed]: the sweep n x phi (x seed: one run per seed, each id with its seed
// when there are several, so that a single-seed preset keeps its ids).
void add_ed_runs(const PresetReader& r, const toml::table& ed, std::vector<RunSpec>& runs) {
  r.only_keys(ed, "ed", {"phi", "n", "en", "et", "shear", "equilibrate", "average", "seed", "tc", "tc_phi", "tc_extra"});
  // Types here; ranges where `bagnold ed` reads them (check_run_arguments below).
  const auto phis = r.numbers(ed, "ed", "phi", -kAny, kAny, "a number");
  const auto ns = r.numbers(ed, "ed", "n", -kAny, kAny, "a number");
  const double en = r.number(ed, "ed", "en", -kAny, kAny, "a number", 0.9);
  const double et = r.number(ed, "ed", "et", -kAny, kAny, "a number", 0.9);
  const double shear = r.number(ed, "ed", "shear", -kAny, kAny, "a number", 1.0);
  const double eq = r.number(ed, "ed", "equilibrate", -kAny, kAny, "a number", 2e4);
  const double av = r.number(ed, "ed", "average", -kAny, kAny, "a number", 2e4);
  const auto seeds = r.numbers(ed, "ed", "seed", -kAny, kAny, "a number", false, {1});
  const double tc = r.number(ed, "ed", "tc", -kAny, kAny, "a number", 0);
  // tc_phi: further states run with the TC model at tc_extra (where plain
  // hard spheres collapse, beyond phi = 0.58).
  const auto tc_phis = r.numbers(ed, "ed", "tc_phi", -kAny, kAny, "a number", false);
  const double tc_extra = r.number(ed, "ed", "tc_extra", -kAny, kAny, "a number", 1e-5);
  if (!tc_phis.empty() && !(tc_extra > 0)) r.fail("ed.tc_extra", "must be > 0 (the TC duration of the tc_phi states)");
  // One run of the sweep: its id (with its seed where the sweep has several)
  // and arguments.
  auto ed_run = [&](double phi, double n, double seed, double tc_run, bool seed_in_id) {
    RunSpec s;
    s.kind = "ed";
    s.id = fmt::format("ed_phi{:.3f}_n{:g}", phi, n) + (seed_in_id ? "_seed" + g(seed) : "");
    s.args = {"ed", "--phi", g(phi), "--n", g(n), "--en", g(en), "--et", g(et), "--shear", g(shear),
              "--equilibrate", g(eq), "--average", g(av), "--seed", g(seed)};
    if (tc_run > 0) s.args.insert(s.args.end(), {"--tc", g(tc_run)});
    runs.push_back(std::move(s));
  };
  for (double phi : tc_phis)
    if (std::find(phis.begin(), phis.end(), phi) != phis.end())
      r.fail("ed.tc_phi", fmt::format("phi = {} is also in ed.phi: a state is run once", g(phi)));
  // The TC states run the first seed only.
  for (double n : ns)
    for (double phi : tc_phis) ed_run(phi, n, seeds.front(), tc_extra, false);
  for (double n : ns)
    for (double phi : phis)
      for (double seed : seeds) ed_run(phi, n, seed, tc, seeds.size() > 1);
}

// [shear]: the homogeneous-shear stiffness ladder of soft spheres, phi x
// t_c gammadot (bagnold shear --engine lammps), each beside the [ed] state of
// its phi (the report's shear ruler pairs them).
void add_shear_runs(const PresetReader& r, const toml::table& t, std::vector<RunSpec>& runs) {
  r.only_keys(t, "shear", {"phi", "tc_gd", "n", "en", "et", "strain", "dt_fraction", "seed"});
  const auto phis = r.numbers(t, "shear", "phi", -kAny, kAny, "a number");
  const auto tcs = r.numbers(t, "shear", "tc_gd", -kAny, kAny, "a number");
  const double n = r.number(t, "shear", "n", -kAny, kAny, "a number", 500);
  const double en = r.number(t, "shear", "en", -kAny, kAny, "a number", 0.9);
  const double et = r.number(t, "shear", "et", -kAny, kAny, "a number", 0.9);
  const double strain = r.number(t, "shear", "strain", -kAny, kAny, "a number", 40);
  const double dt_fraction = r.number(t, "shear", "dt_fraction", -kAny, kAny, "a number", 20);
  const double seed = r.number(t, "shear", "seed", -kAny, kAny, "a number", 48271);
  for (double phi : phis)
    for (double tc : tcs) {
      RunSpec s;
      s.kind = "shear";
      s.id = fmt::format("shear_phi{:.3f}_tcgd{}", phi, g(tc));
      s.args = {"shear", "--engine", "lammps", "--phi", g(phi), "--n", g(n), "--en", g(en), "--et", g(et),
                "--tc-gd", g(tc), "--strain", g(strain), "--dt-fraction", g(dt_fraction), "--seed", g(seed)};
      runs.push_back(std::move(s));
    }
}

// What every chute of one table ([chute] or [liggghts]) shares.
struct ChuteTable {
  std::string section, engine, geometry;
  double en = 0.9, et = 0.9;
  int np = 1;
  RunSpec run(double theta, double kn) const {
    RunSpec s;
    s.kind = "chute";
    s.ranks = np;
    s.id = chute_id(engine, theta, kn);
    s.args = {"chute", "--theta", g(theta), "--kn", g(kn), "--en", g(en), "--et", g(et), "--preset", geometry,
              "--np", std::to_string(np)};
    if (engine != "lammps") s.args.insert(s.args.end(), {"--engine", engine});
    return s;
  }
};

// The tables of an array key ([[<section>.<key>]]), each with its section name for messages.
template <class Each>
void for_each_table(const PresetReader& r, const toml::table& t, const std::string& section, const char* key,
                    Each each) {
  const auto* node = t.get(key);
  if (!node) return;
  const auto* arr = node->as_array();
  if (!arr) r.fail(section + "." + key, std::string("must be an array of tables [[...") + key + "]]");
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const std::string sec = section + "." + key + "[" + std::to_string(i) + "]";
    const auto* c = arr->get(i)->as_table();
    if (!c) r.fail(sec, "must be a table");
    each(*c, sec);
  }
}

// Single (theta, kn) points beside the grid, e.g. one stiff run.
void add_points(const PresetReader& r, const toml::table& t, const ChuteTable& table, std::vector<RunSpec>& runs) {
  for_each_table(r, t, table.section, "point", [&](const toml::table& c, const std::string& sec) {
    r.only_keys(c, sec, {"theta", "kn", "dt_fraction"});
    const auto thetas = r.numbers(c, sec, "theta", -kAny, kAny, "a number");
    const double kn = r.number(c, sec, "kn", -kAny, kAny, "a number");
    const double dt = r.number(c, sec, "dt_fraction", -kAny, kAny, "a number", 50);
    for (double theta : thetas) {
      RunSpec run = table.run(theta, kn);
      if (dt != 50) run.args.insert(run.args.end(), {"--dt-fraction", g(dt)});
      runs.push_back(std::move(run));
    }
  });
}

// Stiffness continuation inside one run: equilibrate at from_kn, ramp to kn.
void add_continuations(const PresetReader& r, const toml::table& t, const ChuteTable& table,
                       std::vector<RunSpec>& runs) {
  if (t.get("continuation") && table.engine != "lammps")
    r.fail(table.section + ".continuation", "exists only for LAMMPS ([chute])");
  for_each_table(r, t, table.section, "continuation", [&](const toml::table& c, const std::string& sec) {
    r.only_keys(c, sec, {"theta", "kn", "from_kn"});
    const auto thetas = r.numbers(c, sec, "theta", -kAny, kAny, "a number");
    const double kn = r.number(c, sec, "kn", -kAny, kAny, "a number");
    const double from = r.number(c, sec, "from_kn", -kAny, kAny, "a number");
    if (!(from < kn)) r.fail(sec + ".from_kn", "must be softer than kn (continuation goes stiffer)");
    for (double theta : thetas) {
      RunSpec s = table.run(theta, kn);
      s.id += "_from" + kn_tag(from);
      s.args.insert(s.args.end(), {"--kn-start", g(from)});
      runs.push_back(std::move(s));
    }
  });
}

// [liggghts] start = "lammps": the LIGGGHTS chute starts from the state the
// LAMMPS chute it names does not build.
bool starts_from_lammps(const PresetReader& r, const toml::table& root) {
  const auto* t = root["liggghts"].as_table();
  return t && r.word(*t, "liggghts", "start", {"own", "lammps"}, "own") == "lammps";
}

// [chute] or [liggghts]: the grid theta x kn, its points and continuations.
void add_chute_runs(const PresetReader& r, const toml::table& root, const char* section, const std::string& engine,
                    int np, std::vector<RunSpec>& runs) {
  const auto* t = root[section].as_table();
  if (!t) return;
  const bool liggghts = engine == "liggghts";
  std::set<std::string> keys{"geometry", "theta", "kn", "en", "et", "point", "continuation", "ladder"};
  if (liggghts) keys.insert({"start", "t_equil", "t_sample"});
  r.only_keys(*t, section, keys);
  if (liggghts && starts_from_lammps(r, root)) return;  // add_engine_pairs, once every LAMMPS run is known
  for (const char* key : {"t_equil", "t_sample"})
    if (liggghts && t->get(key))
      r.fail(std::string(section) + "." + key, "sets the runs from one state: only with start = \"lammps\"");
  ChuteTable table;
  table.section = section;
  table.engine = engine;
  table.geometry = r.word(*t, section, "geometry", {"quick", "narrow", "paper"}, "quick");
  table.en = r.number(*t, section, "en", -kAny, kAny, "a number", 0.9);
  table.et = r.number(*t, section, "et", -kAny, kAny, "a number", 0.9);
  table.np = np;
  // A table with ladders may have no grid.
  const bool grid_required = !t->get("ladder");
  const auto thetas = r.numbers(*t, section, "theta", -kAny, kAny, "a number", grid_required);
  const auto kns = r.numbers(*t, section, "kn", -kAny, kAny, "a number", grid_required);
  if (thetas.empty() != kns.empty()) r.fail(section, "needs both theta and kn for its grid, or neither");
  for (double kn : kns)
    for (double theta : thetas) runs.push_back(table.run(theta, kn));
  add_points(r, *t, table, runs);
  add_continuations(r, *t, table, runs);
}

// [[edchute]]: event-driven chutes (bagnold chute --engine ed), each table
// a grid theta x kn (kn: the stiffness whose DE contact time is the TC
// duration; 0: no TC), from their own start or, with from_kn, from the final
// state of the DE chute (a [chute] run or ladder stage) at that angle and k_n.
void add_ed_chute_table(const PresetReader& r, const toml::table& t, const std::string& sec, std::vector<RunSpec>& runs) {
  r.only_keys(t, sec, {"geometry", "theta", "kn", "en", "et", "t_equil", "t_sample", "from_kn", "u_surface"});
  const std::string geometry = r.word(t, sec, "geometry", {"quick", "narrow", "paper"}, "quick");
  const double en = r.number(t, sec, "en", -kAny, kAny, "a number", 0.9);
  const double et = r.number(t, sec, "et", -kAny, kAny, "a number", 0.9);
  const auto thetas = r.numbers(t, sec, "theta", -kAny, kAny, "a number");
  const auto kns = r.numbers(t, sec, "kn", -kAny, kAny, "a number");
  const auto t_equil = r.numbers(t, sec, "t_equil", -kAny, kAny, "a number", false);
  const auto t_sample = r.numbers(t, sec, "t_sample", -kAny, kAny, "a number", false);
  const auto from = r.numbers(t, sec, "from_kn", -kAny, kAny, "a number", false);
  // u_surface: the start's surface velocity, one per angle (a start near the
  // hard-sphere flow, which the DE deck's estimate underestimates above 23 deg).
  const auto us = r.numbers(t, sec, "u_surface", -kAny, kAny, "a number", false);
  if (t_equil.size() > 1 || t_sample.size() > 1 || from.size() > 1)
    r.fail(sec, "t_equil, t_sample and from_kn are single numbers");
  if (!us.empty() && us.size() != thetas.size())
    r.fail(sec + ".u_surface", fmt::format("has {} values for {} angles (give one per angle)", us.size(), thetas.size()));
  if (!us.empty() && !from.empty()) r.fail(sec, "u_surface is the start of an own packing: not with from_kn");
  for (std::size_t a = 0; a < thetas.size(); ++a)
    for (double kn : kns) {
      const double theta = thetas[a];
      RunSpec s;
      s.kind = "chute";
      s.id = fmt::format("chute_ed_theta{:g}_kn{}", theta, kn > 0 ? kn_tag(kn) : std::string("inf"));
      s.args = {"chute", "--engine", "ed", "--theta", g(theta), "--en", g(en), "--et", g(et), "--preset", geometry};
      if (kn > 0)
        s.args.insert(s.args.end(), {"--kn", g(kn)});
      else
        s.args.insert(s.args.end(), {"--tc", "0"});
      if (!t_equil.empty()) s.args.insert(s.args.end(), {"--t-equil", g(t_equil[0])});
      if (!t_sample.empty()) s.args.insert(s.args.end(), {"--t-sample", g(t_sample[0])});
      if (!us.empty()) {
        s.id += fmt::format("_us{:g}", us[a]);
        s.args.insert(s.args.end(), {"--u-surface", g(us[a])});
      } else if (from.empty()) {
        // Without u_surface a preset's ED chute starts from the deck's estimate, as the DE chute does
        // (from below; bagnold chute --engine ed alone starts from above).
        s.args.insert(s.args.end(), {"--u-surface", "-1"});
      }
      if (!from.empty()) {
        // The DE run at (theta, from_kn): a grid run or a ladder stage (its id then ends in _from<below>).
        const std::string de = chute_id("lammps", theta, from[0]);
        const auto it = std::find_if(runs.begin(), runs.end(), [&](const RunSpec& o) {
          return o.id == de || o.id.rfind(de + "_from", 0) == 0;
        });
        if (it == runs.end())
          r.fail(sec + ".from_kn", fmt::format("= {:g}: the preset has no LAMMPS chute at theta = {:g} and k_n = {:g} to start from",
                                               from[0], theta, from[0]));
        s.after = it->id;
        s.id += "_from" + kn_tag(from[0]);
        s.args.insert(s.args.end(), {"--kn-from", g(from[0])});
      }
      runs.push_back(std::move(s));
    }
}

// [liggghts] start = "lammps": the engine cross-check from one state. Per
// (theta, kn) of the grid, the LIGGGHTS chute and a LAMMPS twin both start
// from the final state of the preset's LAMMPS chute at (theta, kn) (a grid
// run or a ladder's first stage), read by each engine from the same data
// file, and measure the same interval after it (t_equil, default 0, then
// t_sample, default the geometry's); ids <engine>_..._from_state.
void add_engine_pairs(const PresetReader& r, const toml::table& root, int np, std::vector<RunSpec>& runs) {
  if (!starts_from_lammps(r, root)) return;
  const auto& t = *root["liggghts"].as_table();
  const std::string geometry = r.word(t, "liggghts", "geometry", {"quick", "narrow", "paper"}, "quick");
  const double en = r.number(t, "liggghts", "en", -kAny, kAny, "a number", 0.9);
  const double et = r.number(t, "liggghts", "et", -kAny, kAny, "a number", 0.9);
  const auto thetas = r.numbers(t, "liggghts", "theta", -kAny, kAny, "a number");
  const auto kns = r.numbers(t, "liggghts", "kn", -kAny, kAny, "a number");
  const auto t_equil = r.numbers(t, "liggghts", "t_equil", -kAny, kAny, "a number", false, {0});
  const auto t_sample = r.numbers(t, "liggghts", "t_sample", -kAny, kAny, "a number", false);
  if (t_equil.size() > 1 || t_sample.size() > 1) r.fail("liggghts", "t_equil and t_sample are single numbers");
  if (t.get("point")) r.fail("liggghts.point", "is for LIGGGHTS chutes from their own start, not with start = \"lammps\"");
  for (double kn : kns)
    for (double theta : thetas) {
      const std::string source = chute_id("lammps", theta, kn);
      const auto it = std::find_if(runs.begin(), runs.end(), [&](const RunSpec& o) { return o.id == source; });
      if (it == runs.end())
        r.fail("liggghts.start", fmt::format("= \"lammps\": the preset has no LAMMPS chute at theta = {:g} and k_n = {:g} "
                                             "to start from (add it to [chute])",
                                             theta, kn));
      if (arg_of(it->args, "--preset") != geometry)
        r.fail("liggghts.geometry", fmt::format("= \"{}\": the LAMMPS chute {} it starts from is of geometry '{}'",
                                                geometry, source, arg_of(it->args, "--preset")));
      for (const std::string engine : {"liggghts", "lammps"}) {
        RunSpec s;
        s.kind = "chute";
        s.ranks = np;
        s.id = chute_id(engine, theta, kn) + "_from_state";
        s.after = source;
        s.from_state = true;
        s.args = {"chute", "--engine", engine, "--theta", g(theta), "--kn", g(kn), "--en", g(en), "--et", g(et),
                  "--preset", geometry, "--np", std::to_string(np), "--t-equil", g(t_equil[0])};
        if (!t_sample.empty()) s.args.insert(s.args.end(), {"--t-sample", g(t_sample[0])});
        runs.push_back(std::move(s));
      }
    }
}

void add_ed_chute_runs(const PresetReader& r, const toml::table& root, std::vector<RunSpec>& runs) {
  const toml::node* node = root.get("edchute");
  if (!node) return;
  if (const auto* t = node->as_table()) return add_ed_chute_table(r, *t, "edchute", runs);
  for_each_table(r, root, "", "edchute", [&](const toml::table& c, const std::string& sec) {
    add_ed_chute_table(r, c, sec.substr(1), runs);
  });
}

// Every id once, and each run's arguments checked by the command that will
// read them, so a preset and the command line accept the same values.
void check_runs(const PresetReader& r, const std::string& path, const std::vector<RunSpec>& runs) {
  std::set<std::string> ids;
  for (const auto& s : runs)
    if (!ids.insert(s.id).second) r.fail("runs", "repeat: '" + s.id + "' appears twice");
  for (const auto& s : runs) {
    try {
      check_run_arguments(s.args);
    } catch (const UsageError& e) {
      throw UsageError(path + ": run '" + s.id + "': " + e.what());
    }
  }
  if (runs.empty()) r.fail("preset", "defines no runs (add an [ed], [chute], [liggghts] or [edchute] table)");
}

}  // namespace

Preset load_preset(const std::string& name_or_path, int np) {
  const std::string path = preset_path(name_or_path);
  if (np < 1 || np > 4096) throw UsageError("--np = " + std::to_string(np) + " is outside 1..4096");
  const toml::table root = parse_toml(path);
  const PresetReader r(path);
  Preset p = preset_header(r, root, path);
  if (const auto* ed = root["ed"].as_table()) add_ed_runs(r, *ed, p.runs);
  if (const auto* sh = root["shear"].as_table()) add_shear_runs(r, *sh, p.runs);
  add_chute_runs(r, root, "chute", "lammps", np, p.runs);
  add_chute_runs(r, root, "liggghts", "liggghts", np, p.runs);
  if (const auto* t = root["chute"].as_table()) add_ladders(r, *t, np, p.runs);
  add_engine_pairs(r, root, np, p.runs);
  add_ed_chute_runs(r, root, p.runs);
  check_runs(r, path, p.runs);
  return p;
}

}  // namespace bagnold::apps
