#pragma once
// The event-driven chute: identical rough inelastic hard spheres in free
// flight under gravity tilted by theta (gravity.hpp), periodic in x and z,
// above a base of frozen spheres (frozen_base.hpp), with a free surface; the
// k_n -> infinity limit of the DE chute (shared/SPEC.md, "ED chute").
//
// Units d = m = g = 1 (time in tau = sqrt(d/g), as the DE chute). Axes: x
// flow, y normal to the base, z span. y is not periodic: the cells' bottom
// row reaches down and their top row up without bound, and a centre-
// reflecting floor at y = floor (the DE deck's wall/reflect while it builds
// its base) keeps a sphere that falls through the base in the box.
//
// The Model of core::EventEngine (core/event_engine.hpp: the event loop and
// the state accessors, shared with the sheared box of engine.hpp) for the
// chute's boundary (boundary/chute_walls.hpp, boundary/frozen_base.hpp) with
// parabolic flights (dynamics/gravity.hpp): lazy spheres, one pending event
// per sphere (a stale one is known by its partner's collision count), a
// tournament tree over the event times, cells of side >= d. Frozen spheres
// live in the cells beside the flowing ones and have no events; the floor
// is the engine's wall event.
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "bagnold/ed/binary_io.hpp"
#include "bagnold/ed/boundary/chute_walls.hpp"
#include "bagnold/ed/core/event_engine.hpp"
#include "bagnold/ed/core/event_queue.hpp"
#include "bagnold/ed/core/validation.hpp"
#include "bagnold/ed/core/vec3.hpp"
#include "bagnold/ed/dynamics/gravity.hpp"
#include "bagnold/ed/interactions/collision_rule.hpp"
#include "bagnold/ed/measurements/observer.hpp"

namespace bagnold::ed {

struct ChuteConfig {
  double theta = 24.0;       // incline angle, degrees, 0 <= theta < 90
  double g = 1.0;            // |gravity|
  Restitution restitution{0.9, 0.9};
  double tc = 0.0;           // TC model duration (0 = off)
  Vec3 box{10, 60, 5};       // L_x, height of the cell grid, L_z
  bool floor = true;         // centre-reflecting floor at y = floor_y
  double floor_y = 0.0;
  double collapse_interval = 1e-9;
  std::uint32_t collapse_count = 1000;
};

// Throws InvalidInput naming the bad value and range.
void check_chute_config(const ChuteConfig& c);

struct ChuteSphere {
  Vec3 r, v, w;
  bool frozen = false;
};

class ChuteEngine final : public core::EventEngine<ChuteEngine> {
 public:
  ChuteEngine(const ChuteConfig& config, const std::vector<ChuteSphere>& spheres);
  ChuteEngine(const ChuteEngine&) = delete;
  ChuteEngine& operator=(const ChuteEngine&) = delete;

  // The loop (run) and the state (size, time, position: x and z in [0, L),
  // velocity, spin, separation: the minimum image in x and z, the event
  // counts, collapse) are core::EventEngine's.
  std::size_t flowing() const { return flowing_; }
  bool frozen(std::size_t i) const { return hot_[i].frozen != 0; }
  const ChuteConfig& config() const { return config_; }
  const Gravity& gravity() const { return gravity_; }
  // Kinetic (translational + rotational) plus potential energy of the flowing spheres.
  double energy() const;

  std::uint64_t base_collisions() const { return base_collisions_; }
  std::uint64_t floor_events() const { return floor_events_; }
  std::uint64_t tc_collisions() const { return tc_collisions_; }

  // Finite state, spheres in their cells, cell lists consistent, no event in
  // the past, no overlap beyond overlap_tol and, if check_predictions, no pair
  // (flowing-flowing or flowing-frozen) that meets before both of its pending
  // events (O(N^2): for tests).
  ValidationReport validate_state(double overlap_tol = 1e-9, bool check_predictions = true) const;

  void save(BinaryWriter& w) const;
  static std::unique_ptr<ChuteEngine> load(BinaryReader& r);

 private:
  friend class core::EventEngine<ChuteEngine>;
  // What the loop asks of its Model (core/event_engine.hpp).
  using Config = ChuteConfig;
  using Pending = PendingEvent;
  static constexpr const char* kSphere = "sphere";
  static constexpr const char* kNoEventReason = "no further event";
  static constexpr bool kGlobalEvents = false;
  static constexpr bool kWallEvents = true;  // the floor
  std::size_t sphere_count() const { return hot_.size(); }
  std::size_t next_slot() const { return queue_.top_inline(); }
  double slot_time(std::size_t slot) const { return queue_.time_inline(slot); }
  const PendingEvent& pending(std::size_t i) const { return ev_[i]; }
  Vec3 spin_of(std::size_t i) const { return w_[i]; }
  void minimum_image_now(Vec3& dr) const { walls_.minimum_image(dr); }
  void process_wall(std::size_t i) { process_floor(i); }

  ChuteEngine() = default;
  void set_geometry();  // gravity_ and walls_ from config_
  void build_grid();
  int cell_index(int cx, int cy, int cz) const { return (cy * n_[2] + cz) * n_[0] + cx; }
  int coordinate(int axis, double x) const;
  void cell_insert(std::size_t i);
  void cell_remove(std::size_t i);
  void advance(std::size_t i);
  void predict(std::size_t i);
  void process_collision(std::size_t i);
  void process_crossing(std::size_t i);
  void process_floor(std::size_t i);
  // Position and velocity of j at time t (frozen: where it is).
  void state_at(std::size_t j, double t, Vec3& r, Vec3& v) const {
    const Hot& h = hot_[j];
    if (h.frozen) {
      r = h.r;
      v = Vec3{};
      return;
    }
    const double dt = t - h.t;
    r = gravity_.position(h.r, h.v, dt);
    v = gravity_.velocity(h.v, dt);
  }
  // The time of j's previous collision as the TC model sees it (a frozen
  // sphere has none).
  double last_collision(std::size_t j) const { return hot_[j].frozen ? -kNever : last_[j]; }
  void after_collision(std::size_t k) { count_collision(k, last_[k], rapid_[k], hot_[k].count); }

  ChuteConfig config_;
  Gravity gravity_;
  ChuteWalls walls_;
  std::size_t flowing_ = 0;
  // What a prediction reads of every candidate, in one cache line: the lazy
  // state (r, v at the sphere's own time t), its collision count (the stale
  // test) and whether it is frozen.
  struct alignas(64) Hot {
    Vec3 r;
    double t = 0.0;
    Vec3 v;
    std::uint32_t count = 0;
    std::uint8_t frozen = 0;
  };
  // Per sphere: the hot line, spin, collapse counters, cell coordinates and
  // pending event.
  std::vector<Hot> hot_;
  std::vector<Vec3> w_;
  std::vector<double> last_;
  std::vector<std::uint32_t> rapid_;
  std::vector<std::array<std::int32_t, 3>> cc_;
  std::vector<Pending> ev_;
  std::vector<std::array<std::int64_t, 2>> image_;  // periodic images crossed in x and z (energy(): unwrapped x)
  // Cells: members of each cell (order fixed by the insert/remove sequence,
  // kept in checkpoints), and each sphere's place in its cell's list.
  int n_[3] = {1, 1, 1};
  double width_[3] = {1, 1, 1};
  std::vector<std::vector<std::uint32_t>> cells_;
  std::vector<std::uint32_t> place_;
  TournamentTreeQueue queue_;
  std::uint64_t base_collisions_ = 0, floor_events_ = 0, tc_collisions_ = 0;
};

}  // namespace bagnold::ed
