#include "bagnold/ed/chute_start.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "bagnold/ed/error.hpp"
#include "bagnold/ed/boundary/frozen_base.hpp"
#include "bagnold/ed/initial_state.hpp"
#include "bagnold/schema/format.hpp"

namespace bagnold::ed {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kBaseGenerationTop = 5.0;  // the deck's hbgen
constexpr double kBaseGenerationBottom = 0.5;
}  // namespace

double bagnold_surface_velocity(double theta, double H) {
  return 0.035 * std::exp(0.47 * (theta - 24.0)) * std::pow(H, 1.5);
}

ChuteStart chute_start(const ChuteStartConfig& c) {
  const ChuteGeometry& g = c.geometry;
  using schema::format_number;
  if (!(g.Lx >= 3 && g.Lx <= 1e4 && g.Lz >= 3 && g.Lz <= 1e4))
    throw InvalidInput("chute L_x = " + format_number(g.Lx) + ", L_z = " + format_number(g.Lz) +
                       ": the valid range is 3 <= L <= 1e4 d");
  if (!(g.H >= 2 && g.H <= 1e4)) throw InvalidInput("chute H = " + format_number(g.H) + " is outside 2 <= H <= 1e4 d");
  if (!(c.settle_time > 0 && c.settle_time <= 1e3))
    throw InvalidInput("settle time = " + format_number(c.settle_time) + " is outside 0 < t <= 1e3 tau");
  Random rng(c.seed);
  ChuteStart out;
  // (A) the base.
  const auto nbase = static_cast<std::size_t>(
      std::llround(g.phi_insert * g.Lx * g.Lz * kBaseGenerationTop / (kPi / 6.0)));
  const Vec3 gen_box{g.Lx, kBaseGenerationTop - kBaseGenerationBottom, g.Lz};
  std::vector<Vec3> loose = random_packing(nbase, gen_box, rng);
  std::vector<ChuteSphere> settling;
  for (auto r : loose) {
    r.y += kBaseGenerationBottom;
    settling.push_back({r, {}, {}, false});
  }
  ChuteConfig sc;
  sc.theta = 0.0;
  sc.restitution = {0.5, 0.5};
  sc.tc = c.settle_tc;
  sc.box = {g.Lx, kBaseGenerationTop + 2.0, g.Lz};
  ChuteEngine settle(sc, settling);
  settle.run(~std::uint64_t(0), c.settle_time);
  out.settle_collisions = settle.collisions();
  std::vector<Vec3> settled;
  for (std::size_t i = 0; i < settle.size(); ++i) settled.push_back(settle.position(i));
  for (std::size_t i = 0; i < settle.size(); ++i)
    if (settle.position(i).y < g.base_cut)
      out.settle_max_speed = std::max(out.settle_max_speed, norm(settle.velocity(i)));
  for (const auto& r : cut_base(settled, g.base_cut)) out.spheres.push_back({r, {}, {}, true});
  out.base = out.spheres.size();
  // (B) the flowing layer.
  const auto nflow = static_cast<std::size_t>(std::llround(0.57 * g.Lx * g.Lz * g.H / (kPi / 6.0)));
  const double h_insert = g.H * 0.57 / g.phi_insert;
  std::vector<Vec3> flow = random_packing(nflow, {g.Lx, h_insert, g.Lz}, rng);
  const double y0 = g.base_cut + 1.0;
  // (C) the Bagnold-shaped start.
  const double us = c.u_surface >= 0 ? c.u_surface : bagnold_surface_velocity(c.theta, g.H);
  const double thermal = std::sqrt(0.01);
  for (auto r : flow) {
    r.y += y0;
    const double h = std::clamp((r.y - g.base_cut) / g.H, 0.0, 1.0);
    Vec3 v{us * (1.0 - std::pow(1.0 - h, 1.5)), 0, 0};
    for (int k = 0; k < 3; ++k) v[k] += thermal * rng.normal();
    out.spheres.push_back({r, v, {}, false});
  }
  out.flowing = nflow;
  out.height = y0 + h_insert + 3.0;
  return out;
}

OverlapRemoval remove_overlaps(std::vector<ChuteSphere>& s, double Lx, double Lz, double margin) {
  OverlapRemoval out;
  const std::size_t n = s.size();
  auto image = [&](Vec3 d) {
    d.x -= Lx * std::round(d.x / Lx);
    d.z -= Lz * std::round(d.z / Lz);
    return d;
  };
  // Pairs within reach of each other (overlaps are a small fraction of d).
  std::vector<std::pair<std::uint32_t, std::uint32_t>> near;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      if (s[i].frozen && s[j].frozen) continue;
      const double r = norm(image(s[i].r - s[j].r));
      if (r < 1.5) near.emplace_back(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j));
      if (r < 1.0) {
        ++out.overlapping;
        out.max_overlap = std::max(out.max_overlap, 1.0 - r);
      }
    }
  for (; out.sweeps < 1000; ++out.sweeps) {
    bool any = false;
    for (const auto& [i, j] : near) {
      const Vec3 d = image(s[i].r - s[j].r);
      const double r = norm(d);
      if (r >= 1.0) continue;
      any = true;
      if (r == 0.0) throw std::runtime_error("remove_overlaps: spheres " + std::to_string(i) + " and " +
                                             std::to_string(j) + " are at the same place");
      const Vec3 push = d * ((1.0 + margin - r) / r);
      if (s[i].frozen) {
        s[j].r -= push;
      } else if (s[j].frozen) {
        s[i].r += push;
      } else {
        s[i].r += 0.5 * push;
        s[j].r -= 0.5 * push;
      }
    }
    if (!any) return out;
  }
  throw std::runtime_error("remove_overlaps: overlaps left after 1000 sweeps (" + std::to_string(out.overlapping) +
                           " pairs overlapped, the largest by " + schema::format_number(out.max_overlap) + " d)");
}

}  // namespace bagnold::ed
