// bench_ed: collisions per second of the ED engine (docs/performance.md).
// Two cases per N: elastic smooth spheres at phi = 0.50 without shear, and
// sheared rough inelastic spheres (e_n = e_t = 0.9, gammadot = 1) at
// phi = 0.55. Each case: random packing, an untimed warm-up of W collisions
// per particle and, under shear, until the strain gammadot t reaches S (the
// start-up transient of a large box ends in strain, not in collisions per
// particle: docs/performance.md), then max(C, 20 N) collisions timed on
// one core (20 per particle, so that every sphere takes part in a timing).
// The warm-up runs once per case and N; every timing starts from its end
// state (a checkpoint in memory), so rounds and binaries time the same
// trajectory.
//
//   bench_ed [--n 500,2048,16384,131072] [--warmup 20] [--warmup-strain 1] [--collisions 3e6]
//            [--queue tree|linear] [--case NAME] [--repeat 1] [--rounds 1]
//            [--state-dir DIR]
// --rounds R: time every N of a case once per round, R rounds interleaved
// (N = 500, 2048, ..., 500, 2048, ...), then print per N the minimum and
// median cost and its ratio to the first N: per round (same minute of the
// shared machine) and of the minima: the flatness figure (cost per collision
// at each N over that at the first), taken in one run because the machine is
// shared and noisy (docs/performance.md).
// --state-dir: keep each case's initial state (packing + velocities) in
// DIR/bench_ed_<case>_<N>.bin and reuse it (the N = 131072 packing takes
// ~1 min; A/B runs of two binaries then start from the same state).
// --repeat: timings per N and round (the flatness summary uses the first).
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <fstream>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <stdexcept>
#include <vector>

#include <CLI/CLI.hpp>

#include "bagnold/ed/binary_io.hpp"
#include "cpu_seconds.hpp"
#include "bagnold/ed/engine.hpp"
#include "bagnold/ed/initial_state.hpp"

namespace ed = bagnold::ed;

namespace {

using bagnold::bench::cpu_seconds;

struct Case {
  const char* name;
  double phi, en, et, shear;
};

constexpr std::uint64_t kStateMagic = 0x62656e63685f6564ULL;  // "bench_ed"

// The cached initial state, or an empty vector if there is none (or it is for
// another N / case: then it is rebuilt and overwritten).
std::vector<ed::ParticleState> load_state(const std::string& path, std::size_t n, double phi) {
  std::ifstream in(path, std::ios::binary);
  std::uint64_t magic = 0, size = 0;
  double stored_phi = 0;
  std::vector<ed::ParticleState> s;
  if (!in.read(reinterpret_cast<char*>(&magic), sizeof magic) || magic != kStateMagic) return s;
  if (!in.read(reinterpret_cast<char*>(&size), sizeof size) || size != n) return s;
  if (!in.read(reinterpret_cast<char*>(&stored_phi), sizeof stored_phi) || stored_phi != phi) return s;
  s.resize(n);
  if (!in.read(reinterpret_cast<char*>(s.data()), static_cast<std::streamsize>(n * sizeof(ed::ParticleState))))
    s.clear();
  return s;
}

void save_state(const std::string& path, const std::vector<ed::ParticleState>& s, double phi) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    const std::uint64_t magic = kStateMagic, size = s.size();
    out.write(reinterpret_cast<const char*>(&magic), sizeof magic);
    out.write(reinterpret_cast<const char*>(&size), sizeof size);
    out.write(reinterpret_cast<const char*>(&phi), sizeof phi);
    out.write(reinterpret_cast<const char*>(s.data()), static_cast<std::streamsize>(s.size() * sizeof(ed::ParticleState)));
    if (!out) {
      std::fprintf(stderr, "bench_ed: cannot write %s\n", tmp.c_str());
      std::exit(1);
    }
  }
  std::rename(tmp.c_str(), path.c_str());
}

struct Prepared {
  std::string warmed;  // the engine after the warm-up (Engine::save)
  double setup_s = 0, warmup_s = 0;
  double strain = 0;   // gammadot t at the end of the warm-up
};

// The initial state of a case at N (from the --state-dir cache if there is
// one), warmed up.
Prepared prepare(const Case& c, std::size_t n, ed::QueueKind queue, const std::string& state_dir, double warmup,
                 double warmup_strain) {
  const auto t_setup = std::chrono::steady_clock::now();
  const ed::Vec3 box = ed::box_for(n, c.phi);
  const std::string cache =
      state_dir.empty() ? "" : state_dir + "/bench_ed_" + c.name + "_" + std::to_string(n) + ".bin";
  Prepared p;
  auto state = cache.empty() ? std::vector<ed::ParticleState>{} : load_state(cache, n, c.phi);
  if (state.empty()) {
    ed::Random rng(12345);
    const auto pos = ed::random_packing(n, box, rng);
    state = ed::thermal_state(pos, box, 1.0, c.shear, rng);
    if (!cache.empty()) save_state(cache, state, c.phi);
  }
  ed::EngineConfig cfg;
  cfg.shear = c.shear;
  cfg.restitution = {c.en, c.et};
  cfg.box = box;
  cfg.queue = queue;
  const auto t_warm = std::chrono::steady_clock::now();
  p.setup_s = std::chrono::duration<double>(t_warm - t_setup).count();
  ed::Engine e(cfg, state);
  e.run(static_cast<std::uint64_t>(warmup * static_cast<double>(n)));
  if (c.shear > 0 && e.time() * c.shear < warmup_strain) e.run(UINT64_MAX, warmup_strain / c.shear);
  p.strain = e.time() * c.shear;
  ed::BinaryWriter w;
  e.save(w);
  p.warmed = w.bytes();
  p.warmup_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_warm).count();
  return p;
}

// One timed run from the prepared state (a fresh engine): prints its row and
// returns its ns per collision.
double time_one(const Case& c, std::size_t n, const Prepared& p, double timed) {
  ed::BinaryReader r(p.warmed);
  const auto engine = ed::Engine::load(r);
  ed::Engine& e = *engine;
  const double t0_sim = e.time();
  const std::uint64_t c0 = e.collisions(), ev0 = e.events(), st0 = e.stale_events();
  const auto target = c0 + static_cast<std::uint64_t>(std::max(timed, 20.0 * static_cast<double>(n)));
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = cpu_seconds();
  e.run(target);
  const double s = cpu_seconds() - cpu0;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double coll = static_cast<double>(e.collisions() - c0);
  std::printf("%-22s %7zu %5.2f %12.3g %10.3f %8.1f %8.3f %8.3f %8.1f %8.1f %8.3f %8.3f %8.2f %s\n", c.name, n,
              c.phi, coll / s, coll / s / 1e6, 1e9 * s / coll, static_cast<double>(e.events() - ev0) / coll,
              static_cast<double>(e.stale_events() - st0) / coll, p.setup_s, p.warmup_s, p.strain,
              (e.time() - t0_sim) * c.shear, s / wall, e.collapsed() ? "COLLAPSED" : "");
  std::fflush(stdout);
  return 1e9 * s / coll;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

// All N of a case, `rounds` times interleaved; for each N and round,
// --repeat timings. With
// more than one N and one timing per (N, round), a flatness summary.
void run_case(const Case& c, const std::vector<std::size_t>& sizes, double warmup, double warmup_strain, double timed,
              ed::QueueKind queue, int repeat, int rounds,
              const std::string& state_dir) {
  std::vector<Prepared> prepared;
  for (auto n : sizes) prepared.push_back(prepare(c, n, queue, state_dir, warmup, warmup_strain));
  std::vector<std::vector<double>> cost(sizes.size());  // [N][round]
  for (int round = 0; round < rounds; ++round)
    for (std::size_t k = 0; k < sizes.size(); ++k)
      for (int rep = 0; rep < repeat; ++rep) {
        const double ns = time_one(c, sizes[k], prepared[k], timed);
        if (rep == 0) cost[k].push_back(ns);
      }
  if (sizes.size() < 2) return;
  std::printf("# %s flatness over %d round(s): ns per collision and its ratio to N = %zu\n", c.name, rounds, sizes[0]);
  std::printf("# %7s %10s %10s %14s %14s %14s\n", "N", "min_ns", "median_ns", "ratio_of_mins", "round_ratio_med",
              "round_ratio_min-max");
  const double min0 = *std::min_element(cost[0].begin(), cost[0].end());
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    std::vector<double> per_round;
    for (int round = 0; round < rounds; ++round) per_round.push_back(cost[k][round] / cost[0][round]);
    const auto [lo, hi] = std::minmax_element(per_round.begin(), per_round.end());
    std::printf("# %7zu %10.1f %10.1f %14.3f %14.3f %7.3f-%.3f\n", sizes[k],
                *std::min_element(cost[k].begin(), cost[k].end()), median(cost[k]),
                *std::min_element(cost[k].begin(), cost[k].end()) / min0, median(per_round), *lo, *hi);
  }
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::size_t> sizes{500, 2048, 16384, 131072};
  double warmup = 20, warmup_strain = 1.0, timed = 3e6;
  std::string queue_name = "tree";
  std::string only;
  int repeat = 1, rounds = 1;
  std::string state_dir;
  CLI::App app{"bench_ed: collisions per second of the ED engine (docs/performance.md)", "bench_ed"};
  app.add_option("--n", sizes, "sizes, comma-separated (each >= 64)")
      ->delimiter(',')
      ->check(CLI::Range(std::size_t{64}, std::size_t{1} << 31))
      ->capture_default_str();
  app.add_option("--warmup", warmup, "untimed warm-up, collisions per particle")
      ->check(CLI::Range(0.0, 1e9))
      ->capture_default_str();
  app.add_option("--warmup-strain", warmup_strain,
                 "untimed warm-up under shear: also until the strain gammadot t reaches this")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  const CLI::Validator positive(
      [](std::string& text) {
        try {
          return std::stod(text) > 0 ? std::string() : "must be > 0, got " + text;
        } catch (const std::exception&) {
          return "not a number: " + text;
        }
      },
      "> 0");
  app.add_option("--collisions", timed, "collisions timed per measurement (> 0; at least 20 per particle)")
      ->check(positive)
      ->capture_default_str();
  app.add_option("--queue", queue_name, "event queue")->check(CLI::IsMember({"tree", "linear"}))->capture_default_str();
  app.add_option("--case", only, "only this case")->check(CLI::IsMember({"elastic-smooth", "sheared-rough-0.9"}));
  app.add_option("--repeat", repeat, "timings per N and round")->check(CLI::Range(1, 1000))->capture_default_str();
  app.add_option("--rounds", rounds, "interleaved rounds over the sizes")->check(CLI::Range(1, 1000))->capture_default_str();
  app.add_option("--state-dir", state_dir, "keep and reuse each case's initial state here");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);  // prints the help, or the error naming the flag and its range
    return rc == 0 ? 0 : 2;
  }
  const ed::QueueKind queue = ed::parse_queue_kind(queue_name);
  const Case cases[] = {{"elastic-smooth", 0.50, 1.0, -1.0, 0.0}, {"sheared-rough-0.9", 0.55, 0.9, 0.9, 1.0}};
  std::printf("%-22s %7s %5s %12s %10s %8s %8s %8s %8s %8s %8s %8s %8s\n", "case", "N", "phi", "coll/s", "Mcoll/s",
              "ns/coll", "ev/coll", "stale/c", "setup_s", "warm_s", "strain0", "strain", "cpu/wall");
  for (const auto& c : cases) {
    if (!only.empty() && only != c.name) continue;
    run_case(c, sizes, warmup, warmup_strain, timed, queue, repeat, rounds, state_dir);
  }
  return 0;
}
