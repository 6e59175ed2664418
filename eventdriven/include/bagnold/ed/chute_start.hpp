#pragma once
// The ED chute's own start, built as the DE deck builds its chute
// (inputs/lammps/chute.lmp):
//   (A) a loose random packing in 0.5 < y < 5 (phi_insert of that layer)
//       settled on a centre-reflecting floor under vertical gravity; the
//       spheres below y = base_cut are the rough base, frozen;
//   (B) the flowing layer, n = round(0.57 L_x L_z H / (pi/6)) spheres, as a
//       random packing at phi_insert in a layer of height 0.57 H / phi_insert
//       from y = base_cut + 1 (the DE deck starts it at base_cut + 0.6 and
//       pushes the overlaps apart; hard spheres start without any);
//   (C) a Bagnold-shaped velocity start u_x(h) = u_s (1 - (1 - h/H)^1.5) plus
//       a thermal part of T = 0.01, with the deck's empirical u_s.
// Hard spheres settle by collisions only, with e_n = e_t = 0.5 and the TC
// model at the contact time of the deck's set-up stiffness (2e5): the deck
// settles with a viscous drag instead.
#include <cstdint>
#include <vector>

#include "bagnold/ed/chute_engine.hpp"

namespace bagnold::ed {

struct ChuteGeometry {
  double Lx = 10, Lz = 5, H = 40;
  double base_cut = 2.0;    // base thickness
  double phi_insert = 0.4;  // volume fraction of the inserted layers
};

struct ChuteStartConfig {
  ChuteGeometry geometry;
  double theta = 24.0;
  double u_surface = -1;  // < 0: the deck's estimate 0.035 * 1.6^(theta - 24) H^1.5
  double settle_time = 6.0;  // tau of stage (A)
  double settle_tc = 4.97e-3;  // t_c(2e5)
  std::uint64_t seed = 52391;
};

struct ChuteStart {
  std::vector<ChuteSphere> spheres;  // frozen base first, then the flowing layer
  double height = 0;                 // of the cell grid (ChuteConfig::box.y)
  std::size_t base = 0, flowing = 0;
  std::uint64_t settle_collisions = 0;
  double settle_max_speed = 0;  // of the base spheres when they were frozen
};

// Throws InvalidInput naming a bad value and its range.
ChuteStart chute_start(const ChuteStartConfig& c);

// A DE state as the start of an ED chute: its overlaps removed, pair by
// pair along the line of centres (both flowing: each moves half the
// overlap; one frozen: the flowing one moves all of it) to a distance of
// 1 + margin, sweep after sweep until none is left. Periodic in x and z.
// Throws std::runtime_error when 1000 sweeps do not remove them.
struct OverlapRemoval {
  std::size_t overlapping = 0;  // pairs overlapping at the start
  double max_overlap = 0.0;     // the largest of them, d
  int sweeps = 0;
};
OverlapRemoval remove_overlaps(std::vector<ChuteSphere>& spheres, double Lx, double Lz, double margin = 1e-9);

// The deck's empirical steady surface velocity (inputs/lammps/chute.lmp).
double bagnold_surface_velocity(double theta, double H);

}  // namespace bagnold::ed
