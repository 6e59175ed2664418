#include "bagnold/ed/engine.hpp"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "bagnold/ed/error.hpp"
#include "bagnold/ed/interactions/tc_model.hpp"
#include "bagnold/ed/core/select.hpp"
#include "bagnold/schema/format.hpp"

namespace bagnold::ed {
Engine::Engine(const EngineConfig& config, const std::vector<ParticleState>& particles)
    : config_(config), le_{config.box, config.shear} {
  check_config(config_, particles.size());
  set_wide_vectors(true);
  const std::size_t n = particles.size();
  c_.resize(n);
  grid_.build(config_.box, n);
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 r = particles[i].r;
    for (int k = 0; k < 3; ++k) {
      r[k] -= config_.box[k] * std::floor(r[k] / config_.box[k]);
      if (r[k] >= config_.box[k]) r[k] -= config_.box[k];
      c_[i].cc[k] = grid_.coordinate(k, r[k]);
    }
    c_[i].w = particles[i].w;
    Particle rec;
    rec.r = r;
    rec.v = particles[i].v;
    rec.id = static_cast<std::uint32_t>(i);
    grid_.insert(rec, grid_.index(c_[i].cc[0], c_[i].cc[1], c_[i].cc[2]));
  }
  queue_ = make_event_queue(config_.queue);
  tree_ = dynamic_cast<TournamentTreeQueue*>(queue_.get());
  queue_->reset(n + 1);
  for (std::size_t i = 0; i < n; ++i) predict(i);
  schedule_phase_event();
}

double Engine::lees_edwards_offset() const { return le_.offset(now_); }

Vec3 Engine::peculiar_velocity(std::size_t i) const {
  Vec3 c = grid_.of(i).v;
  c.x -= config_.shear * (position(i).y - 0.5 * config_.box.y);
  return c;
}

void Engine::relative(std::size_t i, std::size_t j, double t, Vec3& dr, Vec3& dv) const {
  const Particle& a = grid_.of(i);
  const Particle& b = grid_.of(j);
  dr = (a.r + a.v * (t - a.t)) - (b.r + b.v * (t - b.t));
  dv = a.v - b.v;
  le_.minimum_image(dr, &dv, [&] { return std::fmod(config_.shear * config_.box.y * t, config_.box.x); });
}

std::vector<Vec3> Engine::positions() const {
  std::vector<Vec3> r(size());
  for (std::size_t i = 0; i < size(); ++i) r[i] = position(i);
  return r;
}

Vec3 Engine::minimum_image(Vec3 dr, double offset) const {
  // The same steps as relative() (one fmod for all pairs instead of one each).
  le_.minimum_image(dr, nullptr, [offset] { return offset; });
  return dr;
}

double Engine::pair_time(std::size_t i, std::size_t j) const {
  Vec3 dr, dv;
  relative(i, j, now_, dr, dv);
  const double b = dot(dr, dv);
  if (b >= 0.0) return kNever;
  const double c = norm2(dr) - 1.0;
  if (c <= 0.0) return 0.0;  // touching (round-off) and approaching
  const double v2 = norm2(dv);
  const double disc = b * b - v2 * c;
  if (disc <= 0.0) return kNever;
  return c / (-b + std::sqrt(disc));  // the stable root of v2 t^2 + 2 b t + c = 0
}

double Engine::offset_for_cells() const {
  // delta(now) unwrapped by whole periods of L_x in step with the phase count,
  // so that it always lies in the phase's cell-width window [k w, (k+1) w)
  // (a plain fmod could wrap early by round-off and misplace images by L_x).
  const double unwrapped = config_.shear * config_.box.y * now_;
  return unwrapped - static_cast<double>(phase_count_ / grid_.n(0)) * config_.box.x;
}

// predict() in its steps, each inlined into it: the engine's hot path, where
// calls would reload what the steps share from registers (docs/performance.md,
// "Restructuring: predict in steps").
//
// The next cell-face crossing of sphere i (its earliest event unless a
// collision comes first).
[[gnu::always_inline]] inline Engine::Pending Engine::crossing_event(std::size_t i, double& best_dt) const {
  const Particle& q = grid_.of(i);
  Pending best;
  // No branch on what the predictor cannot learn (the signs of v, the
  // earliest face): min/max compile to minsd/maxsd (std::min(a, b) is
  // b < a ? b : a, exactly the select it replaces), the face is a select;
  // v = 0 never crosses (and does not happen in a moving state, so that
  // test may branch).
  int face = -1;
  for (int k = 0; k < 3; ++k) {
    const double v = q.v[k];
    const int up = v > 0.0 ? 1 : 0;
    double dt = ((c_[i].cc[k] + up) * grid_.width(k) - q.r[k]) / v;
    dt = v != 0.0 ? dt : kNever;
    dt = std::max(dt, 0.0);
    const bool earlier = dt < best_dt;
    best_dt = std::min(best_dt, dt);
    face = select(earlier, 2 * k + up, face);
  }
  if (face >= 0) {
    best.kind = EventKind::cell_crossing;
    best.face = static_cast<std::int8_t>(face);
  }
  return best;
}

// The 27 cells around sphere i (30 across the sheared boundary), each with
// the explicit image shift S of its spheres (position r_j + S, velocity
// v_j + sv e_x): base = r_i - S and v_i,x - sv, so that no minimum-image
// rounding is needed per pair.
[[gnu::always_inline]] inline void Engine::visit_neighbour_cells(std::size_t i, Neighbourhood& nb) const {
  const int cx = c_[i].cc[0], cy = c_[i].cc[1], cz = c_[i].cc[2];
  const Particle* records = grid_.records();
  nb.interior = cx >= 1 && cx + 1 < grid_.n(0) && cy >= 1 && cy + 1 < grid_.n(1) && cz >= 1 && cz + 1 < grid_.n(2);
  if (nb.interior) {
    // No wrap and no image shift: the 27 cells are fixed offsets from i's
    // own, in the order of the general loops below (the screen does not
    // read the per-cell bases then).
    const int own = grid_.index(cx, cy, cz);
    const int* offset = grid_.interior_offsets();
    for (int cell = 0; cell < 27; ++cell) {
      nb.cells[cell] = own + offset[cell];
      __builtin_prefetch(records + nb.cells[cell]);
    }
    nb.ncell = 27;
    return;
  }
  const bool sheared = le_.sheared();
  const int phase = sheared ? static_cast<int>(phase_count_ % grid_.n(0)) : 0;
  const double delta = sheared ? offset_for_cells() : 0.0;
  const double boundary_speed = le_.boundary_speed();
  const Vec3& L = config_.box;
  const Vec3 ri = grid_.of(i).r, vi = grid_.of(i).v;
  nb.ncell = 0;
  for (int dy = -1; dy <= 1; ++dy) {
    const int ry = cy + dy;
    if (sheared && (ry < 0 || ry >= grid_.n(1))) {
      // A row across the sheared boundary: four cells in x, shifted by the
      // Lees–Edwards offset in whole cells (the phase) and the rest (delta).
      const int ny = ry < 0 ? ry + grid_.n(1) : ry - grid_.n(1);
      const double sy = ry < 0 ? -L.y : L.y;
      const int first_x = ry < 0 ? cx + phase - 1 : cx - phase - 2;
      const double sx0 = ry < 0 ? -delta : delta;
      const double vrelx = vi.x - (ry < 0 ? -boundary_speed : boundary_speed);
      for (int dz = -1; dz <= 1; ++dz) {
        const auto& z = grid_.wrapped(2, cz + dz);
        const int ncx = grid_.n(0);
        for (int a = 0; a < 4; ++a) {
          const int rx = first_x + a;
          // rx lies in [-ncx - 1, 2 ncx + 1): wrap without a division.
          int nx = rx;
          while (nx < 0) nx += ncx;
          while (nx >= ncx) nx -= ncx;
          const double sx = sx0 + static_cast<double>(rx - nx) * grid_.width(0);
          const int cell = nb.ncell++;
          nb.base_x[cell] = ri.x - sx;
          nb.base_y[cell] = ri.y - sy;
          nb.base_z[cell] = ri.z - z.shift;
          nb.vrel_x[cell] = vrelx;
          nb.cells[cell] = grid_.index(nx, ny, 0) + z.index_part;
          // The first member of every cell requested before any is read.
          __builtin_prefetch(records + nb.cells[cell]);
        }
      }
      continue;
    }
    // Any other row: three cells in x, each coordinate wrapped by table.
    const auto& y = grid_.wrapped(1, ry);
    for (int dz = -1; dz <= 1; ++dz) {
      const auto& z = grid_.wrapped(2, cz + dz);
      const int yz = y.index_part + z.index_part;
      for (int a = 0; a < 3; ++a) {
        const auto& x = grid_.wrapped(0, cx - 1 + a);
        const int cell = nb.ncell++;
        nb.base_x[cell] = ri.x - x.shift;
        nb.base_y[cell] = ri.y - y.shift;
        nb.base_z[cell] = ri.z - z.shift;
        nb.vrel_x[cell] = vi.x;
        nb.cells[cell] = x.index_part + yz;
        __builtin_prefetch(records + nb.cells[cell]);
      }
    }
  }
}

// The slots of the visited cells' members into one candidate array, with
// the index of their cell: a fixed-length write per cell (all K slots of a
// cell in one vector store, the count only advancing the end), so no
// data-dependent branch. K = 4 while no cell has held more than four
// spheres (the grid has four planes or fewer), 8 up to eight, and a generic
// loop beyond. Returns the number of candidates.
namespace {

template <std::size_t K>
struct SlotVector;
template <>
struct SlotVector<4> {
  typedef std::uint32_t type __attribute__((vector_size(16)));
};
template <>
struct SlotVector<8> {
  typedef std::uint32_t type __attribute__((vector_size(32)));
};

template <std::size_t K>
[[gnu::always_inline]] inline std::size_t gather_fixed(const int* cells, int ncell, bool interior, std::uint32_t plane,
                                                       const std::uint8_t* count, std::uint32_t* cand,
                                                       std::uint8_t* cand_cell) {
  using Slots = typename SlotVector<K>::type;
  Slots offset;
  for (std::size_t k = 0; k < K; ++k) offset[k] = static_cast<std::uint32_t>(k) * plane;
  std::size_t m = 0;
  for (int cell = 0; cell < ncell; ++cell) {
    const Slots members = offset + static_cast<std::uint32_t>(cells[cell]);
    std::memcpy(cand + m, &members, sizeof members);
    if (!interior) {
      const std::uint64_t tag = 0x0101010101010101ull * static_cast<std::uint64_t>(cell);
      std::memcpy(cand_cell + m, &tag, K);
    }
    m += count[cells[cell]];
  }
  return m;
}

}  // namespace

[[gnu::always_inline]] inline std::size_t Engine::gather_candidates(const Neighbourhood& nb) {
  constexpr std::size_t kFixed = 8;
  const std::size_t slots = grid_.capacity();
  const std::size_t need = 30 * std::max(slots, kFixed) + kFixed;
  if (cand_.size() < need) {
    cand_.resize(need);
    cand_cell_.resize(need);
    surv_j_.resize(need);
    surv_bb_.resize(need);
    surv_c_.resize(need);
    surv_v2_.resize(need);
  }
  std::uint32_t* cand = cand_.data();
  std::uint8_t* cand_cell = cand_cell_.data();
  const std::uint8_t* count = grid_.counts();
  const auto plane = static_cast<std::uint32_t>(grid_.cells());
  if (slots <= 4) [[likely]]
    return gather_fixed<4>(nb.cells, nb.ncell, nb.interior, plane, count, cand, cand_cell);
  if (slots <= kFixed) return gather_fixed<kFixed>(nb.cells, nb.ncell, nb.interior, plane, count, cand, cand_cell);
  std::size_t m = 0;
  for (int cell = 0; cell < nb.ncell; ++cell) {
    const auto first = static_cast<std::uint32_t>(nb.cells[cell]);
    for (std::uint32_t k = 0; k < slots; ++k) {
      cand[m + k] = first + k * plane;
      cand_cell[m + k] = static_cast<std::uint8_t>(cell);
    }
    m += count[nb.cells[cell]];
  }
  return m;
}

// Branch-free over the m candidates: b = dr.dv, c = |dr|^2 - 1; keeps the
// approaching ones that the bound dt >= c/(-2b) does not already rule out
// against bound_dt (the crossing time). Sphere i itself is among the
// candidates (its own cell, never shifted) and always drops out: i is at
// now_, so dv = 0 exactly and b = 0 is not approaching. Everything this drops, the exact test
// (with the running best, never larger) would drop too, so the result is
// that of one exact pass. Returns the number of survivors.
// W doubles in one vector register (GCC vector extensions).
template <int W>
struct DoubleVector;
template <>
struct DoubleVector<2> {
  typedef double type __attribute__((vector_size(16)));
};
template <>
struct DoubleVector<4> {
  typedef double type __attribute__((vector_size(32)));
};

template <bool Interior, int W>
[[gnu::always_inline]] inline std::size_t Engine::screen(std::size_t i, const Neighbourhood& nb, std::size_t m, double bound_dt) {
  const std::uint32_t* cand = cand_.data();
  const std::uint8_t* cand_cell = cand_cell_.data();
  // Large N: the candidates' records are scattered in memory; request them
  // all before the arithmetic so the misses overlap.
  const Particle* p = grid_.records();
  if (size() > kPrefetchAbove)
    for (std::size_t k = 0; k < m; ++k) {
      __builtin_prefetch(p + cand[k]);  // one aligned line per record
    }
  const Vec3 vi = grid_.of(i).v;
  const Vec3 ri = grid_.of(i).r;
  const double now = now_;
  // The per-cell base and x velocity; inside the box they are r_i and v_i,x
  // for every cell (the same numbers: r_i - 0 and v_i,x - 0), read once.
  const auto base_x = [&](std::uint8_t c) { return Interior ? ri.x : nb.base_x[c]; };
  const auto base_y = [&](std::uint8_t c) { return Interior ? ri.y : nb.base_y[c]; };
  const auto base_z = [&](std::uint8_t c) { return Interior ? ri.z : nb.base_z[c]; };
  const auto vrel_x = [&](std::uint8_t c) { return Interior ? vi.x : nb.vrel_x[c]; };
  std::uint32_t* surv_j = surv_j_.data();
  double* surv_bb = surv_bb_.data();
  double* surv_c = surv_c_.data();
  double* surv_v2 = surv_v2_.data();
  std::size_t ns = 0;
  // W candidates per step in the lanes of a vector of W doubles (W = 2:
  // SSE2, the x86-64 baseline; W = 4: AVX2 where the CPU has it, without
  // FMA): each lane does exactly the scalar arithmetic below, operation for
  // operation, so the result is bitwise that of the scalar loop; the
  // survivors are then stored lane by lane.
  using vec = typename DoubleVector<W>::type;
  std::size_t k = 0;
  for (; k + W <= m; k += W) {
    vec t, bvx, bvy, bvz, brx, bry, brz, sx, sy, sz, vx;
    std::uint32_t j[W];
    for (int l = 0; l < W; ++l) {
      j[l] = cand[k + l];
      const Particle& b = p[j[l]];
      const std::uint8_t cl = Interior ? 0 : cand_cell[k + l];
      t[l] = b.t;
      bvx[l] = b.v.x, bvy[l] = b.v.y, bvz[l] = b.v.z;
      brx[l] = b.r.x, bry[l] = b.r.y, brz[l] = b.r.z;
      sx[l] = base_x(cl), sy[l] = base_y(cl), sz[l] = base_z(cl), vx[l] = vrel_x(cl);
    }
    const vec tau = now - t;
    const vec dvx = vx - bvx;
    const vec dvy = vi.y - bvy;
    const vec dvz = vi.z - bvz;
    const vec drx = sx - brx - bvx * tau;
    const vec dry = sy - bry - bvy * tau;
    const vec drz = sz - brz - bvz * tau;
    const vec bb = drx * dvx + dry * dvy + drz * dvz;
    const vec c = (drx * drx + dry * dry + drz * drz) - 1.0;
    const vec v2 = dvx * dvx + dvy * dvy + dvz * dvz;
    const auto ruled_out = (bb >= 0.0) | ((c > 0.0) & (c >= (-2.0 * bb) * bound_dt));
    for (int l = 0; l < W; ++l) {
      surv_j[ns] = j[l];
      surv_bb[ns] = bb[l];
      surv_c[ns] = c[l];
      surv_v2[ns] = v2[l];
      ns += ruled_out[l] == 0 ? 1 : 0;
    }
  }
  for (; k < m; ++k) {
    const std::uint32_t j = cand[k];
    const Particle& b = p[j];
    const std::uint8_t cell = Interior ? 0 : cand_cell[k];
    const double tau = now - b.t;
    const Vec3 dv{vrel_x(cell) - b.v.x, vi.y - b.v.y, vi.z - b.v.z};
    const Vec3 dr{base_x(cell) - b.r.x - b.v.x * tau, base_y(cell) - b.r.y - b.v.y * tau,
                  base_z(cell) - b.r.z - b.v.z * tau};
    const double bb = dot(dr, dv);
    const double c = norm2(dr) - 1.0;
    surv_j[ns] = j;
    surv_bb[ns] = bb;
    surv_c[ns] = c;
    surv_v2[ns] = norm2(dv);
    const bool keep = !(bb >= 0.0) & !((c > 0.0) & (c >= -2.0 * bb * bound_dt));
    ns += keep ? 1 : 0;
  }
  return ns;
}

[[gnu::always_inline]] inline std::size_t Engine::screen_candidates(std::size_t i, const Neighbourhood& nb, std::size_t m,
                                                                   double bound_dt) {
  if (wide_)
    return screen_wide(i, nb, m, bound_dt);
  return nb.interior ? screen<true, 2>(i, nb, m, bound_dt) : screen<false, 2>(i, nb, m, bound_dt);
}

#if defined(__x86_64__) || defined(__i386__)
[[gnu::target("avx2"), gnu::noinline]] std::size_t Engine::screen_wide(std::size_t i, const Neighbourhood& nb,
                                                                      std::size_t m, double bound_dt) {
  return nb.interior ? screen<true, 4>(i, nb, m, bound_dt) : screen<false, 4>(i, nb, m, bound_dt);
}

void Engine::set_wide_vectors(bool on) { wide_ = on && __builtin_cpu_supports("avx2"); }
#else
std::size_t Engine::screen_wide(std::size_t i, const Neighbourhood& nb, std::size_t m, double bound_dt) {
  return nb.interior ? screen<true, 2>(i, nb, m, bound_dt) : screen<false, 2>(i, nb, m, bound_dt);
}

void Engine::set_wide_vectors(bool) { wide_ = false; }
#endif

// The exact prediction over the ns survivors, in candidate order: the
// earliest contact before best_dt (lowered to it); returns its slot, or
// `none` when no survivor collides first.
[[gnu::always_inline]] inline std::size_t Engine::nearest_collision(std::size_t ns, double& best_dt, std::size_t none) const {
  std::size_t partner = none;
  for (std::size_t k = 0; k < ns; ++k) {
    const double bb = surv_bb_[k], c = surv_c_[k];
    double dt = 0.0;
    if (c > 0.0) {
      // dt >= c / (-2 b): skip the square root when that bound already loses.
      if (c >= -2.0 * bb * best_dt) continue;
      const double disc = bb * bb - surv_v2_[k] * c;
      if (disc <= 0.0) continue;
      dt = c / (-bb + std::sqrt(disc));
    }
    if (dt < best_dt) {
      best_dt = dt;
      partner = surv_j_[k];
    }
  }
  return partner;
}

[[gnu::always_inline]] inline void Engine::start_prediction(std::size_t i, Prediction& p) const {
  p.best_dt = kNever;
  p.best = crossing_event(i, p.best_dt);
  visit_neighbour_cells(i, p.nb);
}

[[gnu::always_inline]] inline void Engine::finish_prediction(std::size_t i, Prediction& p) {
  const std::size_t m = gather_candidates(p.nb);
  const std::size_t ns = screen_candidates(i, p.nb, m, p.best_dt);
  constexpr std::size_t none = ~std::size_t(0);
  const std::size_t slot = nearest_collision(ns, p.best_dt, none);
  Pending& best = p.best;
  if (slot != none) {
    const Particle& partner = grid_.records()[slot];
    best.kind = EventKind::collision;
    best.partner = partner.id;
    best.partner_count = partner.count;
  }
  c_[i].ev = best;
  queue_update(i, now_ + p.best_dt);
}

void Engine::predict(std::size_t i) {
  Prediction p;
  start_prediction(i, p);
  finish_prediction(i, p);
}

void Engine::schedule_phase_event() {
  const std::size_t slot = size();
  if (config_.shear == 0.0) {
    queue_update(slot, kNever);
    return;
  }
  queue_update(slot, static_cast<double>(phase_count_ + 1) * grid_.width(0) / (config_.shear * config_.box.y));
}

void Engine::process_phase_change() {
  ++phase_count_;
  // Every particle in the two boundary rows sees a new set of cells across the
  // boundary: re-predict them all.
  std::vector<std::size_t> boundary;
  for (int row : {0, grid_.n(1) - 1})
    for (int x = 0; x < grid_.n(0); ++x)
      for (int z = 0; z < grid_.n(2); ++z) {
        const int cell = grid_.index(x, row, z);
        for (int k = 0; k < grid_.count(cell); ++k) boundary.push_back(grid_.member(cell, k).id);
      }
  for (std::size_t i : boundary) {
    advance(i);
    predict(i);
  }
  schedule_phase_event();
}

void Engine::process_crossing(std::size_t i) {
  advance(i);
  Particle& q = grid_.of(i);
  const int axis = c_[i].ev.face / 2;
  const int dir = (c_[i].ev.face % 2) ? 1 : -1;
  auto& c = c_[i].cc;
  c[axis] += dir;
  const Vec3& L = config_.box;
  if (c[axis] == grid_.n(axis) || c[axis] < 0) {
    const double s = c[axis] < 0 ? 1.0 : -1.0;  // +1: re-enter at the top
    c[axis] = c[axis] < 0 ? grid_.n(axis) - 1 : 0;
    q.r[axis] += s * L[axis];
    if (axis == 1 && config_.shear != 0.0) {
      // Leaving through the top (s = -1) puts the particle into the lower
      // image frame: x -= delta, v_x -= gammadot L_y.
      boundary_px_ += le_.cross_y(q.r, q.v, s, lees_edwards_offset());
      c[0] = grid_.coordinate(0, q.r.x);
    }
  }
  grid_.move(i, grid_.index(c[0], c[1], c[2]));
  ++crossings_;
  predict(i);
}

void Engine::process_collision(std::size_t i) {
  const std::size_t j = c_[i].ev.partner;
  if (grid_.of(j).count != c_[i].ev.partner_count) {  // j has collided since: re-predict
    ++stale_;
    advance(i);
    predict(i);
    return;
  }
  advance(i);
  advance(j);
  Vec3 dr, dv;
  relative(i, j, now_, dr, dv);
  const double r = norm(dr);
  const Vec3 n = dr * (1.0 / r);
  note_contact(r);
  const TcModel tc_model{config_.tc};
  const bool tc = tc_model.elastic(now_, c_[i].last, c_[j].last);
  Vec3 J;
  const double energy_loss = collide_pair(n, tc_model.restitution(config_.restitution, tc), dv, grid_.of(i).v,
                                          c_[i].w, grid_.of(j).v, c_[j].w, J);
  for (std::size_t k : {i, j}) count_collision(k, c_[k].last, c_[k].rapid, grid_.of(k).count);
  ++collisions_;
  if (observed()) notify({now_, i, j, dr, n, J, energy_loss, tc});
  // Both spheres' cells requested before the first is screened (neither
  // prediction reads what the other writes).
  Prediction pi, pj;
  start_prediction(i, pi);
  start_prediction(j, pj);
  finish_prediction(i, pi);
  finish_prediction(j, pj);
}

}  // namespace bagnold::ed
