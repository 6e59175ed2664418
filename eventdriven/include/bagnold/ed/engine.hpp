#pragma once
// The event-driven engine for identical rough inelastic hard spheres in a
// periodic box, optionally sheared with Lees–Edwards boundaries in y.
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
#include "bagnold/ed/cell_grid.hpp"
#include "bagnold/ed/collision_rule.hpp"
#include "bagnold/ed/event_queue.hpp"
#include "bagnold/ed/lees_edwards.hpp"
#include "bagnold/ed/observer.hpp"
#include "bagnold/ed/vec3.hpp"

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
// Checks 0 < e_n <= 1 and -1 <= e_t <= 1 (the same way).
void check_restitution(double en, double et);

struct ParticleState {
  Vec3 r, v, w;
};

struct ValidationReport {
  std::vector<std::string> problems;
  std::size_t overlaps = 0;
  double max_overlap = 0.0;  // max (d - r_ij) over overlapping pairs
  bool ok() const { return problems.empty(); }
  std::string describe() const;
};

enum class EventKind : std::uint8_t { none, collision, cell_crossing };

class Engine {
 public:
  Engine(const EngineConfig& config, const std::vector<ParticleState>& particles);
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  // Observers are not owned and must outlive the run.
  void add_observer(CollisionObserver* o) { observers_.push_back(o); }

  // Processes events until `collisions()` reaches max_collisions, the next
  // event lies beyond t_stop, or the run collapsed. Returns false on collapse.
  bool run(std::uint64_t max_collisions, double t_stop = kNever);

  // Current state, computed without modifying the lazy store.
  std::size_t size() const { return grid_.spheres(); }
  double time() const { return now_; }
  Vec3 position(std::size_t i) const;  // at time(), inside (or on the edge of) its cell
  Vec3 velocity(std::size_t i) const { return grid_.of(i).v; }
  Vec3 spin(std::size_t i) const { return c_[i].w; }
  Vec3 peculiar_velocity(std::size_t i) const;  // v - u(y)
  // r_i - r_j at time(), with the Lees–Edwards minimum image.
  Vec3 separation(std::size_t i, std::size_t j) const;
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

  std::uint64_t collisions() const { return collisions_; }
  std::uint64_t events() const { return events_; }
  std::uint64_t stale_events() const { return stale_; }
  std::uint64_t cell_crossings() const { return crossings_; }
  // Total x momentum given to the particles by Lees–Edwards crossings (the
  // wall's momentum flux); collisions conserve momentum exactly.
  double boundary_momentum_x() const { return boundary_px_; }
  std::uint64_t overlaps_at_contact() const { return overlaps_; }
  double max_overlap_at_contact() const { return max_overlap_; }
  bool collapsed() const { return collapsed_; }
  const std::string& collapse_reason() const { return collapse_reason_; }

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
  // The hot record of a sphere, stored in its cell (cell_grid.hpp).
  using Particle = SphereRecord;
  // The checkpoint layout of a particle (format version 1; independent of Particle).
  struct StoredParticle {
    Vec3 r, v;
    double t;
  };
  // A sphere's pending event; its time is the queue's (one copy).
  struct Pending {
    std::uint32_t partner = 0;
    std::uint32_t partner_count = 0;
    EventKind kind = EventKind::none;
    std::int8_t face = 0;  // cell crossing: 2*axis + (positive ? 1 : 0)
  };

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
    q.r += q.v * (now_ - q.t);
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
  std::vector<CollisionObserver*> observers_;

  double now_ = 0.0;
  std::int64_t phase_count_ = 0;  // cell widths the LE offset has moved
  std::uint64_t collisions_ = 0, events_ = 0, stale_ = 0, crossings_ = 0, overlaps_ = 0;
  double max_overlap_ = 0.0, boundary_px_ = 0.0;
  bool collapsed_ = false;
  bool wide_ = false;  // set_wide_vectors
  std::string collapse_reason_;
  // The boundaries of config_'s box; last, so the hot members keep their
  // places in the object (docs/performance.md, "Restructuring: predict in steps").
  LeesEdwards le_;
};

}  // namespace bagnold::ed
