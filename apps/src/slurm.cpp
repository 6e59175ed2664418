// The cluster path: what a run costs (from rates measured here) and the Slurm
// job scripts that run a campaign's runs, one job each, and then its merge.
#include "slurm.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include <fmt/core.h>

#include "bagnold/analysis/report.hpp"
#include "bagnold/theory/contact.hpp"
#include "process.hpp"

namespace bagnold::apps {

namespace fs = std::filesystem;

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

// 7.89e6, not 7.89e+06.
std::string sci(double v) {
  std::string t = fmt::format("{:.3g}", v);
  const auto e = t.find("e+");
  if (e != std::string::npos) t = t.substr(0, e) + "e" + std::to_string(std::stoi(t.substr(e + 2)));
  return t;
}

}  // namespace

namespace {
// What every chute's cost starts from: its geometry, whether it continues a
// state, and its lengths (the preset's unless given).
struct ChuteLengths {
  ChuteGeometry geom;
  bool stage;
  double t_equil, t_sample;
};
ChuteLengths chute_lengths(const RunSpec& spec) {
  ChuteLengths l{chute_geometry(arg_word(spec.args, "--preset", "paper")), false, 0, 0};
  l.stage = !spec.after.empty() || arg_word(spec.args, "--restart-in", "") != "";
  l.t_equil = arg_number(spec.args, "--t-equil", l.stage ? kStageEquil : l.geom.t_equil);
  l.t_sample = arg_number(spec.args, "--t-sample", l.geom.t_sample);
  return l;
}
}  // namespace

std::string duration_words(double seconds) {
  if (seconds < 120) return fmt::format("{:.0f} s", seconds);
  if (seconds < 7200) return fmt::format("{:.1f} min", seconds / 60);
  return fmt::format("{:.1f} h", seconds / 3600);
}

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
    c.seconds = c.seconds_on_np = c.single_rank_seconds;
    c.basis = fmt::format("{} collisions (N = {:g}, {:g} + {:g} per particle; {:.2g}e6/s equilibrating, "
                          "{:.2g}e6/s averaging): ~{} on 1 rank",
                          sci(c.work), n, eq, av, kEdEquilibrationRate / 1e6, averaging / 1e6, duration_words(c.seconds));
  } else if (spec.kind == "shear") {
    // DE homogeneous shear: the deck's start (10 strain, mostly at the soft
    // stiffness: ~3 strain at the final dt), the equilibration and the
    // measurement at dt = t_c / dt_fraction, at the particle-steps per second
    // measured for N = 500 (docs/performance.md, "DE shear"): 1.8e7 at
    // t_c gammadot = 2e-4 (Z = 0.06), 3.3e6 at 5e-3 (Z = 1.5).
    const double n = arg_number(spec.args, "--n", 500);
    const double tc = arg_number(spec.args, "--tc-gd", 2e-3);
    const double strain = arg_number(spec.args, "--strain", 20) + arg_number(spec.args, "--strain-equil", 5) + 3.0;
    const double steps = strain * arg_number(spec.args, "--dt-fraction", 20) / tc;
    const double rate = tc <= 5e-4 ? 1.5e7 : 4e6;
    c.work = steps * n;
    c.single_rank_seconds = c.work / rate;
    c.ranks = 1;
    c.seconds = c.seconds_on_np = c.single_rank_seconds;
    c.basis = fmt::format("{} particle-steps (N = {:g}, t_c gammadot = {:g}, {:g} strain) at {:.2g}/s: ~{} on 1 rank",
                          sci(c.work), n, tc, strain, rate, duration_words(c.seconds));
  } else if (arg_word(spec.args, "--engine", "lammps") == "ed") {
    // The event-driven chute, serial: measured on the narrow geometry
    // (docs/ed.md, "The chute"), ~2.8e-4 CPU s per flowing sphere and tau of
    // flow at 24 deg, rising ~1.7x per degree below it as the layer densifies
    // (21 deg: ~4.6x).
    const ChuteLengths l = chute_lengths(spec);
    const ChuteGeometry& geom = l.geom;
    const bool stage = l.stage;
    const double t_equil = l.t_equil, t_sample = l.t_sample;
    const double theta = arg_number(spec.args, "--theta", 24);
    const double per = 2.8e-4 * std::pow(1.7, std::max(0.0, 24.0 - theta));
    c.work = geom.particles * (t_equil + t_sample + (stage ? 0.0 : 6.0));
    c.single_rank_seconds = c.work * per;
    c.ranks = 1;
    c.seconds = c.seconds_on_np = c.single_rank_seconds;
    c.basis = fmt::format("{:g} spheres x {:g} tau of flow at {:.2g} s per sphere and tau (event-driven, theta = {:g}): "
                          "~{} on 1 rank",
                          geom.particles, t_equil + t_sample, per, theta, duration_words(c.seconds));
  } else {
    const ChuteLengths l = chute_lengths(spec);
    const ChuteGeometry& geom = l.geom;
    const bool stage = l.stage;
    const double t_equil = l.t_equil, t_sample = l.t_sample;
    const double kn = arg_number(spec.args, "--kn", 2e5), dt_fraction = arg_number(spec.args, "--dt-fraction", 50);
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
    c.seconds_on_np = c.single_rank_seconds / speedup(np);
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
  const std::string exe = self_executable();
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
    // A ladder stage or a run from a state waits for the run it starts from, and is cancelled if that one fails.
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