#include "campaign.hpp"

#include "chute_deck.hpp"

#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <fmt/core.h>
#include <toml++/toml.h>

#include "bagnold/analysis/report.hpp"
#include "bagnold/analysis/result_file.hpp"
#include "bagnold/theory/contact.hpp"
#include "cli_support.hpp"
#include "commands.hpp"
#include "process.hpp"

#ifndef BAGNOLD_INPUTS_DIR
#define BAGNOLD_INPUTS_DIR ""
#endif

namespace bagnold::apps {

namespace fs = std::filesystem;

std::string presets_dir() {
  if (const char* env = std::getenv("BAGNOLD_INPUTS_DIR")) return std::string(env) + "/presets";
  return std::string(BAGNOLD_INPUTS_DIR) + "/presets";
}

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

std::string g(double v) { return fmt::format("{:.15g}", v); }

std::string kn_tag(double kn) {
  // Only a stiffness > 0 has a decade; any other value is refused by the
  // chute's own check (check_run_arguments) under an id that shows it.
  if (!(kn > 0 && std::isfinite(kn))) return fmt::format("{:g}", kn);
  const int e = static_cast<int>(std::floor(std::log10(kn) + 1e-9));
  const double m = kn / std::pow(10.0, e);
  return fmt::format("{:g}e{}", std::round(m * 1000) / 1000, e);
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

}  // namespace

Preset load_preset(const std::string& name_or_path, int np) {
  std::string path = name_or_path;
  if (name_or_path.find('/') == std::string::npos && name_or_path.find(".toml") == std::string::npos)
    path = presets_dir() + "/" + name_or_path + ".toml";
  if (!fs::exists(path)) {
    std::string known;
    if (fs::is_directory(presets_dir()))
      for (const auto& e : fs::directory_iterator(presets_dir()))
        if (e.path().extension() == ".toml") known += (known.empty() ? "" : ", ") + e.path().stem().string();
    throw UsageError("--preset = '" + name_or_path + "': no such preset or file (presets: " + known + ")");
  }
  if (np < 1 || np > 4096) throw UsageError("--np = " + std::to_string(np) + " is outside 1..4096");
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    std::ostringstream s;
    s << path << ":" << e.source().begin.line << ":" << e.source().begin.column << ": " << e.description();
    throw UsageError(s.str());
  }
  PresetReader r(path);
  r.only_keys(root, "", {"name", "description", "ed", "chute", "liggghts"});
  for (const char* key : {"name", "description"})
    if (root.get(key) && !root.get(key)->is_string()) r.fail(key, "must be a string, in quotes");
  for (const char* key : {"ed", "chute", "liggghts"})
    if (root.get(key) && !root.get(key)->is_table())
      r.fail(key, std::string("must be a table ([") + key + "] and its keys below it)");
  Preset p;
  p.path = fs::absolute(path).string();
  p.name = root["name"].value_or(fs::path(path).stem().string());
  p.description = root["description"].value_or(std::string());
  for (char c : p.name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_'))
      r.fail("name", "= '" + p.name + "' may hold only letters, digits, '-' and '_'");

  if (const auto* ed = root["ed"].as_table()) {
    r.only_keys(*ed, "ed", {"phi", "n", "en", "et", "shear", "equilibrate", "average", "seed", "tc"});
    // Types here; ranges where `bagnold ed` reads them (check_run_arguments below).
    const auto phis = r.numbers(*ed, "ed", "phi", -kAny, kAny, "a number");
    const auto ns = r.numbers(*ed, "ed", "n", -kAny, kAny, "a number");
    const double en = r.number(*ed, "ed", "en", -kAny, kAny, "a number", 0.9);
    const double et = r.number(*ed, "ed", "et", -kAny, kAny, "a number", 0.9);
    const double shear = r.number(*ed, "ed", "shear", -kAny, kAny, "a number", 1.0);
    const double eq = r.number(*ed, "ed", "equilibrate", -kAny, kAny, "a number", 2e4);
    const double av = r.number(*ed, "ed", "average", -kAny, kAny, "a number", 2e4);
    const double seed = r.number(*ed, "ed", "seed", -kAny, kAny, "a number", 1);
    const double tc = r.number(*ed, "ed", "tc", -kAny, kAny, "a number", 0);
    for (double n : ns)
      for (double phi : phis) {
        RunSpec s;
        s.kind = "ed";
        s.id = fmt::format("ed_phi{:.3f}_n{:g}", phi, n);
        s.args = {"ed", "--phi", g(phi), "--n", g(n), "--en", g(en), "--et", g(et), "--shear", g(shear),
                  "--equilibrate", g(eq), "--average", g(av), "--seed", g(seed)};
        if (tc > 0) s.args.insert(s.args.end(), {"--tc", g(tc)});
        p.runs.push_back(std::move(s));
      }
  }
  auto chutes = [&](const char* section, const std::string& engine) {
    const auto* t = root[section].as_table();
    if (!t) return;
    r.only_keys(*t, section, {"geometry", "theta", "kn", "en", "et", "point", "continuation", "ladder"});
    const std::string geometry = r.word(*t, section, "geometry", {"quick", "narrow", "paper"}, "quick");
    // The grid theta x kn; a table with ladders may have none.
    const bool grid_required = !t->get("ladder");
    const auto thetas = r.numbers(*t, section, "theta", -kAny, kAny, "a number", grid_required);
    const auto kns = r.numbers(*t, section, "kn", -kAny, kAny, "a number", grid_required);
    if (thetas.empty() != kns.empty()) r.fail(section, "needs both theta and kn for its grid, or neither");
    const double en = r.number(*t, section, "en", -kAny, kAny, "a number", 0.9);
    const double et = r.number(*t, section, "et", -kAny, kAny, "a number", 0.9);
    auto make = [&](double theta, double kn) {
      RunSpec s;
      s.kind = "chute";
      s.ranks = np;
      s.id = chute_id(engine, theta, kn);
      s.args = {"chute", "--theta", g(theta), "--kn", g(kn), "--en", g(en), "--et", g(et), "--preset", geometry,
                "--np", std::to_string(np)};
      if (engine != "lammps") s.args.insert(s.args.end(), {"--engine", engine});
      return s;
    };
    for (double kn : kns)
      for (double theta : thetas) p.runs.push_back(make(theta, kn));
    // Single (theta, kn) points beside the grid, e.g. one stiff run.
    if (const auto* pts = t->get("point")) {
      const auto* arr = pts->as_array();
      if (!arr) r.fail(std::string(section) + ".point", "must be an array of tables [[...point]]");
      for (std::size_t i = 0; i < arr->size(); ++i) {
        const std::string sec = std::string(section) + ".point[" + std::to_string(i) + "]";
        const auto* c = arr->get(i)->as_table();
        if (!c) r.fail(sec, "must be a table");
        r.only_keys(*c, sec, {"theta", "kn", "dt_fraction"});
        const auto pthetas = r.numbers(*c, sec, "theta", -kAny, kAny, "a number");
        const double kn = r.number(*c, sec, "kn", -kAny, kAny, "a number");
        const double dt = r.number(*c, sec, "dt_fraction", -kAny, kAny, "a number", 50);
        for (double theta : pthetas) {
          RunSpec run = make(theta, kn);
          if (dt != 50) run.args.insert(run.args.end(), {"--dt-fraction", g(dt)});
          p.runs.push_back(std::move(run));
        }
      }
    }
    // Stiffness continuation inside one run: equilibrate at from_kn, ramp to kn.
    if (const auto* cont = t->get("continuation")) {
      const auto* arr = cont->as_array();
      if (!arr) r.fail(std::string(section) + ".continuation", "must be an array of tables [[...continuation]]");
      if (engine != "lammps") r.fail(std::string(section) + ".continuation", "exists only for LAMMPS ([chute])");
      for (std::size_t i = 0; i < arr->size(); ++i) {
        const std::string sec = std::string(section) + ".continuation[" + std::to_string(i) + "]";
        const auto* c = arr->get(i)->as_table();
        if (!c) r.fail(sec, "must be a table");
        r.only_keys(*c, sec, {"theta", "kn", "from_kn"});
        const auto cthetas = r.numbers(*c, sec, "theta", -kAny, kAny, "a number");
        const double kn = r.number(*c, sec, "kn", -kAny, kAny, "a number");
        const double from = r.number(*c, sec, "from_kn", -kAny, kAny, "a number");
        if (!(from < kn)) r.fail(sec + ".from_kn", "must be softer than kn (continuation goes stiffer)");
        for (double theta : cthetas) {
          RunSpec s = make(theta, kn);
          s.id += "_from" + kn_tag(from);
          s.args.insert(s.args.end(), {"--kn-start", g(from)});
          p.runs.push_back(std::move(s));
        }
      }
    }
  };
  chutes("chute", "lammps");
  chutes("liggghts", "liggghts");
  if (const auto* t = root["chute"].as_table()) add_ladders(r, *t, np, p.runs);

  std::set<std::string> ids;
  for (const auto& s : p.runs)
    if (!ids.insert(s.id).second) r.fail("runs", "repeat: '" + s.id + "' appears twice");
  // Each run's arguments are checked by the command that will read them, so
  // a preset and the command line accept the same values.
  for (const auto& s : p.runs) {
    try {
      check_run_arguments(s.args);
    } catch (const UsageError& e) {
      throw UsageError(path + ": run '" + s.id + "': " + e.what());
    }
  }
  if (p.runs.empty()) r.fail("preset", "defines no runs (add an [ed], [chute] or [liggghts] table)");
  return p;
}

bool run_is_complete(const std::string& result_path) {
  if (!fs::exists(result_path)) return false;
  try {
    return analysis::ResultFile::read(result_path).status() != analysis::status::failed;
  } catch (const analysis::ResultFileError&) {
    return false;  // unreadable: run it again (the new file replaces it atomically)
  }
}

bool chute_deck_changed(const std::string& result_path, const RunSpec& spec) {
  if (spec.kind != "chute") return false;
  std::string engine = "lammps";
  for (std::size_t i = 0; i + 1 < spec.args.size(); ++i)
    if (spec.args[i] == "--engine") engine = spec.args[i + 1];
  const bool stage = !spec.after.empty();
  const std::string now = deck_fingerprint(stage ? default_continue_deck() : default_chute_deck(engine));
  try {
    const auto r = analysis::ResultFile::read(result_path);
    if (!r.parameters().count("deck_fingerprint")) return true;  // written before fingerprints: unknown deck
    return r.parameter_string("deck_fingerprint") != now;
  } catch (const analysis::ResultFileError&) {
    return true;
  }
}

std::string restart_of(const RunSpec& spec, const std::string& out_dir) {
  return (fs::path(out_dir) / "work" / (spec.id + ".restart")).string();
}

namespace {

// A complete stage whose lower stage's restart is not the one it started from.
bool stage_is_stale(const std::string& result_path, const RunSpec& spec, const std::string& out_dir) {
  if (spec.after.empty()) return false;
  const std::string below = (fs::path(out_dir) / "work" / (spec.after + ".restart")).string();
  if (!fs::exists(below)) return false;  // nothing to compare with; the lower stage is not re-run for it
  try {
    const auto r = analysis::ResultFile::read(result_path);
    if (!r.parameters().count("restart_in_fingerprint")) return true;
    return r.parameter_string("restart_in_fingerprint") != deck_fingerprint(below);
  } catch (const analysis::ResultFileError&) {
    return true;
  }
}

std::string self_exe() {
  std::error_code ec;
  auto p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("bagnold") : p.string();
}

// ED runs checkpoint into DIR/work/<id>.ckpt every kCheckpointEvery collisions
// per particle; a run killed part-way resumes from it on the next invocation
// (bitwise identical to an uninterrupted run, tests/ed/test_checkpoint.cpp).
constexpr const char* kCheckpointEvery = "2000";

std::string checkpoint_of(const RunSpec& s, const std::string& out_dir) {
  return (fs::path(out_dir) / "work" / (s.id + ".ckpt")).string();
}

// work/<id>.args: the arguments the run was started with, one per line (the
// rank count left out: it changes no result but the chaos of the trajectory).
// A checkpoint or result whose run had other arguments is not this run's.
std::string args_of(const RunSpec& s) {
  std::string out;
  for (std::size_t i = 0; i < s.args.size(); ++i) {
    if (s.args[i] == "--np" && i + 1 < s.args.size()) {
      ++i;
      continue;
    }
    out += s.args[i] + "\n";
  }
  return out;
}
std::string args_file(const RunSpec& s, const std::string& out_dir) {
  return (fs::path(out_dir) / "work" / (s.id + ".args")).string();
}
// "" (no record: a run from before the records, taken as it is), "same" or "other".
std::string recorded_args(const RunSpec& s, const std::string& out_dir) {
  std::ifstream in(args_file(s, out_dir));
  if (!in) return "";
  std::stringstream text;
  text << in.rdbuf();
  return text.str() == args_of(s) ? "same" : "other";
}

std::vector<std::string> command_of(const RunSpec& s, const std::string& out_dir) {
  std::vector<std::string> cmd = s.args;
  if (s.kind == "ed") {
    const std::string ckpt = checkpoint_of(s, out_dir);
    if (fs::exists(ckpt) && recorded_args(s, out_dir) == "other") {
      // Made with other parameters (the preset changed): never merged into this run.
      fs::rename(ckpt, ckpt + ".other-parameters");
    }
    if (fs::exists(ckpt))
      cmd = {"ed", "--resume", ckpt};  // the checkpoint fixes the run's parameters
    cmd.insert(cmd.end(), {"--checkpoint", ckpt, "--checkpoint-every", kCheckpointEvery});
  }
  if (s.kind == "chute" && s.args.size() > 0 && std::find(s.args.begin(), s.args.end(), "--engine") == s.args.end()) {
    // Every LAMMPS chute keeps its final state: a ladder stage continues it.
    cmd.insert(cmd.end(), {"--restart-out", restart_of(s, out_dir)});
    if (!s.after.empty()) cmd.insert(cmd.end(), {"--restart-in", (fs::path(out_dir) / "work" / (s.after + ".restart")).string()});
  }
  cmd.insert(cmd.end(), {"--out", (fs::path(out_dir) / (s.id + ".h5")).string(), "--format", "json"});
  return cmd;
}

std::string tail_of(const std::string& path, std::size_t max_lines = 3) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);)
    if (!l.empty()) lines.push_back(l);
  std::string out;
  for (std::size_t i = lines.size() > max_lines ? lines.size() - max_lines : 0; i < lines.size(); ++i)
    out += (out.empty() ? "" : " | ") + lines[i];
  return out;
}

void record_failure(const RunSpec& s, const std::string& out_dir, const std::string& reason) {
  analysis::ResultWriter w((fs::path(out_dir) / (s.id + ".h5")).string(), s.kind);
  w.set_status(analysis::status::failed, reason);
  for (std::size_t i = 1; i + 1 < s.args.size(); i += 2)
    if (s.args[i].rfind("--", 0) == 0) {
      const std::string& v = s.args[i + 1];
      char* end = nullptr;
      const double d = std::strtod(v.c_str(), &end);
      if (end != v.c_str() && *end == '\0')
        w.parameter(s.args[i].substr(2), d);
      else
        w.parameter(s.args[i].substr(2), v);
    }
  w.commit();
}

// Removes the temporary result files <id>.h5.tmp-<pid> a killed run of this
// invocation's runs left behind. Another job of the same campaign (a Slurm
// job beside this one) may be writing its own run's temporary right now:
// only this invocation's runs are touched, and none whose writer still lives.
void remove_stale_temporaries(const std::string& out_dir, const std::vector<const RunSpec*>& runs) {
  std::set<std::string> mine;
  for (const auto* s : runs) mine.insert(s->id + ".h5.tmp-");
  for (const auto& e : fs::directory_iterator(out_dir)) {
    const std::string name = e.path().filename().string();
    const auto at = name.find(".h5.tmp-");
    if (at == std::string::npos || !mine.count(name.substr(0, at + 8))) continue;
    const long pid = std::strtol(name.c_str() + at + 8, nullptr, 10);
    if (pid > 0 && ::kill(static_cast<pid_t>(pid), 0) == 0) continue;  // still being written
    std::error_code ec;
    fs::remove(e.path(), ec);
  }
}

}  // namespace

namespace {

struct Running {
  const RunSpec* spec;
  std::chrono::steady_clock::time_point start;
  std::string log;
  int lock_fd = -1;
};

// The runs of todo that must run now; the complete ones go to `skipped`.
// A stage is re-run when the stage below it is (its restart will change).
std::vector<const RunSpec*> runs_to_do(const std::vector<const RunSpec*>& todo, const Preset& preset,
                                       const CampaignOptions& o, std::vector<RunOutcome>& skipped) {
  std::vector<const RunSpec*> pending;
  std::set<std::string> rerun;
  auto has_pending_stage_above = [&](const RunSpec& s) {
    for (const auto& up : preset.runs)
      if (up.after == s.id && !run_is_complete((fs::path(o.out_dir) / (up.id + ".h5")).string())) return true;
    return false;
  };
  for (const auto* s : todo) {
    const auto path = (fs::path(o.out_dir) / (s->id + ".h5")).string();
    const bool complete = run_is_complete(path);
    std::string why;
    if (complete && recorded_args(*s, o.out_dir) == "other") why = "result was made with other parameters (the preset changed)";
    else if (complete && chute_deck_changed(path, *s)) why = "result is from another version of the chute deck";
    else if (complete && !s->after.empty() && rerun.count(s->after)) why = "the stage it continues is run again";
    else if (complete && stage_is_stale(path, *s, o.out_dir)) why = "the stage it continues has changed since";
    else if (complete && s->kind == "chute" && !fs::exists(restart_of(*s, o.out_dir)) && has_pending_stage_above(*s))
      why = "a stage above it needs its final state (restart), which is missing";
    if (complete && why.empty()) {
      skipped.push_back({s->id, analysis::ResultFile::read(path).status(), "", 0, true});
      continue;
    }
    if (complete && !o.quiet) fmt::print(stderr, "{:>24}: {}: run again\n", s->id, why);
    rerun.insert(s->id);
    pending.push_back(s);
  }
  return pending;
}

// work/<id>.lock, locked (flock) for as long as the run or anything it started
// lives: the descriptor is inherited by the run and by its engine, so a second
// campaign in the same folder (or one started after this one was killed with
// its runs still going) sees the run as taken. -1 when another process holds
// it for longer than a run stopped by its campaign's death takes to end.
int lock_run(const RunSpec& s, const std::string& out_dir) {
  const std::string path = (fs::path(out_dir) / "work" / (s.id + ".lock")).string();
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot open " + path);
  for (int attempt = 0; ::flock(fd, LOCK_EX | LOCK_NB) != 0; ++attempt) {
    if (attempt == 50) {
      ::close(fd);
      return -1;
    }
    ::usleep(100000);
  }
  return fd;
}

pid_t start_run(const RunSpec& s, const std::string& out_dir, const std::string& exe, int lock_fd) {
  const auto cmd = command_of(s, out_dir);
  analysis::write_file_atomically(args_file(s, out_dir), args_of(s));
  const std::string log = (fs::path(out_dir) / "logs" / (s.id + ".log")).string();
  const std::string json = (fs::path(out_dir) / "logs" / (s.id + ".json")).string();
  Launch launch;
  launch.argv.push_back(exe);
  launch.argv.insert(launch.argv.end(), cmd.begin(), cmd.end());
  launch.stdout_file = json;
  launch.stderr_file = log;
  // Its own process group, so that stopping the campaign stops the run and
  // the engine it launched; SIGTERM if the campaign dies without a chance to
  // stop it; the run and its engine inherit the lock.
  launch.own_group = true;
  launch.die_with_parent = true;
  launch.inherit_fd = lock_fd;
  return spawn(launch);
}

volatile std::sig_atomic_t stop_signal = 0;
extern "C" void request_stop(int sig) { stop_signal = sig; }

// SIGINT, SIGTERM and SIGHUP stop the campaign between events (waitpid
// returns EINTR: no SA_RESTART); the previous handlers come back at the end.
class StopOnSignal {
 public:
  StopOnSignal() {
    stop_signal = 0;
    struct sigaction sa {};
    sa.sa_handler = request_stop;
    sigemptyset(&sa.sa_mask);
    for (int k = 0; k < 3; ++k) sigaction(kSignals[k], &sa, &old_[k]);
  }
  ~StopOnSignal() {
    for (int k = 0; k < 3; ++k) sigaction(kSignals[k], &old_[k], nullptr);
  }
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

 private:
  static constexpr int kSignals[3] = {SIGINT, SIGTERM, SIGHUP};
  struct sigaction old_[3];
};

// The outcome of a finished run from its result file; a run that left none is
// recorded as failed with its exit status and the tail of its log.
RunOutcome collect_run(const Running& r, int wstatus, const std::string& out_dir) {
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - r.start).count();
  const auto path = (fs::path(out_dir) / (r.spec->id + ".h5")).string();
  RunOutcome out{r.spec->id, "", "", secs, false};
  const bool exited_ok = WIFEXITED(wstatus) && WEXITSTATUS(wstatus) == 0;
  bool have_file = false;
  try {
    const auto rf = analysis::ResultFile::read(path);
    out.status = rf.status();
    out.reason = rf.status_reason();
    have_file = true;
  } catch (const analysis::ResultFileError&) {
  }
  if (!have_file || out.status == analysis::status::failed) {
    // A checkpoint that could not be resumed must not block every later attempt.
    const std::string ckpt = checkpoint_of(*r.spec, out_dir);
    if (r.spec->kind == "ed" && fs::exists(ckpt)) fs::rename(ckpt, ckpt + ".failed");
  }
  if (!have_file) {
    std::string reason = exited_ok ? "exited 0 but wrote no result file"
                         : WIFSIGNALED(wstatus) ? "killed by signal " + std::to_string(WTERMSIG(wstatus))
                                                : "exit status " + std::to_string(WEXITSTATUS(wstatus));
    const auto tail = tail_of(r.log);
    if (!tail.empty()) reason += ": " + tail;
    record_failure(*r.spec, out_dir, reason);
    out.status = analysis::status::failed;
    out.reason = reason;
  }
  return out;
}

}  // namespace

namespace {

// Stops every running run (its whole process group: the run and its engine)
// and waits for them; what they leave is a temporary, removed by the next
// campaign, and an ED checkpoint, resumed by it.
void stop_runs(std::map<pid_t, Running>& running, int sig, bool quiet) {
  if (!quiet)
    fmt::print(stderr, "campaign: {} received: stopping {} running run{}; finished results are kept, "
                       "a re-run resumes the rest\n", strsignal(sig), running.size(), running.size() == 1 ? "" : "s");
  for (const auto& [pid, r] : running) ::kill(-pid, SIGTERM);
  for (auto& [pid, r] : running) {
    int wstatus = 0;
    while (waitpid(pid, &wstatus, 0) < 0 && errno == EINTR) {
    }
    ::close(r.lock_fd);
  }
  running.clear();
}

}  // namespace

std::vector<RunOutcome> run_campaign(const Preset& preset, const CampaignOptions& o) {
  const StopOnSignal stop_on_signal;
  fs::create_directories(o.out_dir);
  fs::create_directories(fs::path(o.out_dir) / "logs");
  fs::create_directories(fs::path(o.out_dir) / "work");
  // Keep the preset beside its results: a report names what produced it.
  fs::copy_file(preset.path, fs::path(o.out_dir) / "preset.toml", fs::copy_options::overwrite_existing);

  std::vector<const RunSpec*> todo;
  std::set<std::string> only(o.only.begin(), o.only.end());
  for (const auto& id : only) {
    bool found = false;
    for (const auto& s : preset.runs) found = found || s.id == id;
    if (!found) throw UsageError("--run = '" + id + "' is not a run of preset " + preset.name + " (see --list)");
  }
  for (const auto& s : preset.runs)
    if (only.empty() || only.count(s.id)) todo.push_back(&s);
  remove_stale_temporaries(o.out_dir, todo);

  std::vector<RunOutcome> outcomes;
  std::vector<const RunSpec*> pending = runs_to_do(todo, preset, o, outcomes);
  // Longest remaining work first (list scheduling): a chain of stages runs one
  // stage at a time, so its head is ranked by the estimated cost of the whole
  // chain above it; single runs by their own cost. Started in this order, the
  // campaign ends soonest, with no core idle beside one long last run.
  std::map<std::string, double> chain;  // estimated seconds of a run and every stage that continues it
  for (auto it = preset.runs.rbegin(); it != preset.runs.rend(); ++it) {
    chain[it->id] += estimate_run_cost(*it).single_rank_seconds;
    if (!it->after.empty()) chain[it->after] = std::max(chain[it->after], chain[it->id]);
  }
  std::stable_sort(pending.begin(), pending.end(),
                   [&](const RunSpec* a, const RunSpec* b) { return chain[a->id] > chain[b->id]; });
  const std::size_t total = todo.size();
  if (!o.quiet && !outcomes.empty())
    fmt::print(stderr, "campaign {}: {} of {} runs already complete, skipped\n", preset.name, outcomes.size(), total);

  const std::string exe = self_exe();
  std::map<pid_t, Running> running;
  std::set<std::string> failed;  // this invocation's failures: the stages above them cannot start
  for (const auto& r : outcomes)
    if (r.status == analysis::status::failed) failed.insert(r.id);
  const int jobs = std::max(1, o.jobs);
  auto finish = [&](RunOutcome out) {
    if (out.status == analysis::status::failed) failed.insert(out.id);
    outcomes.push_back(out);
    if (!o.quiet)
      fmt::print(stderr, "[{}/{}] {}: {}{} ({:.0f} s)\n", outcomes.size(), total, out.id, out.status,
                 out.reason.empty() ? "" : ": " + out.reason, out.seconds);
  };
  while (!pending.empty() || !running.empty()) {
    // Stages above a failed stage fail without running.
    for (auto it = pending.begin(); it != pending.end();) {
      if (!(*it)->after.empty() && failed.count((*it)->after)) {
        const std::string reason = "the stage it continues, " + (*it)->after + ", failed";
        record_failure(**it, o.out_dir, reason);
        finish({(*it)->id, analysis::status::failed, reason, 0, false});
        it = pending.erase(it);
      } else {
        ++it;
      }
    }
    // Start what can start: a stage once the stage below it has its restart.
    for (auto it = pending.begin(); it != pending.end() && static_cast<int>(running.size()) < jobs;) {
      const RunSpec& s = **it;
      const bool below_running = std::any_of(running.begin(), running.end(),
                                             [&](const auto& kv) { return kv.second.spec->id == s.after; });
      const bool below_pending = std::any_of(pending.begin(), pending.end(),
                                             [&](const RunSpec* q) { return q->id == s.after; });
      if (!s.after.empty() && (below_running || below_pending)) {
        ++it;
        continue;
      }
      if (!s.after.empty() && !fs::exists(fs::path(o.out_dir) / "work" / (s.after + ".restart"))) {
        const std::string reason = "the stage it continues, " + s.after + ", left no restart in " +
                                   (fs::path(o.out_dir) / "work").string() + " (run it first)";
        record_failure(s, o.out_dir, reason);
        finish({s.id, analysis::status::failed, reason, 0, false});
        it = pending.erase(it);
        continue;
      }
      const int lock_fd = lock_run(s, o.out_dir);
      if (lock_fd < 0) {
        const std::string reason = "being run by another process (it holds " +
                                   (fs::path(o.out_dir) / "work" / (s.id + ".lock")).string() +
                                   "); not started here, its result is kept when it ends";
        finish({s.id, kRunningElsewhere, reason, 0, false});
        it = pending.erase(it);
        continue;
      }
      pid_t pid;
      try {
        pid = start_run(s, o.out_dir, exe, lock_fd);
      } catch (const std::runtime_error& e) {
        // A run that cannot be started fails alone; the others go on.
        ::close(lock_fd);
        record_failure(s, o.out_dir, e.what());
        finish(RunOutcome{s.id, analysis::status::failed, e.what(), 0, false});
        it = pending.erase(it);
        continue;
      }
      running[pid] = {&s, std::chrono::steady_clock::now(),
                      (fs::path(o.out_dir) / "logs" / (s.id + ".log")).string(), lock_fd};
      if (!o.quiet)
        fmt::print(stderr, "        {}: started{} ({} running, {} of {} done)\n", s.id,
                   s.kind == "ed" && fs::exists(checkpoint_of(s, o.out_dir)) ? " from its checkpoint" : "",
                   running.size(), outcomes.size(), total);
      it = pending.erase(it);
    }
    if (running.empty()) {
      if (pending.empty()) break;
      continue;  // what is left waits for a failed stage: recorded at the top
    }
    int wstatus = 0;
    const pid_t done = stop_signal ? -1 : waitpid(-1, &wstatus, 0);
    if (stop_signal) {
      stop_runs(running, stop_signal, o.quiet);
      throw Interrupted(stop_signal);
    }
    if (done < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("waitpid failed");
    }
    auto rit = running.find(done);
    if (rit == running.end()) continue;
    const Running r = rit->second;
    running.erase(rit);
    ::close(r.lock_fd);
    finish(collect_run(r, wstatus, o.out_dir));
  }
  return outcomes;
}

namespace {

// Rates measured on the project's 2-vCPU machine, each beside other runs
// (docs/cluster.md, "Time limits and ranks", has the measurements).
constexpr double kEdEquilibrationRate = 0.63e6;   // collisions/s, no observers (N = 500 and 2048 alike)
constexpr double kEdAveragingRate500 = 0.35e6;    // collisions/s with the observers and g(r), N = 500
constexpr double kEdAveragingRate2048 = 0.19e6;   // the same at N = 2048 (all-pairs g(r))
constexpr double kParticleStepsPerRank = 6.3e6;   // LAMMPS chute, one rank (narrow 2e5 stage)
constexpr double kLiggghtsSlowdown = 1.5;         // docs/liggghts.md: 1.54e7 vs 1.00e7 particle-steps/s
constexpr double kSerialFraction = 0.1;           // Amdahl fit to 1.3e7 -> 2.4e7 particle-steps/s on 2 ranks
constexpr double kLongRunSeconds = 24 * 3600.0;   // a run estimated longer asks for more ranks...
constexpr int kMaxRankFactor = 4;                 // ...up to this many times the campaign's --np
constexpr double kTimeMargin = 3;                 // time limit = estimate x this
constexpr int kMinTimeLimitMinutes = 10;

double arg_number(const std::vector<std::string>& args, const std::string& flag, double fallback) {
  for (std::size_t i = 0; i + 1 < args.size(); ++i)
    if (args[i] == flag) return std::stod(args[i + 1]);
  return fallback;
}
std::string arg_word(const std::vector<std::string>& args, const std::string& flag, const std::string& fallback) {
  for (std::size_t i = 0; i + 1 < args.size(); ++i)
    if (args[i] == flag) return args[i + 1];
  return fallback;
}

// Particles of each chute geometry (base included) and the default lengths of
// `bagnold chute --preset` (cmd_chute.cpp, preset_named: keep the two together).
struct ChuteGeometry {
  double particles, t_equil, t_sample;
};
ChuteGeometry chute_geometry(const std::string& name) {
  if (name == "quick") return {1150, 80, 60};
  if (name == "narrow") return {2296, 120, 60};
  return {9300, 120, 60};  // paper, bagnold chute's default
}
constexpr double kStageEquil = 20;   // a ladder stage's default re-equilibration
constexpr double kSetupTau = 5.2;    // building the packing (inputs/README.md)
constexpr double kRampTau = 2;       // a ladder stage's k_n ramp
constexpr double kContinuationTau = 14;  // --kn-start: ramp 4 tau + 10 tau after it

double speedup(int ranks) { return ranks / (1 + kSerialFraction * (ranks - 1)); }

std::string duration_words(double seconds) {
  if (seconds < 120) return fmt::format("{:.0f} s", seconds);
  if (seconds < 7200) return fmt::format("{:.1f} min", seconds / 60);
  return fmt::format("{:.1f} h", seconds / 3600);
}

// 7.89e6, not 7.89e+06.
std::string sci(double v) {
  std::string t = fmt::format("{:.3g}", v);
  const auto e = t.find("e+");
  if (e != std::string::npos) t = t.substr(0, e) + "e" + std::to_string(std::stoi(t.substr(e + 2)));
  return t;
}

}  // namespace

RunCost estimate_run_cost(const RunSpec& spec) {
  RunCost c;
  const int np = std::max(1, spec.ranks);
  if (spec.kind == "ed") {
    const double n = arg_number(spec.args, "--n", 500);
    const double eq = arg_number(spec.args, "--equilibrate", 2e4), av = arg_number(spec.args, "--average", 2e4);
    const double x = std::clamp(std::log(n / 500) / std::log(2048.0 / 500), 0.0, 1.0);
    const double averaging = std::exp((1 - x) * std::log(kEdAveragingRate500) + x * std::log(kEdAveragingRate2048));
    c.work = n * (eq + av);
    c.single_rank_seconds = n * eq / kEdEquilibrationRate + n * av / averaging;
    c.ranks = 1;  // the ED engine is serial
    c.seconds = c.single_rank_seconds;
    c.basis = fmt::format("{} collisions (N = {:g}, {:g} + {:g} per particle; {:.2g}e6/s equilibrating, "
                          "{:.2g}e6/s averaging): ~{} on 1 rank",
                          sci(c.work), n, eq, av, kEdEquilibrationRate / 1e6, averaging / 1e6, duration_words(c.seconds));
  } else {
    const ChuteGeometry geom = chute_geometry(arg_word(spec.args, "--preset", "paper"));
    const bool stage = !spec.after.empty() || arg_word(spec.args, "--restart-in", "") != "";
    const double kn = arg_number(spec.args, "--kn", 2e5), dt_fraction = arg_number(spec.args, "--dt-fraction", 50);
    const double t_equil = arg_number(spec.args, "--t-equil", stage ? kStageEquil : geom.t_equil);
    const double t_sample = arg_number(spec.args, "--t-sample", geom.t_sample);
    const double lead = (stage ? kRampTau : kSetupTau) + (arg_number(spec.args, "--kn-start", 0) > 0 ? kContinuationTau : 0);
    const double t_c = theory::silbert_contact(kn, arg_number(spec.args, "--en", 0.9), arg_number(spec.args, "--et", 0.9)).t_c;
    const double steps = (lead + t_equil + t_sample) * dt_fraction / t_c;
    const bool liggghts = arg_word(spec.args, "--engine", "lammps") == "liggghts";
    c.work = steps * geom.particles;
    c.single_rank_seconds = c.work / kParticleStepsPerRank * (liggghts ? kLiggghtsSlowdown : 1.0);
    c.ranks = np;
    while (c.single_rank_seconds / speedup(c.ranks) > kLongRunSeconds && c.ranks < kMaxRankFactor * np)
      c.ranks = std::min(2 * c.ranks, kMaxRankFactor * np);
    c.seconds = c.single_rank_seconds / speedup(c.ranks);
    c.basis = fmt::format("{} steps ({:g} + {:g} + {:g} tau at dt = t_c/{:g}, t_c = {} tau) x {:g} particles "
                          "= {} particle-steps at {:.2g}e6/s per rank{}: ~{} on 1 rank",
                          sci(steps), lead, t_equil, t_sample, dt_fraction, sci(t_c), geom.particles, sci(c.work),
                          kParticleStepsPerRank / 1e6, liggghts ? ", LIGGGHTS 1.5x slower" : "",
                          duration_words(c.single_rank_seconds));
    if (c.ranks > 1) c.basis += fmt::format(", ~{} on {} ranks", duration_words(c.seconds), c.ranks);
  }
  c.time_limit_minutes =
      std::max(kMinTimeLimitMinutes, static_cast<int>(std::ceil(c.seconds * kTimeMargin / 60 - 1e-9)));
  return c;
}

std::string slurm_time(int minutes) {
  const int days = minutes / 1440, hours = minutes % 1440 / 60, mins = minutes % 60;
  return days ? fmt::format("{}-{:02d}:{:02d}:00", days, hours, mins) : fmt::format("{:02d}:{:02d}:00", hours, mins);
}

int emit_slurm(const Preset& preset, const std::string& dir, const std::string& results_dir) {
  const fs::path jobs(dir);
  fs::create_directories(jobs / "runs");
  const std::string exe = self_exe();
  const std::string results = fs::absolute(results_dir).string();
  const std::string preset_copy = (fs::absolute(jobs) / "preset.toml").string();
  // Slurm opens each job's --output file before the job starts: the folder must exist.
  fs::create_directories(fs::path(results) / "logs");
  fs::copy_file(preset.path, preset_copy, fs::copy_options::overwrite_existing);
  auto quote = [](const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
  };
  std::string runs_txt = "# id\tkind\tranks\ttime limit\testimated seconds (docs/cluster.md)\n", submit =
      "#!/usr/bin/env bash\n# Submit every run of campaign '" + preset.name +
      "' to Slurm; the merge step waits for all of them.\n"
      "set -euo pipefail\ncd \"$(dirname \"$0\")\"\nall=()\n";
  int count = 0;
  std::map<std::string, std::string> job_var;  // run id -> the submit script's variable with its job id
  for (const auto& s : preset.runs) {
    const std::string script = "runs/" + s.id + ".sh";
    const RunCost cost = estimate_run_cost(s);
    const int ranks = cost.ranks;
    std::string body = "#!/usr/bin/env bash\n";
    body += "#SBATCH --job-name=bagnold-" + s.id + "\n";
    body += "#SBATCH --ntasks=" + std::to_string(ranks) + "\n";
    body += "#SBATCH --output=" + results + "/logs/" + s.id + ".slurm.log\n";
    body += "#SBATCH --time=" + slurm_time(cost.time_limit_minutes) + "\n";
    body += "# Run '" + s.id + "' of campaign '" + preset.name + "'. `bagnold campaign --run` skips it when\n";
    body += "# its result is already complete and records a failure with its reason.\n";
    body += "# Cost model (docs/cluster.md): " + cost.basis + ";\n# time limit = 3 x the estimate.\n";
    if (s.kind == "chute")
      body += "# MPI launcher: $BAGNOLD_MPIRUN if the submitting shell sets it (e.g. 'srun --mpi=pmix -n {np}'),\n"
              "# else mpirun, which starts the ranks through Slurm inside this allocation.\n";
    body += "set -euo pipefail\nmkdir -p " + quote(results + "/logs") + "\n";
    body += "exec " + quote(exe) + " campaign --preset " + quote(preset_copy) + " --out " + quote(results) +
            " --np " + std::to_string(ranks) + " --run " + quote(s.id) + "\n";
    analysis::write_file_atomically((jobs / script).string(), body);
    fs::permissions(jobs / script, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                    fs::perm_options::add);
    const std::string var = "j_" + std::to_string(count);
    job_var[s.id] = var;
    // A ladder stage waits for the stage below it and is cancelled if that one fails.
    const std::string dep = s.after.empty() || !job_var.count(s.after)
                                ? ""
                                : "--dependency=afterok:$" + job_var[s.after] + " --kill-on-invalid-dep=yes ";
    submit += var + "=$(sbatch --parsable " + dep + script + ")\nall+=($" + var + ")\n";
    runs_txt += fmt::format("{}\t{}\t{}\t{}\t{:.0f}\n", s.id, s.kind, ranks, slurm_time(cost.time_limit_minutes),
                            cost.seconds);
    ++count;
  }
  submit += "deps=$(IFS=:; echo \"${all[*]}\")\n";
  submit += "sbatch --dependency=afterany:$deps merge.sh\n";
  submit += "echo \"submitted " + std::to_string(count) + " runs and the merge step\"\n";
  const std::string merge = "#!/usr/bin/env bash\n#SBATCH --job-name=bagnold-merge-" + preset.name +
                            "\n#SBATCH --ntasks=1\n#SBATCH --time=00:30:00\n#SBATCH --output=" + results +
                            "/logs/merge.slurm.log\n# Rebuild tables, figures and report.md from every result file.\n"
                            "set -euo pipefail\nexec " + quote(exe) + " report " + quote(results) + "\n";
  analysis::write_file_atomically((jobs / "submit.sh").string(), submit);
  analysis::write_file_atomically((jobs / "merge.sh").string(), merge);
  analysis::write_file_atomically((jobs / "runs.txt").string(), runs_txt);
  for (const char* f : {"submit.sh", "merge.sh"})
    fs::permissions(jobs / f, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                    fs::perm_options::add);
  return count;
}

}  // namespace bagnold::apps
