// bench_ed_chute: collisions per CPU second of the event-driven chute
// (eventdriven/chute_engine.hpp) in the study's geometries: narrow (10 x 5 d,
// H = 40) and paper (20 x 10 d, H = 40), theta = 24 deg, e_n = e_t = 0.9, TC
// at the DE contact time of k_n = 2e8 (1.5717e-4 tau). Each geometry: the
// chute's own start, an untimed warm-up of W tau of flow (the loose start
// compacts in the first ~20 tau), then C collisions timed on one core from
// that state (a checkpoint in memory, so every round times the same
// trajectory). --rounds R interleaves the geometries R times and prints the
// minimum and median.
//
//   bench_ed_chute [--geometry narrow,paper] [--warmup 30] [--collisions 5e6] [--rounds 3]
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "bagnold/ed/binary_io.hpp"
#include "cpu_seconds.hpp"
#include "bagnold/ed/chute_engine.hpp"
#include "bagnold/ed/chute_start.hpp"

namespace ed = bagnold::ed;

namespace {

using bagnold::bench::cpu_seconds;

ed::ChuteGeometry geometry_named(const std::string& name) {
  if (name == "narrow") return {10, 5, 40};
  if (name == "paper") return {20, 10, 40};
  throw CLI::ValidationError("--geometry", name + " is not narrow or paper");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"collisions per CPU second of the ED chute"};
  std::vector<std::string> names = {"narrow", "paper"};
  double warmup = 30, collisions = 5e6;
  int rounds = 3;
  app.add_option("--geometry", names, "narrow and/or paper")->delimiter(',')->check(CLI::IsMember({"narrow", "paper"}));
  app.add_option("--warmup", warmup, "untimed flow before the timing, tau")->check(CLI::Range(0.0, 1e4))->capture_default_str();
  app.add_option("--collisions", collisions, "collisions timed per measurement")->check(CLI::Range(1e3, 1e12))->capture_default_str();
  app.add_option("--rounds", rounds, "interleaved rounds")->check(CLI::Range(1, 1000))->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  std::map<std::string, std::string> state;
  std::map<std::string, std::size_t> flowing;
  for (const auto& name : names) {
    ed::ChuteStartConfig sc;
    sc.geometry = geometry_named(name);
    sc.theta = 24;
    const ed::ChuteStart start = ed::chute_start(sc);
    ed::ChuteConfig c;
    c.theta = 24;
    c.restitution = {0.9, 0.9};
    c.tc = 1.5717e-4;
    c.box = {sc.geometry.Lx, start.height, sc.geometry.Lz};
    ed::ChuteEngine e(c, start.spheres);
    e.run(~std::uint64_t(0), warmup);
    ed::BinaryWriter w;
    e.save(w);
    state[name] = w.bytes();
    flowing[name] = e.flowing();
  }
  std::printf("%-8s %6s %6s %14s %14s\n", "geometry", "N", "round", "coll/CPU s", "ns/collision");
  std::map<std::string, std::vector<double>> rates;
  for (int r = 0; r < rounds; ++r)
    for (const auto& name : names) {
      ed::BinaryReader in(state[name]);
      auto e = ed::ChuteEngine::load(in);
      const auto target = e->collisions() + static_cast<std::uint64_t>(collisions);
      const double t0 = cpu_seconds();
      e->run(target);
      const double dt = cpu_seconds() - t0;
      const double rate = collisions / dt;
      rates[name].push_back(rate);
      std::printf("%-8s %6zu %6d %14.4g %14.1f\n", name.c_str(), flowing[name], r + 1, rate, 1e9 / rate);
    }
  for (const auto& name : names) {
    auto v = rates[name];
    std::sort(v.begin(), v.end());
    std::printf("%-8s N = %zu: max %.4g, median %.4g collisions per CPU second\n", name.c_str(), flowing[name],
                v.back(), v[v.size() / 2]);
  }
  return 0;
}
