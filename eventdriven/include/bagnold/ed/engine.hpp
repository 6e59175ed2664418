#pragma once
// The event-driven engine for identical rough inelastic hard spheres in a
// periodic box, optionally sheared with Lees–Edwards boundaries in y: the
// Model of core::EventEngine (core/event_engine.hpp: the event loop and the
// state accessors) for the Lees–Edwards boundary (boundary/lees_edwards.hpp)
// with straight flights (dynamics/straight_flight.hpp).
//
// Units: d = 1, m = 1, I = 1/10. Axes: x flow, y gradient, z vorticity. The
// streaming velocity is u_x(y) = gammadot (y - L_y/2); the image of the box
// above is displaced by delta(t) = gammadot L_y t (mod L_x) in x and moves
// gammadot L_y faster.
//
// Data structures (docs/ed.md has the reasons):
// - lazy particles: each stores (r, v) at its own time t_i and is advanced
//   only when it takes part in an event;
// - one pending event per particle (collision partner + the partner's
//   collision count when predicted, or a cell crossing); a stale event is
//   detected by that count and triggers a re-prediction;
// - a tournament tree over the particles' event times (+1 global slot for the
//   Lees–Edwards cell-phase change);
// - cells of side >= d that hold the spheres' hot records themselves (in
//   planes: the k-th member of every cell side by side; members newest
//   first, the order a head-inserted linked list would have;
//   cell_grid.hpp says why); across
//   the sheared boundary four cells in x are neighbours, valid until the
//   offset has moved by one cell width, which is the global "phase" event.
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "bagnold/ed/binary_io.hpp"
#include "bagnold/ed/boundary/lees_edwards.hpp"
#include "bagnold/ed/core/cell_grid.hpp"
#include "bagnold/ed/core/event_engine.hpp"
#include "bagnold/ed/core/event_queue.hpp"
#include "bagnold/ed/core/validation.hpp"
#include "bagnold/ed/core/vec3.hpp"
#include "bagnold/ed/dynamics/straight_flight.hpp"
#include "bagnold/ed/interactions/collision_rule.hpp"
#include "bagnold/ed/measurements/observer.hpp"

namespace bagnold::ed {

struct EngineConfig {
  double shear = 0.0;          // gammadot >= 0; 0 = plain periodic box
  Restitution restitution;     // e_n, e_t
  double tc = 0.0;             // TC model duration (0 = off)
  Vec3 box{0, 0, 0};           // L_x, L_y, L_z
  QueueKind queue = QueueKind::tournament_tree;
  // Inelastic collapse: a particle with this many consecutive collisions less
  // than collapse_interval apart ends the run (status "collapsed").
  double collapse_interval = 1e-9;
  std::uint32_t collapse_count = 1000;
};

// Checks the parameters; throws InvalidInput naming the bad value and range.
void check_config(const EngineConfig& c, std::size_t n);

struct ParticleState {
  Vec3 r, v, w;
};

class Engine final : public core::EventEngine<Engine> {
 public:
  using Flight = StraightFlight;
  Engine(const EngineConfig& config, const std::vector<ParticleState>& particles);
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  // The loop (run) and the state (size, time, position: inside or on the
  // edge of its cell, velocity, spin, separation: the Lees–Edwards minimum
  // image, the event counts, collapse) are core::EventEngine's.
  Vec3 peculiar_velocity(std::size_t i) const;  // v - u(y)
  // For many pairs at once (g(r)): all positions at time(), and the
  // Lees–Edwards minimum image of pos_i - pos_j given lees_edwards_offset();
  // minimum_image(positions()[i] - positions()[j], lees_edwards_offset())
  // is bitwise equal to separation(i, j).
  std::vector<Vec3> positions() const;
  Vec3 minimum_image(Vec3 dr, double offset) const;

  const EngineConfig& config() const { return config_; }
  const Vec3& box() const { return config_.box; }
  double volume() const { return config_.box.x * config_.box.y * config_.box.z; }
  double lees_edwards_offset() const;

  // Total x momentum given to the particles by Lees–Edwards crossings (the
  // wall's momentum flux); collisions conserve momentum exactly.
  double boundary_momentum_x() const { return boundary_px_; }

  // Invariants: finite state, particles in their cells, cell lists consistent,
  // queue consistent with the stored events, no overlaps (r_ij < d - tol) and,
  // if check_predictions, no pair that would collide before both of its
  // particles' pending events (the invariant that makes lazy invalidation
  // correct).
  ValidationReport validate_state(double overlap_tol = 1e-9, bool check_predictions = true) const;

  void save(BinaryWriter& w) const;
  static std::unique_ptr<Engine> load(BinaryReader& r);

  // Candidates screened four at a time (AVX2) where the CPU has it, else two
  // (SSE2): the same numbers either way (tests/ed compares the two). On by
  // default; off forces the narrow vectors.
  void set_wide_vectors(bool on);
  bool wide_vectors() const { return wide_; }
  // Room for `members` spheres in every cell. The grid grows by itself when
  // a cell fills; growing it beforehand selects the wider candidate gather
  // (cells of up to 4, up to 8, or more members) with the same trajectory
  // (tests/ed compares them). Members per cell: 1 to 255.
  void reserve_cell_capacity(std::size_t members) { grid_.reserve(members); }
  std::size_t cell_capacity() const { return grid_.capacity(); }

 private:
  friend class core::EventEngine<Engine>;
  // What the loop asks of its Model (core/event_engine.hpp).
  using Config = EngineConfig;
  static constexpr const char* kSphere = "particle";
  static constexpr const char* kNoEventReason = "no further event (all particles at rest?)";
  static constexpr bool kGlobalEvents = true;  // the Lees–Edwards cell phase, slot size()
  static constexpr bool kWallEvents = false;
  std::size_t sphere_count() const { return grid_.spheres(); }
  std::size_t next_slot() const { return tree_ ? tree_->top_inline() : queue_->top(); }
  double slot_time(std::size_t slot) const { return tree_ ? tree_->time_inline(slot) : queue_->time(slot); }
  const PendingEvent& pending(std::size_t i) const { return c_[i].ev; }
  void state_at(std::size_t i, double t, Vec3& r, Vec3& v) const {
    const SphereRecord& q = grid_.of(i);
    r = Flight::position(q.r, q.v, t - q.t);
    v = Flight::velocity(q.v, t - q.t);
  }
  Vec3 spin_of(std::size_t i) const { return c_[i].w; }
  void minimum_image_now(Vec3& dr) const {
    le_.minimum_image(dr, nullptr, [&] { return std::fmod(config_.shear * config_.box.y * now_, config_.box.x); });
  }
  void process_global_event(std::size_t) { process_phase_change(); }

  // The hot record of a sphere, stored in its cell (cell_grid.hpp).
  using Particle = SphereRecord;
  // The checkpoint layout of a particle (format version 1; independent of Particle).
  struct StoredParticle {
    Vec3 r, v;
    double t;
  };
  using Pending = PendingEvent;

  Engine() = default;
  void build_cells();
  void queue_update(std::size_t slot, double t) {
    if (tree_)
      tree_->update_inline(slot, t);
    else
      queue_->update(slot, t);
  }
  void advance(std::size_t i) {
    Particle& q = grid_.of(i);
    q.r = Flight::position(q.r, q.v, now_ - q.t);
    q.t = now_;
  }
  double pair_time(std::size_t i, std::size_t j) const;  // i at now_
  template <class F>
  void for_each_neighbor(std::size_t i, F&& f) const;
  void predict(std::size_t i);
  // The steps of predict(), in order (engine.cpp says what each does).
  // Per visited cell: base = r_i - S, v_i,x - sv, and its index.
  struct Neighbourhood {
    double base_x[30], base_y[30], base_z[30], vrel_x[30];
    int cells[30];
    int ncell = 0;
    // Every visited cell inside the box (no image shift, no boundary speed):
    // each base would be r_i and each relative x velocity v_i,x, so the
    // arrays are not filled and the screen uses r_i and v_i,x.
    bool interior = false;
  };
  // predict() in two halves, so that a collision can request the second
  // sphere's cells before it screens the first's: start = the crossing
  // event and the neighbour cells (their first records requested), finish =
  // the candidates, the nearest collision and the event.
  struct Prediction {
    Pending best;
    double best_dt = kNever;
    Neighbourhood nb;
  };
  void start_prediction(std::size_t i, Prediction& p) const;
  void finish_prediction(std::size_t i, Prediction& p);
  Pending crossing_event(std::size_t i, double& best_dt) const;
  void visit_neighbour_cells(std::size_t i, Neighbourhood& nb) const;
  std::size_t gather_candidates(const Neighbourhood& nb);
  std::size_t screen_candidates(std::size_t i, const Neighbourhood& nb, std::size_t m, double bound_dt);
  template <bool Interior, int W>
  std::size_t screen(std::size_t i, const Neighbourhood& nb, std::size_t m, double bound_dt);
  std::size_t screen_wide(std::size_t i, const Neighbourhood& nb, std::size_t m, double bound_dt);  // AVX2
  std::size_t nearest_collision(std::size_t ns, double& best_dt, std::size_t none) const;
  double offset_for_cells() const;
  void schedule_phase_event();
  void process_collision(std::size_t i);
  void process_crossing(std::size_t i);
  void process_phase_change();
  void relative(std::size_t i, std::size_t j, double t, Vec3& dr, Vec3& dv) const;

  EngineConfig config_;
  // The rest of a particle's state in one aligned line: the spin and the
  // collapse counters (read in its collisions), its cell coordinates (read
  // by each of its own predictions) and its pending event (written by its
  // predictions, read when the queue pops it). One line instead of two
  // arrays: at large N each is a memory miss per access.
  struct alignas(64) Cold {
    Vec3 w;
    double last = -kNever;    // time of the last collision
    std::uint32_t rapid = 0;  // consecutive collisions closer than collapse_interval
    std::array<std::int32_t, 3> cc{0, 0, 0};
    Pending ev;
  };
  static_assert(sizeof(Cold) == 64, "one cache line per sphere");
  std::vector<Cold, HugePageAllocator<Cold>> c_;
  CellGrid grid_;
  std::unique_ptr<EventQueue> queue_;
  TournamentTreeQueue* tree_ = nullptr;  // queue_ when it is the tree (direct, inlined calls)
  // Scratch of predict() (not state): the gathered candidates' slots and the
  // survivors of the branch-free first test.
  static constexpr std::size_t kPrefetchAbove = 16384;  // particles (data beyond L2)
  std::vector<std::uint32_t> cand_, surv_j_;
  std::vector<std::uint8_t> cand_cell_;
  std::vector<double> surv_bb_, surv_c_, surv_v2_;

  std::int64_t phase_count_ = 0;  // cell widths the LE offset has moved
  double boundary_px_ = 0.0;
  bool wide_ = false;  // set_wide_vectors
  // The boundaries of config_'s box; last, so the hot members keep their
  // places in the object (docs/performance.md, "Restructuring: predict in steps").
  LeesEdwards le_;
};

}  // namespace bagnold::ed
